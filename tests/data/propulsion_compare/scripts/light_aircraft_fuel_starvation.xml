<?xml version="1.0"?>
<!-- avsim: the light aircraft trimmed in cruise, then left with 2 lbs in each tank of which
     0.25 gal (1.5 lbs of avgas) is unusable (propulsion/tank[i]/unusable-volume-gal, as JSBSim's
     tests/TestUnusableFuel.py sets it), at full throttle: the engine starves when only the
     unusable fuel is left, about a minute later, and the aircraft glides on to 120 s. -->
<runscript name="light_aircraft_fuel_starvation">
  <use aircraft="light_aircraft" initialize="cruise_equator"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Trim">
      <condition>simulation/sim-time-sec ge 0.00</condition>
      <set name="fcs/mixture-cmd-norm" value="1"/>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
    <event name="little fuel">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="propulsion/tank[0]/unusable-volume-gal" value="0.25"/>
      <set name="propulsion/tank[1]/unusable-volume-gal" value="0.25"/>
      <set name="propulsion/tank[0]/contents-lbs" value="2.0"/>
      <set name="propulsion/tank[1]/contents-lbs" value="2.0"/>
      <set name="fcs/throttle-cmd-norm" value="1"/>
    </event>
  </run>
</runscript>
