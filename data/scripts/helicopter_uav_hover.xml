<?xml version="1.0"?>
<!-- avsim: helicopter UAV (200 kg class): engine start on the ground, rotor run-up, lift-off to a
     30 ft hover held by its stability augmentation, a heading change in the hover. -->
<runscript name="helicopter_uav_hover">
  <description>helicopter UAV: start, run-up, lift-off, hover at 30 ft, heading change.</description>
  <use aircraft="helicopter_uav" initialize="hover"/>
  <run start="0.0" end="60.0" dt="0.00833333333">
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
      <set name="ap/u-gain" value="0.004"/>
    </event>
    <event name="Heading change">
      <condition>simulation/sim-time-sec ge 40.0</condition>
      <set name="ap/psi-ref-rad" value="1.7453"/>
    </event>
  </run>
</runscript>
