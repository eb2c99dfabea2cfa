<?xml version="1.0"?>
<!--
  avsim survey_aerostat: a small free helium aerostat carrying a survey payload, written for
  avsim in JSBSim's format to exercise <buoyant_forces>: a helium gas cell (an ellipsoid of
  1.6 m radius, 17 m^3 when full, 30 % full at launch) with an air ballonet fed by a blower
  (fcs/blower-cmd-norm) and a manual gas valve (buoyant_forces/gas-cell/valve_open), heat
  exchange with the air by conduction, a 3 kg gondola below the envelope. Figures are
  representative of small survey balloons (envelope 1.5 kg, drag coefficient of a sphere 0.5),
  not of one product: see data/README.md.
-->
<fdm_config name="survey_aerostat" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-25</filecreationdate>
    <version>1.0</version>
    <description>Small helium survey aerostat with an air ballonet, a blower and a gas valve</description>
  </fileheader>

  <metrics>
    <wingarea unit="FT2">38.0</wingarea>
    <wingspan unit="FT">7.0</wingspan>
    <chord unit="FT">7.0</chord>
    <htailarea unit="FT2">0.0</htailarea>
    <htailarm unit="FT">0.0</htailarm>
    <vtailarea unit="FT2">0.0</vtailarea>
    <vtailarm unit="FT">0.0</vtailarm>
    <location name="AERORP" unit="IN"> <x>0.0</x> <y>0.0</y> <z>0.0</z> </location>
    <location name="EYEPOINT" unit="IN"> <x>0.0</x> <y>0.0</y> <z>0.0</z> </location>
    <location name="VRP" unit="IN"> <x>0.0</x> <y>0.0</y> <z>0.0</z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="SLUG*FT2">2.0</ixx>
    <iyy unit="SLUG*FT2">2.0</iyy>
    <izz unit="SLUG*FT2">1.5</izz>
    <emptywt unit="KG">1.5</emptywt>
    <location name="CG" unit="IN"> <x>0.0</x> <y>0.0</y> <z>0.0</z> </location>
    <pointmass name="Gondola">
      <weight unit="KG">3.0</weight>
      <location unit="IN"> <x>0.0</x> <y>0.0</y> <z>-90.0</z> </location>
    </pointmass>
  </mass_balance>

  <ground_reactions>
    <contact type="STRUCTURE" name="Gondola">
      <location unit="IN"> <x>0.0</x> <y>0.0</y> <z>-100.0</z> </location>
      <static_friction>0.8</static_friction>
      <dynamic_friction>0.5</dynamic_friction>
      <spring_coeff unit="LBS/FT">200.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">40.0</damping_coeff>
    </contact>
  </ground_reactions>

  <buoyant_forces>
    <gas_cell type="HELIUM">
      <location unit="IN"> <x>0.0</x> <y>0.0</y> <z>0.0</z> </location>
      <x_radius unit="M">1.6</x_radius>
      <y_radius unit="M">1.6</y_radius>
      <z_radius unit="M">1.6</z_radius>
      <max_overpressure unit="LBS/FT2">10.0</max_overpressure>
      <valve_coefficient unit="FT4*SEC/SLUG">2.0</valve_coefficient>
      <fullness>0.3</fullness>
      <heat>
        <function name="buoyant_forces/gas-cell/dU_conduction">
          <product>
            <value>0.3</value> <!-- conductance times surface, lbs ft / (s R) -->
            <difference>
              <property>atmosphere/T-R</property>
              <property>buoyant_forces/gas-cell/temp-R</property>
            </difference>
          </product>
        </function>
      </heat>
      <ballonet>
        <location unit="IN"> <x>0.0</x> <y>0.0</y> <z>-30.0</z> </location>
        <x_radius unit="FT">1.5</x_radius>
        <y_radius unit="FT">1.5</y_radius>
        <z_radius unit="FT">1.0</z_radius>
        <max_overpressure unit="LBS/FT2">5.0</max_overpressure>
        <valve_coefficient unit="FT4*SEC/SLUG">1.0</valve_coefficient>
        <fullness>0.1</fullness>
        <blower_input>
          <function name="buoyant_forces/gas-cell/ballonet/blower-ft3_sec">
            <product>
              <property>fcs/blower-cmd-norm</property>
              <value>0.4</value>
            </product>
          </function>
        </blower_input>
      </ballonet>
    </gas_cell>
  </buoyant_forces>

  <flight_control name="survey_aerostat">
    <property value="0">fcs/blower-cmd-norm</property>
    <channel name="Blower">
      <pure_gain name="fcs/blower-cmd-norm-gain">
        <input>fcs/blower-cmd-norm</input>
        <gain>1.0</gain>
      </pure_gain>
    </channel>
  </flight_control>

  <aerodynamics>
    <function name="metrics/envelope-radius-ft">
      <description>Radius of the sphere of the envelope's volume</description>
      <pow>
        <product>
          <value>0.238732414</value>
          <property>buoyant_forces/gas-cell/volume-ft3</property>
        </product>
        <value>0.333333333</value>
      </pow>
    </function>
    <axis name="DRAG">
      <function name="aero/force/envelope_drag">
        <description>Drag of a sphere: qbar x frontal area x 0.5</description>
        <product>
          <value>0.5</value>
          <value>3.14159265</value>
          <property>metrics/envelope-radius-ft</property>
          <property>metrics/envelope-radius-ft</property>
          <property>aero/qbar-psf</property>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll_damping">
        <product>
          <property>velocities/p-aero-rad_sec</property>
          <value>-2.0</value>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch_damping">
        <product>
          <property>velocities/q-aero-rad_sec</property>
          <value>-2.0</value>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw_damping">
        <product>
          <property>velocities/r-aero-rad_sec</property>
          <value>-2.0</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
