<?xml version="1.0"?>
<!-- avsim target_rocket: released at 5000 ft, 150 ft/s along a 30 deg climb line, heading east,
     with <running>: JSBSim's InitRunning ignites the solid motor -->
<initialize name="launch_running" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">8.0</longitude>
  <altitude unit="FT">5000.0</altitude>
  <vt unit="FT/SEC">150.0</vt>
  <psi unit="DEG">90.0</psi>
  <theta unit="DEG">30.0</theta>
  <gamma unit="DEG">30.0</gamma>
  <phi unit="DEG">0.0</phi>
  <beta unit="DEG">0.0</beta>
  <running>-1</running>
</initialize>
