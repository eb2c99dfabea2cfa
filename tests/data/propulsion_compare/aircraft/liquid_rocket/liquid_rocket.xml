<?xml version="1.0"?>
<!--
  avsim liquid_rocket: the target_rocket airframe with a small throttleable liquid engine
  (RP-1 and liquid oxygen, mixture ratio 2.4, 2 lb/s, vacuum Isp 250 s), for the propulsion
  comparison test (tests/conformance/jsbsim_propulsion_compare_test.cpp). The airframe:
  Written for avsim from generic public figures of 6 in (152 mm) sounding rockets: 10 ft long,
  100 lb empty, 20 lb of composite propellant in a cylindrical grain (Isp 220 s vacuum, about
  4400 lbf*s), nozzle exit 3 in across (0.049 ft2). Slender-body aerodynamics: CD 0.45 on the
  0.196 ft2 frontal area, normal-force slope 6 per rad, static margin of about two calibres
  with pitch and yaw damping, so that it flies its launch line.
-->
<fdm_config name="liquid_rocket" version="2.0" release="BETA">
  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-25</filecreationdate>
    <version>1.0</version>
    <description>Liquid-engine target body</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2">0.196</wingarea>
    <wingspan unit="FT">0.5</wingspan>
    <chord unit="FT">0.5</chord>
    <htailarea unit="FT2">0.0</htailarea>
    <htailarm unit="FT">0.0</htailarm>
    <vtailarea unit="FT2">0.0</vtailarea>
    <vtailarm unit="FT">0.0</vtailarm>
    <location name="AERORP" unit="IN"><x>60.0</x><y>0.0</y><z>0.0</z></location>
    <location name="EYEPOINT" unit="IN"><x>0.0</x><y>0.0</y><z>0.0</z></location>
    <location name="VRP" unit="IN"><x>0.0</x><y>0.0</y><z>0.0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">0.12</ixx>
    <iyy unit="SLUG*FT2">26.0</iyy>
    <izz unit="SLUG*FT2">26.0</izz>
    <ixy unit="SLUG*FT2">0.0</ixy>
    <ixz unit="SLUG*FT2">0.0</ixz>
    <iyz unit="SLUG*FT2">0.0</iyz>
    <emptywt unit="LBS">100.0</emptywt>
    <location name="CG" unit="IN"><x>60.0</x><y>0.0</y><z>0.0</z></location>
  </mass_balance>
  <ground_reactions>
    <!-- none: it flies clear of the ground for the whole run -->
  </ground_reactions>
  <propulsion>
    <engine file="liquid_engine">
      <location unit="IN"><x>100.0</x><y>0.0</y><z>0.0</z></location>
      <feed>0</feed>
      <feed>1</feed>
      <thruster file="target_nozzle">
        <location unit="IN"><x>120.0</x><y>0.0</y><z>0.0</z></location>
        <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="IN"><x>70.0</x><y>0.0</y><z>0.0</z></location>
      <type>RP-1</type>
      <capacity unit="LBS">6.0</capacity>
      <contents unit="LBS">5.0</contents>
      <unusable-volume unit="GAL">0.02</unusable-volume>
    </tank>
    <tank type="OXIDIZER">
      <location unit="IN"><x>50.0</x><y>0.0</y><z>0.0</z></location>
      <density unit="LBS/GAL">9.5</density>
      <capacity unit="LBS">14.0</capacity>
      <contents unit="LBS">12.0</contents>
    </tank>
  </propulsion>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_basic">
        <description>Drag, CD 0.45</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>0.45</value>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side_beta">
        <description>Side force, CY_beta -6 per rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <value>-6.0</value>
        </product>
      </function>
    </axis>
    <axis name="LIFT">
      <function name="aero/force/lift_alpha">
        <description>Normal force, CL_alpha 6 per rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/alpha-rad</property>
          <value>6.0</value>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll_damp">
        <description>Roll damping, Clp -2</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-2.0</value>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch_alpha">
        <description>Static stability, Cm_alpha -12 per rad (two calibres of margin)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/alpha-rad</property>
          <value>-12.0</value>
        </product>
      </function>
      <function name="aero/moment/pitch_damp">
        <description>Pitch damping, Cmq -400</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <value>-400.0</value>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw_beta">
        <description>Directional stability, Cn_beta 12 per rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>12.0</value>
        </product>
      </function>
      <function name="aero/moment/yaw_damp">
        <description>Yaw damping, Cnr -400</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>-400.0</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
