<?xml version="1.0"?>
<!-- avsim helicopter_uav: at rest on its skids on flat ground at sea level, heading east, at the equator, engine stopped -->
<initialize name="hover" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">8.0</longitude>
  <altitude unit="FT">1.57</altitude>
  <vt unit="KTS">0.0</vt>
  <psi unit="DEG">90.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
</initialize>
