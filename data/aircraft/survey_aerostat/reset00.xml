<?xml version="1.0"?>
<initialize name="reset00">
  <ubody unit="FT/SEC"> 0.0 </ubody>
  <latitude unit="DEG"> 47.5 </latitude>
  <longitude unit="DEG"> 8.5 </longitude>
  <psi unit="DEG"> 30.0 </psi>
  <altitude unit="FT"> 20.0 </altitude>
</initialize>
