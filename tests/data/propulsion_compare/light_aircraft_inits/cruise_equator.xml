<?xml version="1.0"?>
<!-- avsim light_aircraft (data/aircraft): level cruise, 105 kt at 4000 ft, heading north at the
     equator, engine running -->
<initialize name="cruise_equator" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">8.0</longitude>
  <altitude unit="FT">4000.0</altitude>
  <vt unit="KTS">105.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
  <beta unit="DEG">0.0</beta>
  <gamma unit="DEG">0.0</gamma>
  <running>-1</running>
</initialize>
