<?xml version="1.0"?>
<!--
  avsim tj_1000lbf: a small single-spool turbojet of the 1000 lbf class (Microturbo TRI 60 type:
  about 4.4 kN static sea-level thrust, TSFC about 1.2 lb/lbf/h, used in aerial targets), in
  JSBSim's <turbine_engine> format. Written for avsim from published class figures:
    milthrust 990 lbf (4.4 kN); tsfc 1.20; a single spool, so N1 and N2 are set alike (idle 60 %);
    bypassratio 0 (a turbojet: JSBSim's default spool rates 90 / 3 %/s up);
  the thrust lapse tables are a textbook turbojet estimate, F / F0 = sigma^0.8 (1 - 0.05 M +
  0.35 M^2) at full dry power and 5.5 % sigma^0.6 (1 - 1.1 M) at idle (density altitude columns).
  To exercise the format, the file also has a short reheat (augmented 1, augmethod 2: throttle
  positions 1..2; 1300 lbf, atsfc 2.3) and water injection (injected 1, 20 s, +10 % thrust, N1 and
  N2 + 2 %), which the real engine class does not have.
-->
<turbine_engine name="TJ-1000">
  <milthrust unit="LBS"> 990.0 </milthrust>
  <maxthrust unit="LBS"> 1300.0 </maxthrust>
  <bypassratio> 0.0 </bypassratio>
  <tsfc> 1.20 </tsfc>
  <atsfc> 2.30 </atsfc>
  <idlen1> 60.0 </idlen1>
  <idlen2> 60.0 </idlen2>
  <maxn1> 100.0 </maxn1>
  <maxn2> 100.0 </maxn2>
  <augmented> 1 </augmented>
  <augmethod> 2 </augmethod>
  <injected> 1 </injected>
  <injection-time> 20.0 </injection-time>
  <injection-N1-inc> 2.0 </injection-N1-inc>
  <injection-N2-inc> 2.0 </injection-N2-inc>

  <function name="IdleThrust">
    <description>Idle thrust / milthrust</description>
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
                -10000        0    10000    20000    30000    40000    50000
         0.0    0.0652   0.0550   0.0459   0.0377   0.0305   0.0237   0.0178
         0.2    0.0508   0.0429   0.0358   0.0294   0.0238   0.0185   0.0139
         0.4    0.0365   0.0308   0.0257   0.0211   0.0171   0.0133   0.0100
         0.6    0.0222   0.0187   0.0156   0.0128   0.0104   0.0081   0.0060
         0.8    0.0078   0.0066   0.0055   0.0045   0.0037   0.0028   0.0021
         1.0    0.0000   0.0000   0.0000   0.0000   0.0000   0.0000   0.0000
      </tableData>
    </table>
  </function>

  <function name="MilThrust">
    <description>Full dry thrust / milthrust</description>
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
                -10000        0    10000    20000    30000    40000    50000
         0.0    1.2541   1.0000   0.7846   0.6043   0.4554   0.3258   0.2218
         0.2    1.2591   1.0040   0.7878   0.6067   0.4572   0.3271   0.2227
         0.4    1.2992   1.0360   0.8129   0.6261   0.4718   0.3376   0.2298
         0.6    1.3745   1.0960   0.8600   0.6623   0.4991   0.3571   0.2431
         0.8    1.4848   1.1840   0.9290   0.7155   0.5392   0.3858   0.2626
         1.0    1.6303   1.3000   1.0200   0.7856   0.5921   0.4236   0.2884
      </tableData>
    </table>
  </function>

  <function name="AugThrust">
    <description>Full reheat thrust / maxthrust</description>
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
                -10000        0    10000    20000    30000    40000    50000
         0.0    1.2541   1.0000   0.7846   0.6043   0.4554   0.3258   0.2218
         0.2    1.2817   1.0220   0.8019   0.6176   0.4654   0.3330   0.2267
         0.4    1.3644   1.0880   0.8537   0.6575   0.4955   0.3545   0.2413
         0.6    1.5024   1.1980   0.9400   0.7240   0.5456   0.3903   0.2657
         0.8    1.6955   1.3520   1.0608   0.8170   0.6157   0.4405   0.2999
         1.0    1.9438   1.5500   1.2162   0.9367   0.7059   0.5050   0.3438
      </tableData>
    </table>
  </function>

  <function name="Injection">
    <description>Thrust factor while water is injected</description>
    <value> 1.10 </value>
  </function>

</turbine_engine>
