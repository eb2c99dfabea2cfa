<?xml version="1.0"?>
<!-- avsim: jet target drone (1000 lbf turbojet): trim, throttle 0.6 at t = 1 s, reheat (throttle 1.4, augmethod 2) from t = 10 s to t = 20 s, then water injection from t = 40 s (20 s of water), 120 s in all. -->
<runscript name="jet_target_drone_reheat_injection">
  <description>jet target drone (1000 lbf turbojet): trim, throttle 0.6 at t = 1 s, reheat (throttle 1.4, augmethod 2) from t = 10 s to t = 20 s, then water injection from t = 40 s (20 s of water), 120 s in all.</description>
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
    <event name="Trim throttle">
      <condition>simulation/sim-time-sec ge 1.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.6"/>
    </event>
    <event name="Reheat">
      <condition>simulation/sim-time-sec ge 10.0</condition>
      <set name="fcs/throttle-cmd-norm" value="1.4"/>
    </event>
    <event name="Reheat off">
      <condition>simulation/sim-time-sec ge 20.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.6"/>
    </event>
    <event name="Injection">
      <condition>simulation/sim-time-sec ge 40.0</condition>
      <set name="propulsion/engine/injection_cmd" value="1"/>
    </event>
  </run>
</runscript>
