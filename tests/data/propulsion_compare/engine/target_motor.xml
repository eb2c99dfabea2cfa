<?xml version="1.0"?>
<!--
  avsim target_motor: solid boost motor of about 4400 lbf*s (20 lb of propellant, vacuum Isp
  220 s), a regressive-progressive trace from generic public thrust curves of motors of this
  class: the vacuum thrust (lbs) of the propellant burnt (lbs), 0.2 s build-up.
-->
<rocket_engine name="target_motor">
  <isp> 220.0 </isp>
  <builduptime> 0.2 </builduptime>
  <thrust_table name="propulsion/thrust_prop_remain" type="internal">
    <tableData>
       0.0   900.0
       2.0  1000.0
       8.0   950.0
      14.0   880.0
      18.0   600.0
      19.5   150.0
      20.0     0.0
    </tableData>
  </thrust_table>
</rocket_engine>
