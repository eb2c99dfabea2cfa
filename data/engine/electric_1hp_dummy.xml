<?xml version="1.0"?>
<!--
  avsim electric_1hp_dummy: the placeholder engine a JSBSim <rotor> with <ExternalRPM> needs (its
  speed comes from another rotor; the engine's power is not used).
-->
<electric_engine name="avsim 1 hp placeholder">
  <power unit="WATTS">745.7</power>
</electric_engine>
