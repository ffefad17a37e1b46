<?xml version="1.0" encoding="utf-8"?>
<!-- A glass sphere in front of a checkerboard wall: the grid seen through it is inverted and
     magnified by refraction; its shadow holds a caustic. -->
<scene>
	<integrator type="path_mis"/>
	<sampler type="independent"><integer name="sampleCount" value="128"/></sampler>
	<camera type="perspective">
		<transform name="toWorld"><lookat origin="0, 1.2, 5" target="0, 1, 0" up="0, 1, 0"/></transform>
		<float name="fov" value="40"/>
		<integer name="width" value="160"/>
		<integer name="height" value="120"/>
	</camera>
	<mesh type="obj">
		<string name="filename" value="../../meshes/sphere.obj"/>
		<transform name="toWorld"><translate value="0, 1, 0.5"/></transform>
		<bsdf type="dielectric"><float name="intIOR" value="1.5"/><float name="extIOR" value="1"/></bsdf>
	</mesh>
	<!-- The checkerboard wall, 3 units behind the sphere. -->
	<mesh type="obj">
		<string name="filename" value="../../meshes/checker_a.obj"/>
		<transform name="toWorld"><scale value="3, 1, 3"/><rotate axis="1, 0, 0" angle="90"/><translate value="0, 2, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.8, 0.8, 0.8"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/checker_b.obj"/>
		<transform name="toWorld"><scale value="3, 1, 3"/><rotate axis="1, 0, 0" angle="90"/><translate value="0, 2, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.05, 0.05, 0.2"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="6, 1, 6"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="0.8, 1, 0.8"/><rotate axis="1, 0, 0" angle="180"/><translate value="1, 5, 2"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="25, 25, 25"/></emitter>
	</mesh>
</scene>
