<?xml version="1.0"?>
<!--
  avsim nesc_sphere_dragless: NASA check-case sphere without drag (CD = 0): 1 slug, 6 in diameter
  A vehicle of NASA's six-degree-of-freedom verification check cases (NASA/TM-2015-218675,
  "Check-cases for verification of 6-degree-of-freedom flight vehicle simulations"), written for
  avsim in JSBSim's format from the figures of the case definitions (../shared/conformance/nesc/
  CASES.md and models/*.dml). Case Atmos_01 (dropped sphere, gravitation only).
  Mass 1 slug = 32.174049 lbm with JSBSim's factor 32.174049 lbm/slug.
  No ground contacts and no propulsion: nothing but gravity acts.
-->
<fdm_config name="nesc_sphere_dragless" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>NASA check-case sphere without drag (CD = 0): 1 slug, 6 in diameter</description>
    <reference refID="NASA/TM-2015-218675" author="E. B. Jackson et al." title="Check-cases for verification of 6-degree-of-freedom flight vehicle simulations" date="2015"/>
  </fileheader>

  <planet name="WGS-84">
    <!-- The NASA case's Earth: the WGS-84 ellipsoid, rotating, with J2 gravitation. Written out
         because avsim-fdm flies JSBSim 2020.3's spherical Earth when an aircraft has no <planet>. -->
    <semimajor_axis unit="M">6378137.0</semimajor_axis>
    <semiminor_axis unit="M">6356752.314245179</semiminor_axis>
    <rotation_rate unit="RAD/SEC">7.292115e-5</rotation_rate>
    <GM unit="M3/SEC2">3.986004418e14</GM>
    <J2>1.08262982131e-3</J2>
  </planet>

  <metrics>
    <wingarea unit="FT2">0.1963495</wingarea>
    <wingspan unit="FT">0.50000</wingspan>
    <chord unit="FT">0.50000</chord>
    <htailarea unit="FT2">0.0</htailarea>
    <htailarm unit="FT">0.0</htailarm>
    <vtailarea unit="FT2">0.0</vtailarea>
    <vtailarm unit="FT">0.0</vtailarm>
    <location name="AERORP" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
    <location name="EYEPOINT" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
    <location name="VRP" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </metrics>

  <mass_balance>
    <ixx unit="SLUG*FT2">3.6</ixx>
    <iyy unit="SLUG*FT2">3.6</iyy>
    <izz unit="SLUG*FT2">3.6</izz>
    <ixy unit="SLUG*FT2">0.0</ixy>
    <ixz unit="SLUG*FT2">0.0</ixz>
    <iyz unit="SLUG*FT2">0.0</iyz>
    <emptywt unit="LBS">32.174049000</emptywt>
    <location name="CG" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </mass_balance>

  <ground_reactions>
    <!-- None: JSBSim requires the element, and the vehicle must never touch the ground. -->
  </ground_reactions>

  <aerodynamics>
    <!-- No aerodynamic forces or moments: the check case flies this vehicle without aerodynamics. -->
  </aerodynamics>

</fdm_config>
