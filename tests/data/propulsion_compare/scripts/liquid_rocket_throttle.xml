<?xml version="1.0"?>
<!-- avsim: the liquid engine at full throttle from 0.5 s, 60 % at 3 s, below its minimum (flame
     out) at 5 s, relit at full throttle at 6 s, until the fuel (less its unusable volume) or the
     oxidizer runs out; coasting to 20 s -->
<runscript name="liquid_rocket_throttle">
  <use aircraft="liquid_rocket" initialize="launch"/>
  <run start="0.0" end="20.0" dt="0.00833333333">
    <event name="start">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="fcs/throttle-cmd-norm" value="1"/>
    </event>
    <event name="part throttle">
      <condition>simulation/sim-time-sec ge 3.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.6"/>
    </event>
    <event name="flame out">
      <condition>simulation/sim-time-sec ge 5.0</condition>
      <set name="fcs/throttle-cmd-norm" value="0.3"/>
    </event>
    <event name="relight">
      <condition>simulation/sim-time-sec ge 6.0</condition>
      <set name="fcs/throttle-cmd-norm" value="1"/>
    </event>
  </run>
</runscript>
