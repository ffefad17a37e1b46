<?xml version="1.0" encoding="utf-8"?>
<!--
	Mean sampled weight of the rough dielectric from outside (angles below 90) and inside
	(above 90), including extIOR > intIOR.
	Angles past 90 degrees put wi below the surface (inside a dielectric).
	The references are exact: "stattest --compute-references ttest-roughdielectric.xml" integrates Eval |cos| over
	the sphere (plus the Dirac lobes in closed form); stattest_files_test checks they are current.
-->
<test type="ttest">
	<string name="angles" value="0, 40, 70, 85, 100, 120, 140, 180"/>
	<string name="references" value="0.466668425, 0.470155729, 0.537112329, 0.653025291, 0.938925434, 0.999854613, 1.67938775, 2.19997837, 0.57410495, 0.575706958, 0.5822681, 0.629127397, 0.905207547, 0.970557128, 1.54086672, 1.75291511, 0.46085524, 0.456270815, 0.461919326, 0.485176386, 0.839854267, 0.964469579, 1.46405379, 1.92848195, 2.1970459, 1.61247464, 0.895748411, 0.936103117, 0.521195606, 0.477805619, 0.470011821, 0.466783124"/>

	<bsdf type="roughdielectric">
		<float name="alpha" value="0.1"/>
		<float name="intIOR" value="1.5"/>
		<float name="extIOR" value="1.0"/>
	</bsdf>

	<bsdf type="roughdielectric">
		<float name="alpha" value="0.3"/>
		<float name="intIOR" value="1.33"/>
		<float name="extIOR" value="1.0"/>
	</bsdf>

	<bsdf type="roughdielectric">
		<float name="alpha" value="0.6"/>
		<float name="intIOR" value="1.5"/>
		<float name="extIOR" value="1.0"/>
	</bsdf>

	<bsdf type="roughdielectric">
		<float name="alpha" value="0.3"/>
		<float name="intIOR" value="1.0"/>
		<float name="extIOR" value="1.5"/>
	</bsdf>
</test>
