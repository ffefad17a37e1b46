<?xml version="1.0" encoding="utf-8"?>
<!--
	Mean sampled weight of the smooth dielectric: F + (1 - F) (eta_i / eta_t)^2 (radiance
	transport), from outside and inside, with total internal reflection past the critical angle.
	Angles past 90 degrees put wi below the surface (inside a dielectric).
	The references are exact: "stattest --compute-references ttest-dielectric.xml" integrates Eval |cos| over
	the sphere (plus the Dirac lobes in closed form); stattest_files_test checks they are current.
-->
<test type="ttest">
	<string name="angles" value="0, 30, 60, 85, 120, 150, 170, 180"/>
	<string name="references" value="0.464596038, 0.465450609, 0.492130926, 0.784190599, 1, 2.19174413, 2.21128095, 2.21138759, 0.574042368, 0.574500147, 0.591023585, 0.818621587, 1, 1.74960851, 1.75345059, 1.7534765, 2.2, 2.18101228, 1, 1, 0.493992618, 0.46751257, 0.466675269, 0.466666667"/>

	<bsdf type="dielectric"/>

	<bsdf type="dielectric">
		<float name="intIOR" value="1.33"/>
		<float name="extIOR" value="1.0"/>
	</bsdf>

	<bsdf type="dielectric">
		<float name="intIOR" value="1.0"/>
		<float name="extIOR" value="1.5"/>
	</bsdf>
</test>
