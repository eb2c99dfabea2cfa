<?xml version="1.0"?>
<!-- The Earth as the reference JSBSim 2020.3 binary flies it: a sphere of the WGS-84 equatorial
     radius (latitudes geocentric, heights above the sphere, local axes levelled with the radius),
     with WGS-84's rotation rate, GM and J2 (the defaults of every child not given here). For
     comparisons with that binary away from the equator: avsim-fdm --planet=data/planets/jsbsim_2020_earth.xml
     (see docs/corpus.md). Written for avsim from the WGS-84 constants. -->
<planet name="JSBSim 2020.3 Earth">
  <semimajor_axis unit="M"> 6378137.0 </semimajor_axis>
  <semiminor_axis unit="M"> 6378137.0 </semiminor_axis>
</planet>
