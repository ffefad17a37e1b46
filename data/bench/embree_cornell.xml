<?xml version="1.0" encoding="utf-8"?>
<!-- Embree 3's own path-tracer benchmark scene in our format, for issue 6's speed comparison:
     the geometry of /usr/share/doc/embree3/models/cornell_box.obj (open front, no light quad),
     the albedos of its .mtl, the point light and camera of cornell_box.ecs. Embree's tutorial
     gives the light an intensity of 1e5, i.e. a power of 4 pi 1e5. Its path tracer samples the
     light at every vertex, stops after 8 bounces and has no russian roulette.
     Compare: pathtracer -c /usr/share/doc/embree3/models/cornell_box.ecs - -size 512 512 - -spp 1
              - -max-path-length 8 - -benchmark 5 10 - -legacy - -threads 1   (without the spaces) -->
<scene>
	<integrator type="path_ems">
		<integer name="maxDepth" value="8"/>
		<boolean name="russianRoulette" value="false"/>
	</integrator>

	<sampler type="independent">
		<integer name="sampleCount" value="16"/>
	</sampler>

	<camera type="perspective">
		<transform name="toWorld">
			<lookat origin="278, 273, -800" target="278, 273, 0" up="0, 1, 0"/>
		</transform>
		<float name="fov" value="37"/>
		<integer name="width" value="512"/>
		<integer name="height" value="512"/>
		<rfilter type="box"/>
	</camera>

	<mesh type="obj">
		<string name="filename" value="meshes/white.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="1, 1, 1"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/red.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="1, 0, 0"/></bsdf>
	</mesh>
	<mesh type="obj">
		<string name="filename" value="meshes/green.obj"/>
		<bsdf type="diffuse"><color name="albedo" value="0, 1, 0"/></bsdf>
	</mesh>

	<emitter type="point">
		<point name="position" value="213, 300, 227"/>
		<color name="power" value="1256637.06, 1256637.06, 1256637.06"/>
	</emitter>
</scene>
