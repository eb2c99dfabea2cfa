<?xml version="1.0"?>
<!-- avsim: the light aircraft released at 80 kt with its engine off and the propeller at rest;
     at 5 s the magnetos on both and the starter engaged, released at 8 s, throttle 0.5 -->
<runscript name="light_aircraft_airstart">
  <use aircraft="light_aircraft" initialize="glide_equator"/>
  <run start="0.0" end="40.0" dt="0.00833333333">
    <event name="controls">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="0.5"/>
    </event>
    <event name="start">
      <condition>simulation/sim-time-sec ge 5.0</condition>
      <set name="propulsion/magneto_cmd" value="3"/>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="starter off">
      <condition>simulation/sim-time-sec ge 8.0</condition>
      <set name="propulsion/starter_cmd" value="0"/>
    </event>
  </run>
</runscript>
