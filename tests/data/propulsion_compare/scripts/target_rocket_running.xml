<?xml version="1.0"?>
<!-- avsim: the solid motor lit by the initial condition's <running> (no throttle set): boost and
     coast to 20 s -->
<runscript name="target_rocket_running">
  <use aircraft="target_rocket" initialize="launch_running"/>
  <run start="0.0" end="20.0" dt="0.00833333333">
  </run>
</runscript>
