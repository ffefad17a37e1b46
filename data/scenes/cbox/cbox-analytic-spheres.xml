<?xml version="1.0" encoding="utf-8"?>
<!-- cbox-spheres.xml with analytic spheres (<mesh type="sphere">) instead of the tessellated
     ones, and a third, emitting sphere beside the ceiling light: rays leaving and entering
     spheres, sphere-light sampling and MIS against a triangle light. -->
<scene>
	<integrator type="path_mis"/>

	<sampler type="independent">
		<integer name="sampleCount" value="256"/>
	</sampler>

	<camera type="perspective">
		<transform name="toWorld">
			<lookat origin="278, 273, -800" target="278, 273, 0" up="0, 1, 0"/>
		</transform>
		<float name="fov" value="39.3"/>
		<integer name="width" value="256"/>
		<integer name="height" value="256"/>
	</camera>

	<mesh type="obj">
		<string name="filename" value="meshes/floor.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0.725, 0.71, 0.68"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/ceiling.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0.725, 0.71, 0.68"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/backwall.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0.725, 0.71, 0.68"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/leftwall.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0.63, 0.065, 0.05"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/rightwall.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0.14, 0.45, 0.091"/></bsdf>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="380, 100, 340"/>
		<float name="radius" value="100"/>
		<bsdf type="mirror"/>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="175, 100, 180"/>
		<float name="radius" value="100"/>
		<bsdf type="dielectric"><float name="intIOR" value="1.5"/></bsdf>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="430, 320, 150"/>
		<float name="radius" value="40"/>
		<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		<emitter type="area"><color name="radiance" value="2, 4, 8"/></emitter>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/light.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="17, 12, 4"/></emitter>
	</mesh>
</scene>
