<?xml version="1.0" encoding="utf-8"?>
<!-- The ETH Zurich edition's integrators on analytic scenes (written by hand; references exact).
     direct: a diffuse floor (albedo a = 0.5, y = 0) lit by point lights at the camera's centre,
       H = 1 above it; the camera looks straight down with fov 90 (t = tan 45 = 1). A film point
       (x, y) in [-1, 1]^2 sees the floor at cos theta = (1 + x^2 + y^2)^-1/2 and distance
       H / cos theta, so L = a / pi * I cos^3 theta / H^2; its mean over the film is
       a I / (pi H^2) * atan(1 / sqrt(3)) = a I / (6 H^2) (the solid angle of the square over its
       area). Power 24 pi gives I = 6 and 0.5; two lights of half that power sum to the same.
     av: the camera between two planes h = 1 apart (y = 0 and y = 1), looking down at the lower.
       A direction uniform on the hemisphere has cos theta uniform in [0, 1] and meets the upper
       plane within `length` L iff cos theta > h / L: the mean visibility is h / L (a cosine-
       weighted direction would give (h / L)^2). -->
<test type="ttest">
	<string name="references" value="0.5, 0.5, 0.5, 0.25"/>
	<scene>
		<integrator type="direct"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 1, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="90"/>
			<integer name="width" value="4"/>
			<integer name="height" value="4"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<emitter type="point">
			<point name="position" value="0, 1, 0"/>
			<color name="power" value="75.398223686155, 75.398223686155, 75.398223686155"/>
		</emitter>
	</scene>
	<scene>
		<integrator type="direct"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 1, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="90"/>
			<integer name="width" value="4"/>
			<integer name="height" value="4"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<bsdf type="diffuse"><color name="albedo" value="0.5, 0.5, 0.5"/></bsdf>
		</mesh>
		<emitter type="point">
			<point name="position" value="0, 1, 0"/>
			<color name="power" value="37.699111843078, 37.699111843078, 37.699111843078"/>
		</emitter>
		<emitter type="point">
			<point name="position" value="0, 1, 0"/>
			<color name="power" value="37.699111843078, 37.699111843078, 37.699111843078"/>
		</emitter>
	</scene>
	<scene>
		<integrator type="av"><float name="length" value="2"/></integrator>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="90"/>
			<integer name="width" value="4"/>
			<integer name="height" value="4"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
		</mesh>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<transform name="toWorld"><translate value="0, 1, 0"/></transform>
		</mesh>
	</scene>
	<scene>
		<integrator type="av"><float name="length" value="4"/></integrator>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="0, 0.5, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
			<float name="fov" value="90"/>
			<integer name="width" value="4"/>
			<integer name="height" value="4"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
		</mesh>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_big.obj"/>
			<transform name="toWorld"><translate value="0, 1, 0"/></transform>
		</mesh>
	</scene>
</test>
