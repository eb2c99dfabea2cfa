<?xml version="1.0"?>
<!-- avsim: turboprop UAV: engine off at 110 kt and 5000 ft (gliding): starter at t = 2 s, fuel on at t = 8 s, throttle 0.8 at t = 20 s, 120 s in all. -->
<runscript name="turboprop_uav_start">
  <description>turboprop UAV: engine off at 110 kt and 5000 ft: starter at t = 2 s, fuel on at t = 8 s, throttle 0.8 at t = 20 s, 120 s in all.</description>
  <use aircraft="turboprop_uav" initialize="reset00"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Controls">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/advance-cmd-norm" value="0.6"/>
      <set name="fcs/elevator-cmd-norm" value="-0.05"/>
    </event>
    <event name="Starter">
      <condition>simulation/sim-time-sec ge 2.0</condition>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="Fuel on">
      <condition>simulation/sim-time-sec ge 8.0</condition>
      <set name="propulsion/cutoff_cmd" value="0"/>
    </event>
    <event name="Throttle">
      <condition>simulation/sim-time-sec ge 20.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.8" action="FG_RAMP" tc="2.0"/>
    </event>
  </run>
</runscript>
