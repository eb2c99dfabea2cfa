<?xml version="1.0"?>
<!-- avsim: Cessna-172-class light aircraft: engine start on the brakes, taxi at part throttle,
     nose wheel steered full right (10 deg) from 10 s, then the right brake alone; 40 s. -->
<runscript name="light_aircraft_taxi_turn">
  <description>Light aircraft taxi: part throttle, nose-wheel steering full right, then differential braking.</description>
  <use aircraft="light_aircraft" initialize="runway"/>
  <run start="0.0" end="40.0" dt="0.00833333333">
    <event name="Engine start on the brakes">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="1"/>
      <set name="fcs/left-brake-cmd-norm" value="1"/>
      <set name="fcs/right-brake-cmd-norm" value="1"/>
      <set name="propulsion/magneto_cmd" value="3"/>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="Starter off, taxi power">
      <condition>simulation/sim-time-sec ge 2.0</condition>
      <set name="propulsion/starter_cmd" value="0"/>
      <set name="fcs/throttle-cmd-norm" value="0.45"/>
    </event>
    <event name="Brake release">
      <condition>simulation/sim-time-sec ge 4.0</condition>
      <set name="fcs/left-brake-cmd-norm" value="0"/>
      <set name="fcs/right-brake-cmd-norm" value="0"/>
    </event>
    <event name="Steer right">
      <condition>simulation/sim-time-sec ge 10.0</condition>
      <set name="fcs/steer-cmd-norm" value="1"/>
    </event>
    <event name="Right brake">
      <condition>simulation/sim-time-sec ge 25.0</condition>
      <set name="fcs/steer-cmd-norm" value="0"/>
      <set name="fcs/right-brake-cmd-norm" value="0.6"/>
    </event>
  </run>
</runscript>
