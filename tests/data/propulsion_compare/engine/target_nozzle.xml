<?xml version="1.0"?>
<!-- avsim target_nozzle: exit 3 in across -->
<nozzle name="target_nozzle">
  <area unit="FT2"> 0.049 </area>
</nozzle>
