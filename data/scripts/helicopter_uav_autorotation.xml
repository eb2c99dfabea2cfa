<?xml version="1.0"?>
<!-- avsim: helicopter UAV (200 kg class): engine start on the ground, rotor run-up, lift-off and
     climb, then the engine declutched (propulsion/engine/clutch-ctrl-norm 0) and the collective
     lowered: an autorotative descent on the windmilling rotor (its speed rises again), ending 20 ft
     above the ground. -->
<runscript name="helicopter_uav_autorotation">
  <description>helicopter UAV: start, run-up, lift-off, climb, declutch, autorotation.</description>
  <use aircraft="helicopter_uav" initialize="hover"/>
  <run start="0.0" end="48.5" dt="0.00833333333">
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
    <event name="Climb">
      <condition>simulation/sim-time-sec ge 20.0</condition>
      <set name="ap/h-ref-ft" value="200.0" action="FG_RAMP" tc="20.0"/>
    </event>
    <event name="Declutch">
      <description>Engine detached from the rotor; collective lowered (trim 0.02 rad, the height hold pulling it down): the rotor windmills in the descent.</description>
      <condition>simulation/sim-time-sec ge 45.0</condition>
      <set name="propulsion/engine[0]/clutch-ctrl-norm" value="0.0"/>
      <set name="ap/collective-trim-rad" value="0.02"/>
      <set name="ap/h-ref-ft" value="-100.0"/>
      <notify>
        <property>position/h-sl-ft</property>
        <property>propulsion/engine[0]/rotor-rpm</property>
      </notify>
    </event>
  </run>
</runscript>
