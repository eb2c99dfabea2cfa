<?xml version="1.0"?>
<!--
  avsim nesc_brick: NASA check-case tumbling brick: no aerodynamics, products of inertia zero
  A vehicle of NASA's six-degree-of-freedom verification check cases (NASA/TM-2015-218675,
  "Check-cases for verification of 6-degree-of-freedom flight vehicle simulations"), written for
  avsim in JSBSim's format from the figures of the case definitions (../shared/conformance/nesc/
  CASES.md and models/*.dml). Case Atmos_02 (tumbling brick, no damping). Reference area, span and chord are those of the case
  aero model (8 x 4 in face); they carry no force here, JSBSim only needs them non-zero.
  Mass 0.155404754 slug = 5.000000 lbm with JSBSim's factor 32.174049 lbm/slug.
  No ground contacts and no propulsion: nothing but gravity acts.
-->
<fdm_config name="nesc_brick" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>NASA check-case tumbling brick: no aerodynamics, products of inertia zero</description>
    <reference refID="NASA/TM-2015-218675" author="E. B. Jackson et al." title="Check-cases for verification of 6-degree-of-freedom flight vehicle simulations" date="2015"/>
  </fileheader>

  <metrics>
    <wingarea unit="FT2">0.2222200</wingarea>
    <wingspan unit="FT">0.33333</wingspan>
    <chord unit="FT">0.66667</chord>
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
    <ixx unit="SLUG*FT2">0.00189422</ixx>
    <iyy unit="SLUG*FT2">0.006211019</iyy>
    <izz unit="SLUG*FT2">0.007194665</izz>
    <ixy unit="SLUG*FT2">0.0</ixy>
    <ixz unit="SLUG*FT2">0.0</ixz>
    <iyz unit="SLUG*FT2">0.0</iyz>
    <emptywt unit="LBS">5.000000170</emptywt>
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
