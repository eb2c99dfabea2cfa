<?xml version="1.0"?>
<!-- avsim light_aircraft: the level cruise of cruise.xml written in JSBSim's init file format
     version 2: 105 kt true airspeed along the body x axis at 4000 ft MSL, heading north, wings
     level, not turning relative to the Earth, engine running. -->
<initialize name="cruise_v2" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 47.0 </latitude>
    <longitude unit="DEG"> 8.0 </longitude>
    <altitudeMSL unit="FT"> 4000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="local">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="KTS" frame="body">
    <x> 105.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="ECEF">
    <x> 0.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </attitude_rate>
  <running> -1 </running>
</initialize>
