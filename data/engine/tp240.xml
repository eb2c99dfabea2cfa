<?xml version="1.0"?>
<!--
  avsim tp240: a small free-turbine turboprop of the 180 kW (240 shp) class (PBS TP100 type:
  180 kW take-off power, output shaft 2158 rpm through its own reduction gearbox, specific fuel
  consumption about 0.49 kg/kWh = 0.80 lb/hp/h), in JSBSim's turboprop_engine format. Written
  for avsim from those published class figures: maxpower 240 hp, psfc 0.80; the power table is a
  textbook estimate (shaft power growing as ((N1 - 20) / 80)^2.2 of 250 hp, less at low output
  rpm); EnginePowerVC the power lapse sigma^0.7 of density altitude; ITT a simple schedule.
-->
<turboprop_engine name="TP240">
  <milthrust unit="LBS"> 900.0 </milthrust>
  <idlen1> 62.0 </idlen1>
  <maxn1> 100.0 </maxn1>
  <maxpower unit="HP"> 240.0 </maxpower>
  <psfc> 0.80 </psfc>
  <n1idle_max_delay> 1.2 </n1idle_max_delay>
  <maxstartingtime> 30 </maxstartingtime>
  <startern1> 22 </startern1>
  <itt_delay> 1.5 </itt_delay>

  <function name="EnginePowerVC">
    <description>Power lapse with density altitude: sigma^0.7</description>
    <table>
      <independentVar lookup="row">atmosphere/density-altitude</independentVar>
      <tableData>
        -5000   1.1059
            0   1.0000
         5000   0.9010
        10000   0.8088
        15000   0.7231
        20000   0.6436
        25000   0.5701
      </tableData>
    </table>
  </function>

  <!-- shaft power (hp) against the output shaft rpm (rows) and N1 (columns, percent) -->
  <table name="EnginePowerRPM_N1" type="internal">
    <tableData>
                     0      20      50      70      85     100     105
             0     0.0     0.0     7.2    22.2    39.6    62.5    71.4
           500     0.0     0.0    12.6    38.9    69.3   109.4   125.0
          1000     0.0     0.0    18.1    55.6    99.0   156.2   178.5
          1500     0.0     0.0    23.5    72.2   128.6   203.1   232.1
          2000     0.0     0.0    28.9    88.9   158.3   250.0   285.7
          2500     0.0     0.0    28.9    88.9   158.3   250.0   285.7
    </tableData>
  </table>

  <!-- inter-turbine temperature (degC) against N1 (rows): not burning (0), burning (1) -->
  <table name="ITT_N1" type="internal">
    <tableData>
               0       1
         0     0       0
        20    20     250
        62   180     560
       100   220     720
       110   240     790
    </tableData>
  </table>
</turboprop_engine>
