<?xml version="1.0"?>
<!-- avsim: turboprop UAV (240 shp turboprop, constant-speed propeller): from 110 kt at 5000 ft with the engine running (JSBSim's turboprop gives no power while trimming, so no trim), throttle 0.6 and the governor at 2000 rpm; throttle 0.9 at t = 60 s, 120 s in all. -->
<runscript name="turboprop_uav_cruise">
  <description>turboprop UAV: from 110 kt at 5000 ft, engine running, throttle 0.6, governor 2000 rpm; throttle 0.9 at t = 60 s, 120 s in all.</description>
  <use aircraft="turboprop_uav" initialize="cruise"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Controls">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.6"/>
      <set name="fcs/advance-cmd-norm" value="0.6"/>
      <set name="fcs/elevator-cmd-norm" value="-0.05"/>
    </event>
    <event name="Power up">
      <condition>simulation/sim-time-sec ge 60.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.9" action="FG_RAMP" tc="2.0"/>
    </event>
  </run>
</runscript>
