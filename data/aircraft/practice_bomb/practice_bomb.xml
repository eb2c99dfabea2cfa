<?xml version="1.0"?>
<!--
  avsim practice_bomb: a small inert practice bomb (a dispensable store, STANAG 4586 Payload
  Type 7) for avsim's store release. Written for avsim in JSBSim's format from public figures of
  the BDU-33 class of practice bombs: 25 lb, 22.5 in long, 4 in body diameter. The drag
  coefficient table against Mach number is a representative one for a finned slender body
  (CD0 about 0.3 subsonic with the transonic drag rise), not a measured one: see data/README.md.
  Reference area: the body cross-section, pi * (2 in)^2 = 12.566 in^2 = 0.087266 ft^2.
  Inertias: a uniform cylinder, Ixx = m r^2 / 2, Iyy = Izz = m (3 r^2 + L^2) / 12.
  No ground contacts and no propulsion: gravity and drag along the relative wind act; the
  simulator stops the fall at the terrain.
-->
<fdm_config name="practice_bomb" version="2.0" release="PRODUCTION">

  <fileheader>
    <author>avsim project</author>
    <filecreationdate>2026-12-25</filecreationdate>
    <version>1.0</version>
    <description>Small practice bomb (25 lb, 4 in diameter), drag coefficient against Mach</description>
  </fileheader>

  <metrics>
    <wingarea unit="FT2">0.087266</wingarea>
    <wingspan unit="FT">0.33333</wingspan>
    <chord unit="FT">1.875</chord>
    <htailarea unit="FT2">0.0</htailarea>
    <htailarm unit="FT">0.0</htailarm>
    <vtailarea unit="FT2">0.0</vtailarea>
    <vtailarm unit="FT">0.0</vtailarm>
    <location name="AERORP" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
    <location name="EYEPOINT" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
    <location name="VRP" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </metrics>

  <mass_balance>
    <!-- m = 25 lb = 0.77704 slug; r = 2 in = 0.16667 ft; L = 22.5 in = 1.875 ft -->
    <ixx unit="SLUG*FT2">0.010792</ixx>
    <iyy unit="SLUG*FT2">0.233046</iyy>
    <izz unit="SLUG*FT2">0.233046</izz>
    <ixy unit="SLUG*FT2">0.0</ixy>
    <ixz unit="SLUG*FT2">0.0</ixz>
    <iyz unit="SLUG*FT2">0.0</iyz>
    <emptywt unit="LBS">25.0</emptywt>
    <location name="CG" unit="IN">
      <x>0.0</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </mass_balance>

  <ground_reactions>
    <!-- None: the fall ends at the terrain (avsim::FallingStore). -->
  </ground_reactions>

  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/Drag_mach">
        <description>Drag: dynamic pressure x reference area x CD(Mach)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">velocities/mach</independentVar>
            <tableData>
              0.00  0.300
              0.60  0.300
              0.80  0.320
              0.90  0.380
              1.00  0.520
              1.10  0.560
              1.50  0.500
              2.00  0.440
            </tableData>
          </table>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
