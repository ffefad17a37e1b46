<?xml version="1.0" encoding="utf-8"?>
<!-- Every texture on every path: a bitmap floor (the t-test's 4 x 3 sRGB ramp, repeated),
     a checkerboard back wall, a microfacet sphere with a checkerboard kd, a diffuse sphere with
     a bitmap albedo (the sphere's uv), a mirror sphere, an area light and a point light. -->
<scene>
	<integrator type="path_mis"/>
	<sampler type="independent"><integer name="sampleCount" value="64"/></sampler>
	<camera type="perspective">
		<transform name="toWorld"><lookat origin="0, 2.2, 6" target="0, 0.8, 0" up="0, 1, 0"/></transform>
		<float name="fov" value="50"/>
		<integer name="width" value="160"/>
		<integer name="height" value="120"/>
	</camera>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad_uv.obj"/>
		<transform name="toWorld"><scale value="3, 1, 3"/></transform>
		<bsdf type="diffuse">
			<texture type="bitmap" name="albedo">
				<string name="filename" value="../../tests/textures/ramp.png"/>
				<vector name="uvScale" value="0.25, 0.25"/>
			</texture>
		</bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad_uv.obj"/>
		<transform name="toWorld"><scale value="3, 1, 2"/><rotate axis="1, 0, 0" angle="90"/><translate value="0, 2, -3"/></transform>
		<bsdf type="diffuse">
			<texture type="checkerboard_color" name="albedo">
				<vector name="scale" value="0.125, 0.2"/>
				<color name="value1" value="0.7, 0.7, 0.6"/>
				<color name="value2" value="0.1, 0.2, 0.4"/>
			</texture>
		</bsdf>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="-1.4, 0.7, 0"/>
		<float name="radius" value="0.7"/>
		<bsdf type="microfacet">
			<float name="alpha" value="0.2"/>
			<texture type="checkerboard_color" name="kd">
				<vector name="scale" value="0.125, 0.25"/>
				<color name="value1" value="0.6, 0.1, 0.05"/>
				<color name="value2" value="0.05, 0.3, 0.1"/>
			</texture>
		</bsdf>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="0.2, 0.6, 0.8"/>
		<float name="radius" value="0.6"/>
		<bsdf type="diffuse">
			<texture type="bitmap" name="albedo">
				<string name="filename" value="../../tests/textures/ramp.png"/>
				<vector name="uvScale" value="0.5, 1"/>
			</texture>
		</bsdf>
	</mesh>
	<mesh type="sphere">
		<point name="center" value="1.6, 0.7, -0.4"/>
		<float name="radius" value="0.7"/>
		<bsdf type="mirror"/>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="1, 1, 0.5"/><rotate axis="1, 0, 0" angle="180"/><translate value="0, 3.5, 0.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="12, 11, 9"/></emitter>
	</mesh>
	<emitter type="point">
		<point name="position" value="2.5, 3, 3"/>
		<color name="power" value="60, 60, 60"/>
	</emitter>
</scene>
