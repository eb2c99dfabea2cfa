<?xml version="1.0"?>
<!-- avsim test script: the stiff glider (data/aircraft/stiff_glider) released with 1 ft/s of
     sideslip, 20 s of glide. Its yaw damping is too stiff for libfdm's RK4 with the moment
     extrapolated over the step (it diverged in 0.17 s); libfdm detects the growing oscillation
     and goes on with JSBSim's integrators, as the reference flies it. -->
<runscript name="stiff glider: 20 s glide with a stiff yaw damping">
  <use aircraft="stiff_glider" initialize="glide"/>
  <run start="0.0" end="20.0" dt="0.00833333"/>
</runscript>
