// Private to libfdm/src/propulsion: the rocket engine (<rocket_engine>, rocket.cpp) and its
// nozzle (<nozzle>, nozzle.cpp), as JSBSim 2020.3 computes them.
//
// Rocket engine elements (JSBSim's; units as JSBSim reads them):
//   <isp>            number, s        vacuum specific impulse (required; a <function> is refused)
//   <builduptime>    number, s        solid: thrust ramps in as sin(pi/2 * burn time / buildup)
//   <maxthrottle>    number           read, not used by JSBSim's model (default 1)
//   <minthrottle>    number           liquid: below it the engine flames out (default 0)
//   <slfuelflowmax>  LBS/SEC          liquid: fuel flow at full throttle; with <sloxiflowmax>
//   <sloxiflowmax>   LBS/SEC          the propellant flow is their sum, the mixture ratio ox/fuel
//   <propflowmax>    LBS/SEC          liquid (instead of the two above): propellant flow at full
//   <mixtureratio>   number           throttle and the oxidizer/fuel mass ratio
//   <thrust_table>   1-D table        solid: vacuum thrust (lbs) of the propellant burnt (lbs)
//   <variation>      <thrust>, <total_isp>: solid motor variations (fractions, default 0)
// Nozzle: <area> FT2 (required): thrust = max(0, vacuum thrust - p_amb * area).
#pragma once

#include <vector>

#include "fdm/properties.hpp"

namespace fdm::internal {

// Indices of a rocket engine's own properties (propulsion/engine[i]/...), published and state.
struct RocketProps {
  PropertyIndex vacuum_thrust = kNoProperty, total_impulse = kNoProperty,
                total_vac_impulse = kNoProperty, oxi_flow = kNoProperty, isp = kNoProperty,
                mixture_ratio = kNoProperty, thrust_variation = kNoProperty,
                isp_variation = kNoProperty;
  PropertyIndex throttle_cmd = kNoProperty;  // fcs/throttle-cmd-norm[i] (set by init `running`)
  // state: burn time (s), propellant burnt in all (lbs), fuel and oxidizer drawn by the last
  // step (lbs), whether it flamed out, the power fraction (liquid)
  PropertyIndex burn_time = kNoProperty, total_expended = kNoProperty,
                fuel_expended = kNoProperty, oxi_expended = kNoProperty,
                flameout = kNoProperty, pct_power = kNoProperty;
};

struct RocketSpec {
  double isp_s = 0.0;
  double buildup_time_s = 0.0;
  double min_throttle = 0.0, max_throttle = 1.0;
  double prop_flow_max_pps = 0.0;  // liquid: propellant (fuel + oxidizer) flow at full throttle
  double mixture_ratio = 0.0;      // oxidizer / fuel by mass
  bool solid = false;              // a <thrust_table> was given
  // solid: the thrust table's breakpoints (propellant burnt, lbs, increasing) and vacuum
  // thrust (lbs); read linearly, held at the end values outside
  std::vector<double> table_burnt_lbs, table_thrust_lbs;
  double thrust_variation = 0.0, isp_variation = 0.0;
  RocketProps p;
};

// Thruster <nozzle>: exit area (ft2).
struct NozzleSpec {
  double area_ft2 = 0.0;
};

// A nozzle's thrust (lbs) from the engine's vacuum thrust (lbs) at ambient pressure p_amb_psf:
// max(0, vacuum thrust - p_amb * area), JSBSim's (nozzle.cpp).
double nozzle_thrust_lbs(const NozzleSpec& s, double vacuum_thrust_lbs, double p_amb_psf);

// The solid motor's vacuum thrust (lbs) after `burnt_lbs` of propellant, from its table.
double rocket_table_thrust_lbs(const RocketSpec& s, double burnt_lbs);

}  // namespace fdm::internal
