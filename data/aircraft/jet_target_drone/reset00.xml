<?xml version="1.0"?>
<!-- avsim jet_target_drone: the default state, 250 kt at 10000 ft heading north, at the equator, engine off (fuel cut off) -->
<initialize name="reset00" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0000</latitude>
  <longitude unit="DEG">10.0000</longitude>
  <altitude unit="FT">10000.0</altitude>
  <vt unit="KTS">250.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
  <beta unit="DEG">0.0</beta>
  <gamma unit="DEG">0.0</gamma>
</initialize>
