<?xml version="1.0"?>
<!-- avsim light_aircraft: at rest on a sea-level runway at the equator, heading north, engine
     running (the ground-handling comparison runs start here; the equator keeps JSBSim 2020.3's
     spherical geodesy out of the comparison, see docs/jsbsim-compatibility.md). The CG is a little
     above its resting height, so the aircraft settles onto its gear in the first second. -->
<initialize name="runway" version="1.0">
  <latitude unit="DEG" type="geodetic">0.0</latitude>
  <longitude unit="DEG">10.0</longitude>
  <elevation unit="FT">0.0</elevation>
  <altitudeAGL unit="FT">3.45</altitudeAGL>
  <ubody unit="FT/SEC">0.0</ubody>
  <psi unit="DEG">0.0</psi>
  <theta unit="DEG">0.0</theta>
  <phi unit="DEG">0.0</phi>
  <running>-1</running>
</initialize>
