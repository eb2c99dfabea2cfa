<?xml version="1.0"?>
<!--
  avsim heli_main_rotor_34m: two-bladed main rotor of a 200 kg class unmanned helicopter (3.4 m
  diameter, as the Schiebel Camcopter S-100 class publishes), for JSBSim's <rotor> thruster.
  Estimates (data/README.md): chord 0.21 m (solidity 0.08), tip speed 196 m/s at 1100 rpm,
  blade 3 kg with its centre of mass at half span (flapping moment m R^2 / 3 = 2.1 slug*ft2,
  mass moment m r_cg = 0.57 slug*ft), linear twist -8 deg, hinge offset 4.5 % R, ground effect
  vanishing at about two diameters.
-->
<rotor name="avsim 3.4 m two-bladed main rotor">
  <diameter unit="M">3.40</diameter>
  <numblades>2</numblades>
  <gearratio>5.45</gearratio>
  <nominalrpm>1100</nominalrpm>
  <minrpm>100</minrpm>
  <maxrpm>1400</maxrpm>
  <chord unit="M">0.213</chord>
  <liftcurveslope>5.9</liftcurveslope>
  <twist unit="DEG">-8.0</twist>
  <hingeoffset unit="FT">0.25</hingeoffset>
  <flappingmoment unit="SLUG*FT2">2.13</flappingmoment>
  <massmoment>0.573</massmoment>
  <polarmoment unit="SLUG*FT2">4.8</polarmoment>
  <inflowlag>0.08</inflowlag>
  <tiplossfactor>0.97</tiplossfactor>
  <maxbrakepower unit="HP">2.0</maxbrakepower>
  <gearloss unit="HP">0.0</gearloss>
  <gearmoment unit="SLUG*FT2">0.5</gearmoment>
  <groundeffectexp>0.15</groundeffectexp>
  <groundeffectshift unit="FT">2.0</groundeffectshift>
  <controlmap>MAIN</controlmap>
</rotor>
