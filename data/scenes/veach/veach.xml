<?xml version="1.0" encoding="utf-8"?>
<!-- A multiple-importance-sampling test after Veach's thesis (fig. 9.2), our own geometry:
     four plates from smooth to rough, lit by four spherical lights from small and bright to
     large and dim (equal power). BSDF sampling wins on the smooth plates with large lights,
     light sampling on the rough plates with small lights; MIS must win everywhere. -->
<scene>
	<integrator type="path_mis"/>
	<sampler type="independent"><integer name="sampleCount" value="64"/></sampler>
	<camera type="perspective">
		<transform name="toWorld"><lookat origin="0, 2, 15" target="0, 0.9, 0" up="0, 1, 0"/></transform>
		<float name="fov" value="32"/>
		<integer name="width" value="192"/>
		<integer name="height" value="128"/>
	</camera>

	<!-- Lights: radius r, radiance scaled by 1/r^2 so every light has the same power. -->
	<mesh type="obj">
		<string name="filename" value="../../meshes/sphere.obj"/>
		<transform name="toWorld"><scale value="0.03, 0.03, 0.03"/><translate value="-3.75, 2.4, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="1111, 1111, 1111"/></emitter>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/sphere.obj"/>
		<transform name="toWorld"><scale value="0.1, 0.1, 0.1"/><translate value="-1.25, 2.4, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="100, 100, 100"/></emitter>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/sphere.obj"/>
		<transform name="toWorld"><scale value="0.3, 0.3, 0.3"/><translate value="1.25, 2.4, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="11.11, 11.11, 11.11"/></emitter>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/sphere.obj"/>
		<transform name="toWorld"><scale value="0.9, 0.9, 0.9"/><translate value="3.75, 2.4, -2.5"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="1.235, 1.235, 1.235"/></emitter>
	</mesh>

	<!-- Plates, tilted more towards the back so each reflects the lights into the camera. -->
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="4.5, 1, 0.45"/><rotate axis="1, 0, 0" angle="6.74"/><translate value="0, 0.15, 3"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.01"/><color name="kd" value="0.02, 0.02, 0.03"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="4.5, 1, 0.45"/><rotate axis="1, 0, 0" angle="9.42"/><translate value="0, 0.45, 1.6"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.05"/><color name="kd" value="0.02, 0.02, 0.03"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="4.5, 1, 0.45"/><rotate axis="1, 0, 0" angle="13.01"/><translate value="0, 0.8, 0.2"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.12"/><color name="kd" value="0.02, 0.02, 0.03"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="4.5, 1, 0.45"/><rotate axis="1, 0, 0" angle="19.94"/><translate value="0, 1.2, -1.2"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.3"/><color name="kd" value="0.02, 0.02, 0.03"/></bsdf>
	</mesh>

	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="12, 1, 12"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.1, 0.1, 0.1"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="12, 1, 6"/><rotate axis="1, 0, 0" angle="90"/><translate value="0, 6, -6"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.1, 0.1, 0.1"/></bsdf>
	</mesh>
</scene>
