// Private to libfdm: JSBSim's writable atmosphere/ properties (FGWinds, FGStandardAtmosphere)
// and what writing them does.
//
// Every aircraft's catalog holds them (interned when its definition loads). A write through
// Model::set_property (a script's <set>, --property, the API) acts at once, as JSBSim's tied
// setters do; one by a <system> of an aircraft whose files name the input acts in the step that
// follows (the model compares the inputs' values every step only for such an aircraft); the model then steps the disturbances (fdm/disturbances.hpp) only while they can
// change something, so a run without gust or turbulence does nothing more per step.
#pragma once

#include <array>

#include "fdm/properties.hpp"

namespace fdm::internal {

struct ModelImpl;

// The inputs in the order they are interned (names in atmosphere_inputs.cpp).
enum class AtmosphereInput : int {
  GustNorth, GustEast, GustDown,
  CosineGustStartup, CosineGustSteady, CosineGustEnd, CosineGustMagnitude, CosineGustFrame,
  CosineGustX, CosineGustY, CosineGustZ, CosineGustStart,
  UpDownBurstCells,
  TurbNorth, TurbEast, TurbDown,
  TurbType, TurbRate, TurbGain, TurbRhythmicity,
  MilspecW20, MilspecSeverity,
  RandomSeed, SimulationRandomSeed,
  DeltaT, SlGradedDeltaT,
  Count
};

// Interns every input into `catalog` with JSBSim's default value (turb-type 3, turb-rate 10,
// turb-gain 1, turb-rhythmicity 0.1, the others 0).
// @return true if the catalog held one of them already (the aircraft's files name it).
bool intern_atmosphere_inputs(PropertyCatalog& catalog);

// Where the inputs are in one catalog.
struct AtmosphereInputIndices {
  std::array<PropertyIndex, static_cast<std::size_t>(AtmosphereInput::Count)> index{};
  PropertyIndex lo = 0, hi = -1;  // the smallest and largest of them
  // Looks them up (kNoProperty for one the catalog lacks).
  void find_in(const PropertyCatalog& catalog);
  PropertyIndex operator[](AtmosphereInput i) const { return index[static_cast<std::size_t>(i)]; }
  bool may_hold(PropertyIndex i) const { return i >= lo && i <= hi; }
};

// Applies a write of `value` to property `i` (already stored in values[i]) if it is one of the
// inputs or atmosphere/psiw-rad, atmosphere/wind-mag-fps, atmosphere/P-sl-psf.
// @return true if it was one of them.
bool write_atmosphere_input(ModelImpl& m, double* values, PropertyIndex i, double value);

// For an aircraft whose files name an input (a <system> may write it): applies each input whose
// value changed since the last call, as write_atmosphere_input() would.
void poll_atmosphere_inputs(ModelImpl& m, double* values);

// One step of the disturbances (call while m.disturbances_on), after the steady wind's step:
// inputs from the last publication, outputs written to atmosphere/turb-*-fps.
void step_disturbances(ModelImpl& m, double* values);

// JSBSim's wind heading: atan2(east, north) of the steady wind in [0, 2 pi), kept as it was
// while the north component is 0.
void update_wind_heading(ModelImpl& m);

}  // namespace fdm::internal
