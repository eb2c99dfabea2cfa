<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): trim, then throttle 0.8 from t = 5 s: accelerates and climbs (thrust against Mach and altitude), 120 s in all. -->
<runscript name="jet_target_drone_power_climb">
  <description>jet target drone (1000 lbf turbojet): trim, then throttle 0.8 from t = 5 s: accelerates and climbs (thrust against Mach and altitude), 120 s in all.</description>
  <use aircraft="jet_target_drone" initialize="cruise"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Trim">
      <description>Full trim (simulation/do_simple_trim = 1) at the initial condition.</description>
      <condition>simulation/sim-time-sec ge 0.00</condition>
      <set name="simulation/do_simple_trim" value="1"/>
      <notify>
        <property>velocities/vtrue-kts</property>
        <property>fcs/throttle-cmd-norm</property>
        <property>propulsion/engine/n2</property>
        <property>propulsion/engine/thrust-lbs</property>
      </notify>
    </event>
    <event name="Full power">
      <condition>simulation/sim-time-sec ge 5.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.8" action="FG_RAMP" tc="1.0"/>
    </event>
  </run>
</runscript>
