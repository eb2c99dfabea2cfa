<?xml version="1.0"?>
<!--
  avsim tactical_uav: the default vehicle. A tactical fixed-wing UAV of the Sagem Sperwer class
  (4.2 m span, 3.5 m length, 315 kg as loaded here, 330 kg maximum, two-cylinder two-stroke engine of
  about 48 kW driving a pusher propeller through a 2.62:1 reduction). Written for avsim; the figures
  are class estimates from published data (data/README.md lists how each was obtained).
  Structural frame: metres, x aft from the nose, y right, z up.
  Control sign convention (JSBSim's): elevator positive = trailing edge down (nose down),
  aileron positive = right roll, rudder positive = trailing edge left (nose left).
-->
<fdm_config name="tactical_uav" version="2.0" release="BETA">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-14</filecreationdate>
    <version>1.0</version>
    <description>Tactical fixed-wing UAV of the Sagem Sperwer class: 4.2 m span, about 315 kg, 65 hp two-stroke pusher</description>
    <reference refID="none" author="see data/README.md" title="sources of every figure" date="2026"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2">4.2000</wingarea>
    <wingspan unit="M">4.2000</wingspan>
    <chord unit="M">1.0000</chord>
    <htailarea unit="M2">0.8000</htailarea>
    <htailarm unit="M">1.6000</htailarm>
    <vtailarea unit="M2">0.5000</vtailarea>
    <vtailarm unit="M">1.6000</vtailarm>
    <location name="AERORP" unit="M">
      <x>1.550</x>
      <y>0.000</y>
      <z>0.000</z>
    </location>
    <location name="EYEPOINT" unit="M">
      <x>0.300</x>
      <y>0.000</y>
      <z>0.050</z>
    </location>
    <location name="VRP" unit="M">
      <x>1.550</x>
      <y>0.000</y>
      <z>0.000</z>
    </location>
  </metrics>

  <mass_balance>
    <ixx unit="SLUG*FT2">57.5298</ixx>
    <iyy unit="SLUG*FT2">92.1953</iyy>
    <izz unit="SLUG*FT2">118.0099</izz>
    <ixz unit="SLUG*FT2">0.0000</ixz>
    <emptywt unit="KG">225.000</emptywt>
    <location name="CG" unit="M">
      <x>1.550</x>
      <y>0.000</y>
      <z>0.000</z>
    </location>
    <pointmass name="Payload (sensor turret)">
      <weight unit="KG">50.000</weight>
      <location unit="M">
        <x>1.350</x>
        <y>0.000</y>
        <z>-0.150</z>
      </location>
    </pointmass>
  </mass_balance>

  <ground_reactions>
    <contact type="BOGEY" name="NOSE">
      <location unit="M">
        <x>0.500</x>
        <y>0.000</y>
        <z>-0.450</z>
      </location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <rolling_friction>0.02</rolling_friction>
      <spring_coeff unit="LBS/FT">1300.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">80.0</damping_coeff>
      <max_steer unit="DEG">10.0</max_steer>
      <brake_group>NONE</brake_group>
      <retractable>0</retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="M">
        <x>1.800</x>
        <y>-0.600</y>
        <z>-0.450</z>
      </location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <rolling_friction>0.02</rolling_friction>
      <spring_coeff unit="LBS/FT">2800.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">150.0</damping_coeff>
      <max_steer unit="DEG">0.0</max_steer>
      <brake_group>LEFT</brake_group>
      <retractable>0</retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="M">
        <x>1.800</x>
        <y>0.600</y>
        <z>-0.450</z>
      </location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <rolling_friction>0.02</rolling_friction>
      <spring_coeff unit="LBS/FT">2800.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">150.0</damping_coeff>
      <max_steer unit="DEG">0.0</max_steer>
      <brake_group>RIGHT</brake_group>
      <retractable>0</retractable>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="twostroke_65hp">
      <location unit="M">
        <x>2.900</x>
        <y>0.000</y>
        <z>0.000</z>
      </location>
      <orient unit="DEG">
        <roll>0</roll>
        <pitch>0</pitch>
        <yaw>0</yaw>
      </orient>
      <feed>0</feed>
      <thruster file="prop_59in_pusher">
        <sense>1</sense>
        <location unit="M">
          <x>3.300</x>
          <y>0.000</y>
          <z>0.000</z>
        </location>
        <orient unit="DEG">
          <roll>0</roll>
          <pitch>0</pitch>
          <yaw>0</yaw>
        </orient>
      </thruster>
    </engine>
    <tank type="FUEL" number="0">
      <location unit="M">
        <x>1.550</x>
        <y>0.000</y>
        <z>0.050</z>
      </location>
      <capacity unit="KG">45.000</capacity>
      <contents unit="KG">40.000</contents>
    </tank>
  </propulsion>

  <flight_control name="FCS: tactical_uav">

    <channel name="Pitch">
      <summer name="Pitch Trim Sum">
        <input>fcs/elevator-cmd-norm</input>
        <input>fcs/pitch-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/pitch-trim-sum</output>
      </summer>
      <aerosurface_scale name="Elevator Control">
        <input>fcs/pitch-trim-sum</input>
        <range>
          <min>-0.3491</min>
          <max>0.3491</max>
        </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Elevator Position Normalized">
        <input>fcs/elevator-pos-rad</input>
        <domain>
          <min>-0.3491</min>
          <max>0.3491</max>
        </domain>
        <range>
          <min>-1</min>
          <max>1</max>
        </range>
        <output>fcs/elevator-pos-norm</output>
      </aerosurface_scale>
    </channel>

    <channel name="Roll">
      <summer name="Roll Trim Sum">
        <input>fcs/aileron-cmd-norm</input>
        <input>fcs/roll-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/roll-trim-sum</output>
      </summer>
      <aerosurface_scale name="Left Aileron Control">
        <input>fcs/roll-trim-sum</input>
        <range>
          <min>-0.2094</min>
          <max>0.2094</max>
        </range>
        <output>fcs/left-aileron-pos-rad</output>
      </aerosurface_scale>
      <pure_gain name="Right Aileron Control">
        <input>fcs/left-aileron-pos-rad</input>
        <gain>-1</gain>
        <output>fcs/right-aileron-pos-rad</output>
      </pure_gain>
    </channel>

    <channel name="Yaw">
      <summer name="Rudder Command Sum">
        <input>fcs/rudder-cmd-norm</input>
        <input>fcs/yaw-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/rudder-command-sum</output>
      </summer>
      <aerosurface_scale name="Rudder Control">
        <input>fcs/rudder-command-sum</input>
        <range>
          <min>-0.3491</min>
          <max>0.3491</max>
        </range>
        <output>fcs/rudder-pos-rad</output>
      </aerosurface_scale>
    </channel>

    <channel name="Engine">
      <pure_gain name="Throttle Position">
        <input>fcs/throttle-cmd-norm</input>
        <gain>1</gain>
        <clipto>
          <min>0</min>
          <max>1</max>
        </clipto>
        <output>fcs/throttle-pos-norm</output>
      </pure_gain>
      <switch name="Mixture Position">
        <description>Carburettor with a fixed main jet and no mixture lever: a zero (unset)
          mixture command gives the jet's full-rich mixture; a positive command overrides it.</description>
        <default value="1.0"/>
        <test logic="AND" value="fcs/mixture-cmd-norm">
          fcs/mixture-cmd-norm gt 0.0
        </test>
        <output>fcs/mixture-pos-norm</output>
      </switch>
    </channel>

  </flight_control>

  <aerodynamics>

    <axis name="LIFT">
      <function name="aero/force/Lift_alpha">
        <description>Lift due to alpha (basic wing-body-tail, stalls)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
            <table>
              <independentVar lookup="row">aero/alpha-rad</independentVar>
              <tableData>
                   -1.5708      0.0000
                   -1.0472     -0.7500
                   -0.6981     -0.8500
                   -0.4363     -0.7500
                   -0.3700     -0.8011
                   -0.3002     -0.9425
                   -0.2478     -0.7174
                   -0.0698      0.0498
                    0.0000      0.3500
                    0.0698      0.6502
                    0.1396      0.9504
                    0.2286      1.3300
                    0.2443      1.4200
                    0.2618      1.4500
                    0.2880      1.3700
                    0.3316      1.1600
                    0.4014      1.0150
                    0.5236      0.9642
                    0.7854      0.8500
                    1.0472      0.6500
                    1.3090      0.3500
                    1.5708      0.0000
              </tableData>
            </table>
        </product>
      </function>
      <function name="aero/force/Lift_pitch_rate">
        <description>Lift due to pitch rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <value>4</value>
        </product>
      </function>
      <function name="aero/force/Lift_alpha_rate">
        <description>Lift due to alpha rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ci2vel</property>
          <property>aero/alphadot-rad_sec</property>
          <value>1.5</value>
        </product>
      </function>
      <function name="aero/force/Lift_elevator">
        <description>Lift due to elevator deflection</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/elevator-pos-rad</property>
          <value>0.35</value>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <function name="aero/force/Drag_alpha">
        <description>Drag: parasite plus induced, flat-plate past the stall</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
            <table>
              <independentVar lookup="row">aero/alpha-rad</independentVar>
              <tableData>
                   -1.5708      1.2850
                   -1.0472      0.9725
                   -0.6981      0.5515
                   -0.4363      0.2583
                   -0.3700      0.2474
                   -0.3002      0.2474
                   -0.2478      0.0870
                   -0.0698      0.0353
                    0.0000      0.0474
                    0.0698      0.0777
                    0.1396      0.1262
                    0.2286      0.2137
                    0.2443      0.2387
                    0.2618      0.2474
                    0.2880      0.2474
                    0.3316      0.2474
                    0.4014      0.2474
                    0.5236      0.3475
                    0.7854      0.6600
                    1.0472      0.9725
                    1.3090      1.2013
                    1.5708      1.2850
              </tableData>
            </table>
        </product>
      </function>
      <function name="aero/force/Drag_beta">
        <description>Drag due to sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <abs><property>aero/beta-rad</property></abs>
          <value>0.15</value>
        </product>
      </function>
      <function name="aero/force/Drag_elevator">
        <description>Drag due to elevator deflection</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <abs><property>fcs/elevator-pos-rad</property></abs>
          <value>0.05</value>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/Side_beta">
        <description>Side force due to sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <value>-0.35</value>
        </product>
      </function>
      <function name="aero/force/Side_roll_rate">
        <description>Side force due to roll rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-0.03</value>
        </product>
      </function>
      <function name="aero/force/Side_yaw_rate">
        <description>Side force due to yaw rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>0.2</value>
        </product>
      </function>
      <function name="aero/force/Side_rudder">
        <description>Side force due to rudder</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/rudder-pos-rad</property>
          <value>0.15</value>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/Roll_beta">
        <description>Roll moment due to sideslip (dihedral effect)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>-0.18</value>
        </product>
      </function>
      <function name="aero/moment/Roll_damp">
        <description>Roll moment due to roll rate (damping)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-0.45</value>
        </product>
      </function>
      <function name="aero/moment/Roll_yaw_rate">
        <description>Roll moment due to yaw rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>0.1</value>
        </product>
      </function>
      <function name="aero/moment/Roll_aileron">
        <description>Roll moment due to aileron (positive: right wing down)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/left-aileron-pos-rad</property>
          <value>0.15</value>
        </product>
      </function>
      <function name="aero/moment/Roll_rudder">
        <description>Roll moment due to rudder</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/rudder-pos-rad</property>
          <value>0.005</value>
        </product>
      </function>
      <function name="aero/moment/Roll_rigging">
        <description>Roll moment of the wing rigging (left wing washed in) that offsets most of the engine torque at cruise</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <value>0.0045</value>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/Pitch_alpha">
        <description>Pitch moment due to alpha (includes Cm0)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
            <table>
              <independentVar lookup="row">aero/alpha-rad</independentVar>
              <tableData>
                   -0.5236      0.3494
                   -0.3491      0.2494
                    0.0000      0.0400
                    0.2618     -0.1171
                    0.3491     -0.3694
                    0.7854     -0.5003
                    1.5708     -0.7360
              </tableData>
            </table>
        </product>
      </function>
      <function name="aero/moment/Pitch_elevator">
        <description>Pitch moment due to elevator</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>fcs/elevator-pos-rad</property>
          <value>-1</value>
        </product>
      </function>
      <function name="aero/moment/Pitch_damp">
        <description>Pitch moment due to pitch rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <value>-10</value>
        </product>
      </function>
      <function name="aero/moment/Pitch_alpha_rate">
        <description>Pitch moment due to alpha rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>aero/alphadot-rad_sec</property>
          <value>-4</value>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/Yaw_beta">
        <description>Yaw moment due to sideslip (weathercock)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>0.09</value>
        </product>
      </function>
      <function name="aero/moment/Yaw_roll_rate">
        <description>Yaw moment due to roll rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value>-0.04</value>
        </product>
      </function>
      <function name="aero/moment/Yaw_damp">
        <description>Yaw moment due to yaw rate (damping)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value>-0.18</value>
        </product>
      </function>
      <function name="aero/moment/Yaw_aileron">
        <description>Adverse yaw due to aileron</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/left-aileron-pos-rad</property>
          <value>-0.01</value>
        </product>
      </function>
      <function name="aero/moment/Yaw_rudder">
        <description>Yaw moment due to rudder (positive: trailing edge left, nose left)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>fcs/rudder-pos-rad</property>
          <value>-0.07</value>
        </product>
      </function>
    </axis>

  </aerodynamics>

</fdm_config>
