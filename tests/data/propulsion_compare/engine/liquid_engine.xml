<?xml version="1.0"?>
<!--
  avsim liquid_engine: a small pressure-fed RP-1 / liquid-oxygen engine from generic public
  figures (vacuum Isp 250 s, oxidizer/fuel mixture ratio 2.4): 2 lb/s of propellant at full
  throttle (about 500 lbf in vacuum), throttleable down to 40 %.
-->
<rocket_engine name="liquid_engine">
  <isp> 250.0 </isp>
  <minthrottle> 0.40 </minthrottle>
  <maxthrottle> 1.00 </maxthrottle>
  <propflowmax unit="LBS/SEC"> 2.0 </propflowmax>
  <mixtureratio> 2.4 </mixtureratio>
</rocket_engine>
