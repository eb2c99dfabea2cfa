<?xml version="1.0"?>
<!--
  avsim nesc_brick_damped: NASA check-case tumbling brick with aerodynamic rate damping (case Atmos_03)
  A vehicle of NASA's six-degree-of-freedom verification check cases (NASA/TM-2015-218675), written
  for avsim in JSBSim's format from the figures of models/brick_inertia.dml and brick_aero.dml
  (../shared/conformance/nesc/models): mass 0.155404754 slug = 5.000000 lbm, Ixx 0.001894220,
  Iyy 0.006211019, Izz 0.007194665 slug ft2, products zero; reference area 0.22222 ft2 (8 x 4 in
  face), span 0.33333 ft (4 in), chord 0.66667 ft (8 in).
  No ground contacts and no propulsion: gravity and the damping moments act.
-->
<fdm_config name="nesc_brick_damped" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>NASA check-case tumbling brick with rate damping Clp = Cmq = Cnr = -1</description>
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
    <wingarea unit="FT2">0.22222</wingarea>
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
    <!-- brick_aero.dml: rate damping only, Cl = Clp pb/2V + Clr rb/2V, Cm = Cmq qc/2V,
         Cn = Cnp pb/2V + Cnr rb/2V with Clp = Cmq = Cnr = -1 per rad and Clr = Cnp = 0; the
         airspeed in the non-dimensional rates is limited below at the DML's minValue 0.5 ft/s.
         The rates are relative to the air mass (velocities/[pqr]-aero-rad_sec) as the DML says.
         No force: the reference simulators of case 03 report zero aerodynamic forces (the DML's
         constant CD = 0.01 is not part of the case). -->
    <function name="aero/nesc/b-over-2v-ft_ft_sec">
      <description>b / (2 max(V, 0.5 ft/s)) [s]</description>
      <quotient>
        <property>metrics/bw-ft</property>
        <product>
          <value>2.0</value>
          <max>
            <property>velocities/vt-fps</property>
            <value>0.5</value>
          </max>
        </product>
      </quotient>
    </function>
    <function name="aero/nesc/c-over-2v-ft_ft_sec">
      <description>cbar / (2 max(V, 0.5 ft/s)) [s]</description>
      <quotient>
        <property>metrics/cbarw-ft</property>
        <product>
          <value>2.0</value>
          <max>
            <property>velocities/vt-fps</property>
            <value>0.5</value>
          </max>
        </product>
      </quotient>
    </function>
    <axis name="ROLL">
      <function name="aero/moment/Roll_damp">
        <description>Roll damping Clp = -1</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/nesc/b-over-2v-ft_ft_sec</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-1.0</value>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/Pitch_damp">
        <description>Pitch damping Cmq = -1</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/nesc/c-over-2v-ft_ft_sec</property>
          <property>velocities/q-aero-rad_sec</property>
          <value>-1.0</value>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/Yaw_damp">
        <description>Yaw damping Cnr = -1</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/nesc/b-over-2v-ft_ft_sec</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>-1.0</value>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
