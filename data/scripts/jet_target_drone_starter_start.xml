<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): at rest on its skids, engine off: starter at t = 2 s, fuel on once N2 passes 15 %, throttle to 0.3 once N2 passes 55 % (thrust below the skids' static friction), 120 s in all. -->
<runscript name="jet_target_drone_starter_start">
  <description>jet target drone (1000 lbf turbojet): at rest on its skids, engine off: starter at t = 2 s, fuel on once N2 passes 15 %, throttle to 0.3 once N2 passes 55 % (thrust below the skids' static friction), 120 s in all.</description>
  <use aircraft="jet_target_drone" initialize="ground"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Starter">
      <condition>simulation/sim-time-sec ge 2.0</condition>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="Fuel on">
      <condition>propulsion/engine/n2 ge 15.0</condition>
      <set name="propulsion/cutoff_cmd" value="0"/>
    </event>
    <event name="Throttle">
      <condition>propulsion/engine/n2 ge 55.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.3" action="FG_RAMP" tc="2.0"/>
    </event>
  </run>
</runscript>
