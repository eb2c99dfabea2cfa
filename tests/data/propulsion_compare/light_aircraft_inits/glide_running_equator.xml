<?xml version="1.0"?>
<!-- avsim light_aircraft (data/aircraft): engine running (JSBSim settles it at full throttle), 80 kt at
     4000 ft, heading north at the equator, nose 3 deg down -->
<initialize name="glide_running_equator" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">8.0</longitude>
  <altitude unit="FT">4000.0</altitude>
  <vt unit="KTS">80.0</vt>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">-3.0</theta>
  <gamma unit="DEG">-5.0</gamma>
  <phi unit="DEG">0.0</phi>
  <beta unit="DEG">0.0</beta>
  <running>-1</running>
</initialize>
