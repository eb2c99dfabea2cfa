<?xml version="1.0"?>
<!-- avsim: the light aircraft released at 80 kt with its engine off and the propeller at rest,
     hands off for 60 s. JSBSim's stopped engine holds its propeller at rest. -->
<runscript name="light_aircraft_engine_off_glide">
  <use aircraft="light_aircraft" initialize="glide_equator"/>
  <run start="0.0" end="60.0" dt="0.00833333333">
    <event name="controls">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="0"/>
    </event>
  </run>
</runscript>
