<?xml version="1.0" encoding="utf-8"?>
<!--
	Sampling of the microfacet BSDF against its pdf: narrow and wide lobes, with and
	without the diffuse part (the three cases of Nori's pa5 file are in ../shared/nori).
-->
<test type="chi2test">
	<bsdf type="microfacet">
		<float name="alpha" value="0.05"/>
		<float name="intIOR" value="1.5"/>
		<float name="extIOR" value="1.0"/>
		<color name="kd" value="0.0, 0.0, 0.0"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="0.05"/>
		<float name="intIOR" value="1.5"/>
		<float name="extIOR" value="1.0"/>
		<color name="kd" value="0.5, 0.5, 0.5"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="0.3"/>
		<float name="intIOR" value="1.5046"/>
		<float name="extIOR" value="1.000277"/>
		<color name="kd" value="0.0, 0.0, 0.0"/>
	</bsdf>

	<bsdf type="microfacet">
		<float name="alpha" value="0.6"/>
		<float name="intIOR" value="1.33"/>
		<float name="extIOR" value="1.0"/>
		<color name="kd" value="0.5, 0.2, 0.1"/>
	</bsdf>
</test>
