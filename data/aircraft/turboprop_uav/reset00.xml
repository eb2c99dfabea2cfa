<?xml version="1.0"?>
<!-- avsim turboprop_uav: 110 kt true airspeed at 5000 ft MSL, heading north, at the equator, engine off (fuel cut off) -->
<initialize name="cruise" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0000</latitude>
  <longitude unit="DEG">10.0000</longitude>
  <altitude unit="FT">5000.0</altitude>
  <vt unit="KTS">110.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
  <beta unit="DEG">0.0</beta>
  <gamma unit="DEG">0.0</gamma>
  
</initialize>
