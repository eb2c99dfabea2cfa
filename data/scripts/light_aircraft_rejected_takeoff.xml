<?xml version="1.0"?>
<!-- avsim: Cessna-172-class light aircraft: rejected take-off. Run-up on the brakes, brake release
     at 4 s, take-off roll to 45 kt, then throttle back to 0.3 and full wheel brakes to the stop
     (a braked rollout like a landing's); 30 s. -->
<runscript name="light_aircraft_rejected_takeoff">
  <description>Light aircraft rejected take-off: roll to 45 kt, then brakes to a stop.</description>
  <use aircraft="light_aircraft" initialize="runway"/>
  <run start="0.0" end="30.0" dt="0.00833333333">
    <event name="Run-up on the brakes">
      <condition>simulation/sim-time-sec ge 0.0</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="1"/>
      <set name="fcs/left-brake-cmd-norm" value="1"/>
      <set name="fcs/right-brake-cmd-norm" value="1"/>
      <set name="propulsion/magneto_cmd" value="3"/>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="Starter off">
      <condition>simulation/sim-time-sec ge 2.0</condition>
      <set name="propulsion/starter_cmd" value="0"/>
    </event>
    <event name="Brake release">
      <condition>simulation/sim-time-sec ge 4.0</condition>
      <set name="fcs/left-brake-cmd-norm" value="0"/>
      <set name="fcs/right-brake-cmd-norm" value="0"/>
    </event>
    <event name="Reject">
      <condition>velocities/vc-kts ge 45.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.3"/>
      <set name="fcs/left-brake-cmd-norm" value="1"/>
      <set name="fcs/right-brake-cmd-norm" value="1"/>
      <notify>
        <property>velocities/vc-kts</property>
      </notify>
    </event>
  </run>
</runscript>
