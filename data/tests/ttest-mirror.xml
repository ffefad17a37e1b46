<?xml version="1.0" encoding="utf-8"?>
<!--
	Mean sampled weight of the mirror: 1 above the surface, 0 below.
	Angles past 90 degrees put wi below the surface (inside a dielectric).
	The references are exact: "stattest --compute-references ttest-mirror.xml" integrates Eval |cos| over
	the sphere (plus the Dirac lobes in closed form); stattest_files_test checks they are current.
-->
<test type="ttest">
	<string name="angles" value="0, 45, 89, 100"/>
	<string name="references" value="1, 1, 1, 0"/>

	<bsdf type="mirror"/>
</test>
