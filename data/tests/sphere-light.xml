<?xml version="1.0" encoding="utf-8"?>
<!-- Analytic spheres as emitters (written by hand; references exact). A diffuse floor (albedo
     a = 0.5, y = 0) under an emitting sphere of radius r and radiance L whose centre is at height
     D right above the point the camera sees: the sphere fills a cone of sin^2 theta_max = r^2 / D^2
     around the normal, so the irradiance is pi L r^2 / D^2 and the floor's radiance a L r^2 / D^2.
     The camera looks straight down from below the sphere with a 1 degree field of view (the
     irradiance changes by 1.5 x^2 / D^2 < 2e-5 over the footprint). The sphere's own BSDF is
     black, so the path tracers' longer paths add nothing. Cases 0-5: r = 1, D = 2, L = 2 (a
     large sphere, half of whose samples face away); cases 6-7: r = 0.5, D = 3, L = 18 (a small,
     distant one). Every reference is 0.25. -->
<test type="ttest">
	<string name="references" value="0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25"/>
	<scene>
		<integrator type="direct_ems"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="direct_mats"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="direct_mis"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="path_ems"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="path_mats"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="path_mis"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 2, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="2, 2, 2"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="direct_ems"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 3, 0"/>
			<float name="radius" value="0.5"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="18, 18, 18"/></emitter>
		</mesh>
	</scene>
	<scene>
		<integrator type="direct_mis"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="1"/>
			<integer name="width" value="2"/>
			<integer name="height" value="2"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 3, 0"/>
			<float name="radius" value="0.5"/>
			<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
			<emitter type="area"><color name="radiance" value="18, 18, 18"/></emitter>
		</mesh>
	</scene>
</test>
