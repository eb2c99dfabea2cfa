<?xml version="1.0"?>
<!-- avsim light_aircraft: on short final over a sea-level runway at the equator, heading north:
     12 ft above the runway at 60 kt true, descending at 3 deg, pitched 3 deg nose up, engine
     off (a dead-stick landing: the comparison run starts here). -->
<initialize name="short_final" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">10.0</longitude>
  <elevation unit="FT">0.0</elevation>
  <altitudeAGL unit="FT">12.0</altitudeAGL>
  <vt unit="KTS">60.0</vt>
  <gamma unit="DEG">-3.0</gamma>
  <theta unit="DEG">3.0</theta>
  <psi unit="DEG">0.0</psi>
  <phi unit="DEG">0.0</phi>
</initialize>
