<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): trim, fuel cut off at t = 10 s (spool-down, glide), starter at t = 30 s (the windmilling engine sits below the 15 % N2 a relight needs), fuel on once N2 passes 20 %: the engine lights and spools up, 120 s in all. -->
<runscript name="jet_target_drone_cutoff_relight">
  <description>jet target drone (1000 lbf turbojet): trim, fuel cut off at t = 10 s (spool-down, glide), starter at t = 30 s (the windmilling engine sits below the 15 % N2 a relight needs), fuel on once N2 passes 20 %: the engine lights and spools up, 120 s in all.</description>
  <use aircraft="jet_target_drone" initialize="cruise"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Trim">
      <description>Full trim (simulation/do_simple_trim = 1) at the initial condition.</description>
      <condition>simulation/sim-time-sec ge 0.00</condition>
      <set name="simulation/do_simple_trim" value="1"/>
      <notify>
        <property>velocities/vtrue-kts</property>
        <property>fcs/throttle-cmd-norm</property>
        <property>propulsion/engine/n2</property>
        <property>propulsion/engine/thrust-lbs</property>
      </notify>
    </event>
    <event name="Cutoff">
      <condition>simulation/sim-time-sec ge 10.0</condition>
      <set name="propulsion/cutoff_cmd" value="1"/>
    </event>
    <event name="Starter">
      <condition>simulation/sim-time-sec ge 30.0</condition>
      <set name="propulsion/starter_cmd" value="1"/>
    </event>
    <event name="Relight">
      <condition>
        simulation/sim-time-sec ge 30.0
        propulsion/engine/n2 ge 20.0
      </condition>
      <set name="propulsion/cutoff_cmd" value="0"/>
    </event>
  </run>
</runscript>
