<?xml version="1.0"?>
<!-- avsim: helicopter UAV (200 kg class): engine start on the ground, rotor run-up, lift-off, then
     forward flight: the stability augmentation holds a nose-down pitch attitude and 60 ft. -->
<runscript name="helicopter_uav_forward">
  <description>helicopter UAV: start, run-up, lift-off, forward flight accelerating to about 40 kt at 60 ft.</description>
  <use aircraft="helicopter_uav" initialize="hover"/>
  <run start="0.0" end="80.0" dt="0.00833333333">
    <event name="Start">
      <description>Magnetos on, starter engaged; collective at about zero thrust (height reference on the ground).</description>
      <condition>simulation/sim-time-sec ge 0.00</condition>
      <set name="propulsion/magneto_cmd" value="3"/>
      <set name="propulsion/starter_cmd" value="1"/>
      <set name="ap/collective-trim-rad" value="0.09"/>
      <set name="ap/pedal-trim-rad" value="0.05"/>
      <set name="ap/h-ref-ft" value="1.57"/>
      <set name="ap/psi-ref-rad" value="1.5708"/>
    </event>
    <event name="Engine running">
      <condition>propulsion/engine[0]/set-running ge 1</condition>
      <set name="propulsion/starter_cmd" value="0"/>
      <notify>
        <property>propulsion/engine[0]/rotor-rpm</property>
        <property>propulsion/engine[0]/engine-rpm</property>
      </notify>
    </event>
    <event name="Lift-off">
      <description>Collective trim for the hover and a 30 ft height reference.</description>
      <condition>simulation/sim-time-sec ge 15.0</condition>
      <set name="ap/collective-trim-rad" value="0.24"/>
      <set name="ap/pedal-trim-rad" value="0.15"/>
      <set name="ap/h-ref-ft" value="30.0"/>
    </event>
    <event name="Nose down">
      <description>Pitch attitude reference 5 deg nose down and a 60 ft height reference: the
        helicopter accelerates forward.</description>
      <condition>simulation/sim-time-sec ge 25.0</condition>
      <set name="ap/theta-ref-rad" value="-0.0873"/>
      <set name="ap/h-ref-ft" value="60.0"/>
    </event>
    <event name="Level off">
      <description>Pitch reference 2 deg nose down: the speed settles.</description>
      <condition>simulation/sim-time-sec ge 45.0</condition>
      <set name="ap/theta-ref-rad" value="-0.035"/>
    </event>
  </run>
</runscript>
