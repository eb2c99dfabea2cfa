<?xml version="1.0"?>
<!--
  avsim helicopter_uav: a 200 kg class unmanned helicopter of the Schiebel Camcopter S-100 kind
  (3.4 m two-bladed main rotor, 0.6 m tail rotor 2 m aft of the main rotor shaft, a 65 hp class
  two-stroke piston engine geared 5.45:1 to the main rotor). Written for avsim from published class
  figures and textbook estimates (data/README.md lists how each was obtained).
  Structural frame: metres, x aft from the nose, y right, z up.

  JSBSim's <rotor> thruster: engine 0 drives the main rotor; engine 1 is the placeholder engine of
  the tail rotor, whose speed follows the main rotor (<ExternalRPM> 0 in its file). A simple
  stability augmentation (as JSBSim's helicopters carry one) holds attitude, heading, height and
  rotor speed, around trim values a script sets:
    ap/collective-trim-rad, ap/longitudinal-trim-rad, ap/lateral-trim-rad, ap/pedal-trim-rad,
    ap/throttle-trim-norm, ap/theta-ref-rad, ap/phi-ref-rad, ap/psi-ref-rad, ap/h-ref-ft,
    ap/rotor-rpm-ref, ap/u-gain (ground speed hold, rad of cyclic per ft/s).
  Sign conventions are JSBSim's rotor's: positive longitudinal cyclic tilts the disc forward (nose
  down), positive lateral cyclic to the right (roll right), positive tail rotor collective pushes
  the tail right (nose left).
-->
<fdm_config name="helicopter_uav" version="2.0" release="BETA">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-25</filecreationdate>
    <version>1.0</version>
    <description>200 kg class unmanned helicopter: 3.4 m main rotor, 0.6 m tail rotor, 65 hp two-stroke</description>
    <reference refID="none" author="see data/README.md" title="sources of every figure" date="2026"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2">0.50</wingarea>
    <wingspan unit="M">1.00</wingspan>
    <chord unit="M">0.50</chord>
    <htailarea unit="M2">0.0</htailarea>
    <htailarm unit="M">0.0</htailarm>
    <vtailarea unit="M2">0.10</vtailarea>
    <vtailarm unit="M">2.00</vtailarm>
    <location name="AERORP" unit="M">
      <x>1.200</x>
      <y>0.000</y>
      <z>0.500</z>
    </location>
    <location name="EYEPOINT" unit="M">
      <x>0.300</x>
      <y>0.000</y>
      <z>0.400</z>
    </location>
    <location name="VRP" unit="M">
      <x>1.200</x>
      <y>0.000</y>
      <z>0.500</z>
    </location>
  </metrics>

  <mass_balance>
    <ixx unit="SLUG*FT2">15.0</ixx>
    <iyy unit="SLUG*FT2">44.0</iyy>
    <izz unit="SLUG*FT2">37.0</izz>
    <ixz unit="SLUG*FT2">0.0</ixz>
    <emptywt unit="KG">170.0</emptywt>
    <location name="CG" unit="M">
      <x>1.200</x>
      <y>0.000</y>
      <z>0.500</z>
    </location>
    <pointmass name="Payload (sensor turret)">
      <weight unit="KG">10.0</weight>
      <location unit="M">
        <x>0.600</x>
        <y>0.000</y>
        <z>0.250</z>
      </location>
    </pointmass>
  </mass_balance>

  <ground_reactions>
    <contact type="STRUCTURE" name="LEFT_SKID_FRONT">
      <location unit="M"><x>0.700</x><y>-0.500</y><z>0.000</z></location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <spring_coeff unit="LBS/FT">3000.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">300.0</damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_SKID_FRONT">
      <location unit="M"><x>0.700</x><y>0.500</y><z>0.000</z></location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <spring_coeff unit="LBS/FT">3000.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">300.0</damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_SKID_REAR">
      <location unit="M"><x>1.700</x><y>-0.500</y><z>0.000</z></location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <spring_coeff unit="LBS/FT">3000.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">300.0</damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_SKID_REAR">
      <location unit="M"><x>1.700</x><y>0.500</y><z>0.000</z></location>
      <static_friction>0.80</static_friction>
      <dynamic_friction>0.50</dynamic_friction>
      <spring_coeff unit="LBS/FT">3000.0</spring_coeff>
      <damping_coeff unit="LBS/FT/SEC">300.0</damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="twostroke_65hp">
      <location unit="M"><x>1.300</x><y>0.000</y><z>0.600</z></location>
      <feed>0</feed>
      <thruster file="heli_main_rotor_34m">
        <sense>1</sense>
        <location unit="M"><x>1.200</x><y>0.000</y><z>1.100</z></location>
        <orient unit="DEG">
          <roll>0</roll>
          <pitch>90</pitch>
          <yaw>0</yaw>
        </orient>
      </thruster>
    </engine>
    <engine file="electric_1hp_dummy">
      <location unit="M"><x>3.200</x><y>0.000</y><z>0.900</z></location>
      <thruster file="heli_tail_rotor_06m">
        <sense>1</sense>
        <location unit="M"><x>3.200</x><y>-0.150</y><z>0.900</z></location>
        <orient unit="DEG">
          <roll>0</roll>
          <pitch>0</pitch>
          <yaw>90</yaw>
        </orient>
      </thruster>
    </engine>
    <tank type="FUEL" number="0">
      <location unit="M"><x>1.200</x><y>0.000</y><z>0.500</z></location>
      <capacity unit="KG">25.0</capacity>
      <contents unit="KG">20.0</contents>
    </tank>
  </propulsion>

  <flight_control name="FCS: helicopter_uav">
    <property value="0.0">ap/collective-trim-rad</property>
    <property value="0.0">ap/longitudinal-trim-rad</property>
    <property value="0.0">ap/lateral-trim-rad</property>
    <property value="0.0">ap/pedal-trim-rad</property>
    <property value="0.5">ap/throttle-trim-norm</property>
    <property value="0.0">ap/theta-ref-rad</property>
    <property value="0.0">ap/phi-ref-rad</property>
    <property value="1.5708">ap/psi-ref-rad</property>
    <property value="0.0">ap/h-ref-ft</property>
    <property value="1100.0">ap/rotor-rpm-ref</property>
    <property value="0.0">ap/u-gain</property>

    <channel name="Collective">
      <fcs_function name="fcs/collective-cmd-rad">
        <description>collective: trim + height hold (0.004 rad/ft) - climb damping (0.006 rad per ft/s)</description>
        <function>
          <sum>
            <property>ap/collective-trim-rad</property>
            <product>
              <value>0.004</value>
              <difference>
                <property>ap/h-ref-ft</property>
                <property>position/h-sl-ft</property>
              </difference>
            </product>
            <product>
              <value>-0.006</value>
              <property>velocities/h-dot-fps</property>
            </product>
          </sum>
        </function>
        <clipto>
          <min>0.0</min>
          <max>0.35</max>
        </clipto>
        <output>propulsion/engine[0]/collective-ctrl-rad</output>
      </fcs_function>
    </channel>

    <channel name="Cyclic">
      <fcs_function name="fcs/longitudinal-cmd-rad">
        <description>longitudinal cyclic: trim + pitch attitude (0.15) + pitch rate (0.07 s) feedback,
          minus ap/u-gain times the forward ground speed (rad per ft/s: a hover's speed hold)</description>
        <function>
          <sum>
            <property>ap/longitudinal-trim-rad</property>
            <product>
              <value>-1.0</value>
              <property>ap/u-gain</property>
              <property>velocities/u-fps</property>
            </product>
            <product>
              <value>0.15</value>
              <difference>
                <property>attitude/theta-rad</property>
                <property>ap/theta-ref-rad</property>
              </difference>
            </product>
            <product>
              <value>0.07</value>
              <property>velocities/q-rad_sec</property>
            </product>
          </sum>
        </function>
        <clipto>
          <min>-0.15</min>
          <max>0.15</max>
        </clipto>
        <output>propulsion/engine[0]/longitudinal-ctrl-rad</output>
      </fcs_function>
      <fcs_function name="fcs/lateral-cmd-rad">
        <description>lateral cyclic: trim - roll attitude (0.08) - roll rate (0.04 s) feedback -
          ap/u-gain times the sideways ground speed</description>
        <function>
          <sum>
            <property>ap/lateral-trim-rad</property>
            <product>
              <value>-1.0</value>
              <property>ap/u-gain</property>
              <property>velocities/v-fps</property>
            </product>
            <product>
              <value>-0.08</value>
              <difference>
                <property>attitude/phi-rad</property>
                <property>ap/phi-ref-rad</property>
              </difference>
            </product>
            <product>
              <value>-0.04</value>
              <property>velocities/p-rad_sec</property>
            </product>
          </sum>
        </function>
        <clipto>
          <min>-0.15</min>
          <max>0.15</max>
        </clipto>
        <output>propulsion/engine[0]/lateral-ctrl-rad</output>
      </fcs_function>
    </channel>

    <channel name="Pedal">
      <fcs_function name="fcs/pedal-cmd-rad">
        <description>tail rotor collective: trim + heading (0.25) + yaw rate (0.12 s) feedback</description>
        <function>
          <sum>
            <property>ap/pedal-trim-rad</property>
            <product>
              <value>0.25</value>
              <difference>
                <property>attitude/psi-rad</property>
                <property>ap/psi-ref-rad</property>
              </difference>
            </product>
            <product>
              <value>0.12</value>
              <property>velocities/r-rad_sec</property>
            </product>
          </sum>
        </function>
        <clipto>
          <min>-0.2</min>
          <max>0.4</max>
        </clipto>
        <output>propulsion/engine[1]/antitorque-ctrl-rad</output>
      </fcs_function>
    </channel>

    <channel name="Engine">
      <fcs_function name="fcs/throttle-governor">
        <description>rotor speed governor: throttle trim + 0.005 per rpm below the reference</description>
        <function>
          <sum>
            <property>ap/throttle-trim-norm</property>
            <product>
              <value>0.005</value>
              <difference>
                <property>ap/rotor-rpm-ref</property>
                <property>propulsion/engine[0]/rotor-rpm</property>
              </difference>
            </product>
          </sum>
        </function>
        <clipto>
          <min>0.0</min>
          <max>1.0</max>
        </clipto>
        <output>fcs/throttle-pos-norm[0]</output>
      </fcs_function>
      <pure_gain name="fcs/tail-throttle">
        <input>fcs/throttle-cmd-norm[1]</input>
        <gain>1</gain>
        <output>fcs/throttle-pos-norm[1]</output>
      </pure_gain>
      <switch name="Mixture Position">
        <description>Fixed-jet carburettor: full rich unless a positive mixture command is set.</description>
        <default value="1.0"/>
        <test logic="AND" value="fcs/mixture-cmd-norm">
          fcs/mixture-cmd-norm gt 0.0
        </test>
        <output>fcs/mixture-pos-norm</output>
      </switch>
    </channel>
  </flight_control>

  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_fuselage">
        <description>Fuselage and skids: 0.5 m2 equivalent flat plate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>1.0</value>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side_beta">
        <description>Side force of fuselage and fin</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <value>-1.5</value>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw_beta">
        <description>Weathercock stability of the tail fin (0.1 m2 at 2 m)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <value>0.5</value>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
