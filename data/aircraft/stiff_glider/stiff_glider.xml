<?xml version="1.0"?>
<!-- avsim test aircraft (our own figures): a 200 lb glider whose yaw axis is stiff for the
     integration step, a yaw damping of -0.16 per radian of r b / 2V against 2.5 slug ft^2 of Izz
     (about -210 /s at its glide speed: 1.76 times the step rate's 120 Hz over its 0.0083 s
     step). JSBSim's rectangular Euler for the body rates damps that (stable below 2);
     an explicit moment extrapolated over the step (stable below 1) does not. -->
<fdm_config name="stiff_glider" version="2.0" release="ALPHA">
  <fileheader>
    <author>avsim</author>
    <description>Glider with a stiff yaw damping, for integration tests</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2"> 200 </wingarea>
    <wingspan unit="FT"> 30 </wingspan>
    <chord unit="FT"> 6.7 </chord>
    <htailarea unit="FT2"> 0 </htailarea>
    <htailarm unit="FT"> 0 </htailarm>
    <vtailarea unit="FT2"> 0 </vtailarea>
    <vtailarm unit="FT"> 0 </vtailarm>
    <location name="AERORP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 60 </ixx>
    <iyy unit="SLUG*FT2"> 80 </iyy>
    <izz unit="SLUG*FT2"> 2.5 </izz>
    <emptywt unit="LBS"> 200 </emptywt>
    <location name="CG" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="STRUCTURE" name="SKID">
      <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> -20 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 2000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 200 </damping_coeff>
    </contact>
  </ground_reactions>
  <propulsion/>
  <flight_control name="none"/>
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum> <value>0.3</value> <product> <value>5.0</value> <property>aero/alpha-rad</property> </product> </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <value>0.06</value> </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property> <value>-0.5</value> </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll-beta">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property> <value>-0.1</value> </product>
      </function>
      <function name="aero/moment/roll-damping">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property> <property>velocities/p-aero-rad_sec</property> <value>-0.4</value> </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <sum> <value>0.05</value> <product> <value>-0.5</value> <property>aero/alpha-rad</property> </product> </sum>
        </product>
      </function>
      <function name="aero/moment/pitch-damping">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property> <property>velocities/q-aero-rad_sec</property> <value>-10</value> </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw-beta">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property> <value>0.05</value> </product>
      </function>
      <function name="aero/moment/yaw-damping">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property> <property>velocities/r-aero-rad_sec</property> <value>-0.16</value> </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
