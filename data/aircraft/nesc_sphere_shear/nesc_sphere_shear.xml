<?xml version="1.0"?>
<!--
  avsim nesc_sphere_shear: NASA check-case sphere dropped through a 2-D wind shear (case Atmos_08)
  The shear is a <system> that writes atmosphere/wind-east-fps from position/h-sl-ft each frame,
  as JSBSim allows (libfdm takes a written wind property as the new steady wind).
  Mass 1 slug = 32.174049 lbm with JSBSim's factor 32.174049 lbm/slug; Ixx = Iyy = Izz = 3.6 slug ft2,
  reference area 0.1963495 ft2 (6 in diameter), CD = 0.1 (models/cannonball_inertia.dml, cannonball_aero.dml).
  No ground contacts and no propulsion: nothing but gravity and drag acts.
-->
<fdm_config name="nesc_sphere_shear" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>NASA check-case sphere, CD = 0.1, in a wind shear</description>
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

  <system name="NASA 2-D wind shear">
    <!-- Case 08: the air moves east with a speed linear in the altitude above mean sea level,
         -20 ft/s at 0 ft and +70 ft/s at 30000 ft: wind-east = -20 + 0.003 h [ft/s]; no north
         or vertical component. Written into JSBSim's steady-wind property every frame. -->
    <channel name="wind shear">
      <fcs_function name="atmosphere/nesc-shear-east-fps">
        <function>
          <sum>
            <value>-20.0</value>
            <product>
              <value>0.003</value>
              <property>position/h-sl-ft</property>
            </product>
          </sum>
        </function>
        <output>atmosphere/wind-east-fps</output>
      </fcs_function>
    </channel>
  </system>

  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/Drag_basic">
        <description>Constant drag coefficient CD = 0.1 on the reference area (cannonball_aero.dml)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>0.1</value>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
