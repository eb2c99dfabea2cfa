<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): trim, throttle -0.15 at t = 10 s (spool-down), +0.15 back at t = 40 s (spool-up), 120 s in all. -->
<runscript name="jet_target_drone_throttle_step">
  <description>jet target drone (1000 lbf turbojet): trim, throttle -0.15 at t = 10 s (spool-down), +0.15 back at t = 40 s (spool-up), 120 s in all.</description>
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
    <event name="Throttle down">
      <condition>simulation/sim-time-sec ge 10.0</condition>
      <set name="fcs/throttle-cmd-norm" value="-0.15" action="FG_STEP" type="FG_DELTA"/>
    </event>
    <event name="Throttle up">
      <condition>simulation/sim-time-sec ge 40.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.15" action="FG_STEP" type="FG_DELTA"/>
    </event>
  </run>
</runscript>
