<?xml version="1.0"?>
<!-- avsim: the solid motor ignited (throttle 1) at 0.5 s; boost and coast to 30 s -->
<runscript name="target_rocket_boost">
  <use aircraft="target_rocket" initialize="launch"/>
  <run start="0.0" end="30.0" dt="0.00833333333">
    <event name="ignite">
      <condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="fcs/throttle-cmd-norm" value="1"/>
    </event>
  </run>
</runscript>
