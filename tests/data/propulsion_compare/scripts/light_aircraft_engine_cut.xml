<?xml version="1.0"?>
<!-- avsim: the light aircraft released at 80 kt with its engine running (no trim), throttle 0.1,
     magnetos off at 3 s: the propeller windmills on, 30 s -->
<runscript name="light_aircraft_engine_cut">
  <use aircraft="light_aircraft" initialize="glide_running_equator"/>
  <run start="0.0" end="30.0" dt="0.00833333333">
    <event name="idle">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="0.1"/>
    </event>
    <event name="cut">
      <condition>simulation/sim-time-sec ge 3.0</condition>
      <set name="propulsion/magneto_cmd" value="0"/>
    </event>
  </run>
</runscript>
