<?xml version="1.0"?>
<initialize name="glide">
  <ubody unit="FT/SEC"> 34.0 </ubody>
  <vbody unit="FT/SEC"> 1.0 </vbody>
  <wbody unit="FT/SEC"> 3.4 </wbody>
  <latitude unit="DEG"> 0.0 </latitude>
  <longitude unit="DEG"> 0.0 </longitude>
  <phi unit="DEG"> 0.0 </phi>
  <theta unit="DEG"> 1.4 </theta>
  <psi unit="DEG"> 90.0 </psi>
  <altitude unit="FT"> 3000.0 </altitude>
</initialize>
