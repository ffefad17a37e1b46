<?xml version="1.0" encoding="utf-8"?>
<!--
	Mean sampled weight of the diffuse BSDF: its albedo above the surface, 0 below.
	Angles past 90 degrees put wi below the surface (inside a dielectric).
	The references are exact: "stattest --compute-references ttest-diffuse.xml" integrates Eval |cos| over
	the sphere (plus the Dirac lobes in closed form); stattest_files_test checks they are current.
-->
<test type="ttest">
	<string name="angles" value="0, 30, 60, 85, 120"/>
	<string name="references" value="0.49999998, 0.49999998, 0.49999998, 0.49999998, 0, 0.608098344, 0.608098344, 0.608098344, 0.608098344, 0"/>

	<bsdf type="diffuse">
		<color name="albedo" value="0.5, 0.5, 0.5"/>
	</bsdf>

	<bsdf type="diffuse">
		<color name="albedo" value="0.2, 0.7, 0.9"/>
	</bsdf>
</test>
