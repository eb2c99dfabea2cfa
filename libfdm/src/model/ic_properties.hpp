// Private to libfdm: JSBSim's ic/ properties (FGInitialCondition's tied values).
//
// Every aircraft's catalog holds them (interned when its definition loads). After
// set_initial_conditions() they read the initial state (altitude, speeds, attitude, ...). A write
// through Model::set_property (a script's <set>, --property, the API) changes the stored initial
// conditions, as JSBSim's setters change its FGInitialCondition: nothing moves at once; the next
// trim (simulation/do_simple_trim starts from the initial conditions, as JSBSim's FGTrim
// re-initialises from them) or simulation/reset uses the changed conditions. Nothing is done per
// step.
#pragma once

#include <array>

#include "fdm/properties.hpp"

namespace fdm {
struct InitialConditions;
struct ModelState;
}  // namespace fdm

namespace fdm::internal {

// The properties in the order they are interned (names in ic_properties.cpp).
enum class IcProperty : int {
  HSlFt, HAglFt, TerrainElevationFt, LatGeodDeg, LatGeodRad, LongGcDeg, LongGcRad,
  Mach, VcKts, VtKts, VtFps,
  UFps, VFps, WFps, VnFps, VeFps, VdFps,
  AlphaDeg, AlphaRad, BetaDeg, BetaRad, GammaDeg, GammaRad,
  PhiDeg, PhiRad, ThetaDeg, ThetaRad, PsiTrueDeg, PsiTrueRad,
  PRadSec, QRadSec, RRadSec,
  RocFps, RocFpm,
  Count
};

// Interns every ic/ property into `catalog` (value 0 until initial conditions are set).
void intern_ic_properties(PropertyCatalog& catalog);

// Where the properties are in one catalog.
struct IcPropertyIndices {
  std::array<PropertyIndex, static_cast<std::size_t>(IcProperty::Count)> index{};
  PropertyIndex lo = 0, hi = -1;  // the smallest and largest of them
  void find_in(const PropertyCatalog& catalog);
  bool may_hold(PropertyIndex i) const { return i >= lo && i <= hi; }
  // @return the property `i` is, or IcProperty::Count.
  IcProperty which(PropertyIndex i) const;
};

// Writes the values the ic/ properties read for initial conditions `ic` that produced state `s`.
void publish_ic_properties(const IcPropertyIndices& ix, const InitialConditions& ic, const ModelState& s,
                           double* values);

// Applies a write of `value` (JSBSim units) to ic/ property `p` on `ic`; `s` is the state `ic`
// produced (used where the write keeps a quantity the conditions did not hold explicitly, e.g. the
// direction of the airspeed when only its size is written).
void write_ic_property(IcProperty p, double value, const ModelState& s, InitialConditions& ic);

}  // namespace fdm::internal
