<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): trim at 250 kt and 10000 ft, then 120 s hands off. -->
<runscript name="jet_target_drone_cruise">
  <description>jet target drone (1000 lbf turbojet): trim at 250 kt and 10000 ft, then 120 s hands off.</description>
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
  </run>
</runscript>
