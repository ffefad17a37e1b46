<?xml version="1.0" encoding="utf-8"?>
<!--
	Sampling of the rough dielectric against its pdf. Transmissive BSDFs are tested with
	incident directions over the whole sphere: both sides of the surface, both lobes.
-->
<test type="chi2test">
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
