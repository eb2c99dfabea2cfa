<?xml version="1.0"?>
<!-- avsim jet_target_drone: at rest on its skids at sea level, heading north, at the equator, engine off (fuel cut off) -->
<initialize name="ground" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0000</latitude>
  <longitude unit="DEG">10.0000</longitude>
  <altitudeAGL unit="FT">1.10</altitudeAGL>
  <vt unit="KTS">0.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
</initialize>
