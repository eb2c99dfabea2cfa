<?xml version="1.0"?>
<!--
  avsim heli_tail_rotor_06m: two-bladed tail rotor of the same 200 kg class helicopter, 0.6 m
  diameter, driven from the main rotor's gearbox (<ExternalRPM> 0: its speed is the main rotor's
  times 5.45 / 1.0) at about 6000 rpm (tip speed 188 m/s). Collective from
  propulsion/engine[1]/antitorque-ctrl-rad (<controlmap> TAIL). Estimates as in data/README.md.
-->
<rotor name="avsim 0.6 m tail rotor">
  <diameter unit="M">0.60</diameter>
  <numblades>2</numblades>
  <gearratio>1.0</gearratio>
  <nominalrpm>5995</nominalrpm>
  <chord unit="M">0.070</chord>
  <liftcurveslope>5.7</liftcurveslope>
  <twist unit="RAD">0.0</twist>
  <hingeoffset unit="FT">0.02</hingeoffset>
  <flappingmoment unit="SLUG*FT2">0.004</flappingmoment>
  <massmoment>0.005</massmoment>
  <tiplossfactor>0.98</tiplossfactor>
  <inflowlag>0.03</inflowlag>
  <ExternalRPM>0</ExternalRPM>
  <controlmap>TAIL</controlmap>
</rotor>
