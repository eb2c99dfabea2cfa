<?xml version="1.0"?>
<!-- avsim: Cessna-172-class light aircraft: landing from 12 ft on short final (60 kt, 3 deg
     descent), engine off, held off with a little up elevator, touchdown on the mains, then
     full wheel brakes from 6 s to the stop; 30 s. -->
<runscript name="light_aircraft_landing">
  <description>Light aircraft landing: touchdown from short final, braked rollout to a stop.</description>
  <use aircraft="light_aircraft" initialize="short_final"/>
  <run start="0.0" end="30.0" dt="0.00833333333">
    <event name="Hold-off">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/elevator-cmd-norm" value="-0.1"/>
    </event>
    <event name="Brakes">
      <condition>simulation/sim-time-sec ge 6.0</condition>
      <set name="fcs/elevator-cmd-norm" value="0"/>
      <set name="fcs/left-brake-cmd-norm" value="1"/>
      <set name="fcs/right-brake-cmd-norm" value="1"/>
    </event>
  </run>
</runscript>
