<?xml version="1.0" encoding="utf-8"?>
<!-- The Beckmann microfacet BRDF smooth and rough: two tori of the same material but for
     alpha (0.05 left, 0.4 right) on a diffuse floor under an area light. -->
<scene>
	<integrator type="path_mis"/>
	<sampler type="independent"><integer name="sampleCount" value="128"/></sampler>
	<camera type="perspective">
		<transform name="toWorld"><lookat origin="0, 3.5, 8" target="0, 0.5, 0" up="0, 1, 0"/></transform>
		<float name="fov" value="45"/>
		<integer name="width" value="192"/>
		<integer name="height" value="108"/>
	</camera>
	<mesh type="obj">
		<string name="filename" value="../../meshes/torus.obj"/>
		<transform name="toWorld"><rotate axis="1, 0, 0" angle="60"/><translate value="-1.75, 0.8, 0"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.05"/><float name="intIOR" value="1.7"/><color name="kd" value="0.3, 0.1, 0.05"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/torus.obj"/>
		<transform name="toWorld"><rotate axis="1, 0, 0" angle="60"/><translate value="1.75, 0.8, 0"/></transform>
		<bsdf type="microfacet"><float name="alpha" value="0.4"/><float name="intIOR" value="1.7"/><color name="kd" value="0.3, 0.1, 0.05"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="8, 1, 8"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0.4, 0.4, 0.4"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="../../meshes/quad.obj"/>
		<transform name="toWorld"><scale value="1.5, 1, 0.6"/><rotate axis="1, 0, 0" angle="180"/><translate value="0, 4, -1"/></transform>
		<bsdf type="diffuse"><color name="albedo" value="0, 0, 0"/></bsdf>
		<emitter type="area"><color name="radiance" value="20, 20, 20"/></emitter>
	</mesh>
</scene>
