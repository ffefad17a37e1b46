<?xml version="1.0" encoding="utf-8"?>
<!--
	Sampling of the diffuse BSDF against its pdf.
-->
<test type="chi2test">
	<bsdf type="diffuse">
		<color name="albedo" value="0.5, 0.5, 0.5"/>
	</bsdf>

	<bsdf type="diffuse">
		<color name="albedo" value="0.2, 0.7, 0.9"/>
	</bsdf>
</test>
