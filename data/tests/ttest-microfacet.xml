<?xml version="1.0" encoding="utf-8"?>
<!--
	Directional albedo (luminance) of the microfacet BSDF, smooth to rough.
	Angles past 90 degrees put wi below the surface (inside a dielectric).
	The references are exact: "stattest --compute-references ttest-microfacet.xml" integrates Eval |cos| over
	the sphere (plus the Dirac lobes in closed form); stattest_files_test checks they are current.
-->
<test type="ttest">
	<string name="angles" value="0, 30, 60, 80, 89"/>
	<string name="references" value="0.292299232, 0.293407776, 0.327041364, 0.528242181, 0.747516801, 0.0407563697, 0.0438710017, 0.0776785971, 0.180851853, 0.286331478, 0.263669845, 0.264648196, 0.274066941, 0.301696454, 0.327171322, 0.504926982, 0.506190408, 0.511376703, 0.522500001, 0.532508975"/>

	<bsdf type="microfacet">
		<float name="alpha" value="0.05"/>
		<float name="intIOR" value="1.5"/>
		<float name="extIOR" value="1.0"/>
		<color name="kd" value="0.2, 0.3, 0.1"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="0.3"/>
		<float name="intIOR" value="1.5046"/>
		<float name="extIOR" value="1.000277"/>
		<color name="kd" value="0.0, 0.0, 0.0"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="0.6"/>
		<float name="intIOR" value="1.8"/>
		<float name="extIOR" value="1.3"/>
		<color name="kd" value="0.4, 0.2, 0.3"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="1.0"/>
		<float name="intIOR" value="1.33"/>
		<float name="extIOR" value="1.0"/>
		<color name="kd" value="0.5, 0.5, 0.5"/>
	</bsdf>
</test>
