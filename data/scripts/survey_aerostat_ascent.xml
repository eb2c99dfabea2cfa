<?xml version="1.0"?>
<!-- avsim: helium survey aerostat released at 20 ft: the ballonet's blower runs from 20 to 40 s, the gas valve opens half at 60 s, 120 s in all. -->
<runscript name="survey_aerostat_ascent">
  <description>helium survey aerostat released at 20 ft: the ballonet's blower runs from 20 to 40 s, the gas valve opens half at 60 s, 120 s in all.</description>
  <use aircraft="survey_aerostat" initialize="reset00"/>
  <run start="0.0" end="120.0" dt="0.00833333333">
    <event name="Blower on">
      <condition>simulation/sim-time-sec ge 20.0</condition>
      <set name="fcs/blower-cmd-norm" value="1"/>
    </event>
    <event name="Blower off">
      <condition>simulation/sim-time-sec ge 40.0</condition>
      <set name="fcs/blower-cmd-norm" value="0"/>
    </event>
    <event name="Valve">
      <condition>simulation/sim-time-sec ge 60.0</condition>
      <set name="buoyant_forces/gas-cell/valve_open" value="0.5"/>
    </event>
  </run>
</runscript>
