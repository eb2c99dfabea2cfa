/// @file
/// The property catalog: JSBSim-compatible property names mapped to dense indices.
///
/// An aircraft definition owns one PropertyCatalog, built while its files load; every Model made
/// from that definition owns a plain `std::vector<double>` of values laid out by the catalog.
/// Everything compiled from XML refers to properties by index, so the hot path never looks up a
/// string. Values are in the units JSBSim publishes (the unit is part of each name: `-ft`,
/// `-psf`, `-rad`, `-kts` ...).
///
/// The physics core publishes the properties of the `FDM_CORE_PROPERTIES` list at fixed indices
/// (`CoreProperty`), the same in every catalog; they are rewritten once per step.
///
/// Names are canonical: a leading '/' is dropped and so is every `[0]` (JSBSim treats
/// `propulsion/engine[0]/thrust-lbs` and `propulsion/engine/thrust-lbs` as one node).
///
/// Example:
/// @code
///   fdm::PropertyCatalog catalog;
///   fdm::PropertyIndex i = catalog.intern("fcs/elevator-cmd-norm");
///   std::vector<double> values = catalog.make_values();
///   values[i] = -0.1;
///   double qbar_psf = values[fdm::index(fdm::CoreProperty::AeroQbarPsf)];
/// @endcode
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace fdm {

/// Dense index of a property in a PropertyCatalog.
using PropertyIndex = std::int32_t;

/// "No such property".
inline constexpr PropertyIndex kNoProperty = -1;

// X(enumerator, "jsbsim/name"): the properties the physics core writes every step.
// clang-format off
#define FDM_CORE_PROPERTIES(X) \
  X(SimulationSimTimeSec, "simulation/sim-time-sec") \
  X(SimulationDtSec, "simulation/dt") \
  X(SimulationFrame, "simulation/frame") \
  X(PositionHSlFt, "position/h-sl-ft") \
  X(PositionHSlMeters, "position/h-sl-meters") \
  X(PositionHAglFt, "position/h-agl-ft") \
  X(PositionHAglKm, "position/h-agl-km") \
  X(PositionGeodAltFt, "position/geod-alt-ft") \
  X(PositionLatGeodRad, "position/lat-geod-rad") \
  X(PositionLatGeodDeg, "position/lat-geod-deg") \
  X(PositionLatGcRad, "position/lat-gc-rad") \
  X(PositionLatGcDeg, "position/lat-gc-deg") \
  X(PositionLongGcRad, "position/long-gc-rad") \
  X(PositionLongGcDeg, "position/long-gc-deg") \
  X(PositionRadiusToVehicleFt, "position/radius-to-vehicle-ft") \
  X(PositionTerrainElevationAslFt, "position/terrain-elevation-asl-ft") \
  X(PositionDistanceFromStartMagMt, "position/distance-from-start-mag-mt") \
  X(PositionEcefXFt, "position/ecef-x-ft") \
  X(PositionEcefYFt, "position/ecef-y-ft") \
  X(PositionEcefZFt, "position/ecef-z-ft") \
  X(AttitudePhiRad, "attitude/phi-rad") \
  X(AttitudeThetaRad, "attitude/theta-rad") \
  X(AttitudePsiRad, "attitude/psi-rad") \
  X(AttitudePhiDeg, "attitude/phi-deg") \
  X(AttitudeThetaDeg, "attitude/theta-deg") \
  X(AttitudePsiDeg, "attitude/psi-deg") \
  X(AttitudeRollRad, "attitude/roll-rad") \
  X(AttitudePitchRad, "attitude/pitch-rad") \
  X(AttitudeHeadingTrueRad, "attitude/heading-true-rad") \
  X(VelocitiesUFps, "velocities/u-fps") \
  X(VelocitiesVFps, "velocities/v-fps") \
  X(VelocitiesWFps, "velocities/w-fps") \
  X(VelocitiesUAeroFps, "velocities/u-aero-fps") \
  X(VelocitiesVAeroFps, "velocities/v-aero-fps") \
  X(VelocitiesWAeroFps, "velocities/w-aero-fps") \
  X(VelocitiesVNorthFps, "velocities/v-north-fps") \
  X(VelocitiesVEastFps, "velocities/v-east-fps") \
  X(VelocitiesVDownFps, "velocities/v-down-fps") \
  X(VelocitiesPRadSec, "velocities/p-rad_sec") \
  X(VelocitiesQRadSec, "velocities/q-rad_sec") \
  X(VelocitiesRRadSec, "velocities/r-rad_sec") \
  X(VelocitiesPAeroRadSec, "velocities/p-aero-rad_sec") \
  X(VelocitiesQAeroRadSec, "velocities/q-aero-rad_sec") \
  X(VelocitiesRAeroRadSec, "velocities/r-aero-rad_sec") \
  X(VelocitiesPiRadSec, "velocities/pi-rad_sec") \
  X(VelocitiesQiRadSec, "velocities/qi-rad_sec") \
  X(VelocitiesRiRadSec, "velocities/ri-rad_sec") \
  X(VelocitiesPhidotRadSec, "velocities/phidot-rad_sec") \
  X(VelocitiesThetadotRadSec, "velocities/thetadot-rad_sec") \
  X(VelocitiesPsidotRadSec, "velocities/psidot-rad_sec") \
  X(VelocitiesVtFps, "velocities/vt-fps") \
  X(VelocitiesVtrueFps, "velocities/vtrue-fps") \
  X(VelocitiesVtrueKts, "velocities/vtrue-kts") \
  X(VelocitiesVcFps, "velocities/vc-fps") \
  X(VelocitiesVcKts, "velocities/vc-kts") \
  X(VelocitiesVeFps, "velocities/ve-fps") \
  X(VelocitiesVeKts, "velocities/ve-kts") \
  X(VelocitiesVgFps, "velocities/vg-fps") \
  X(VelocitiesMach, "velocities/mach") \
  X(VelocitiesHDotFps, "velocities/h-dot-fps") \
  X(VelocitiesEciVelocityMagFps, "velocities/eci-velocity-mag-fps") \
  X(AeroAlphaRad, "aero/alpha-rad") \
  X(AeroAlphaDeg, "aero/alpha-deg") \
  X(AeroBetaRad, "aero/beta-rad") \
  X(AeroBetaDeg, "aero/beta-deg") \
  X(AeroMagBetaRad, "aero/mag-beta-rad") \
  X(AeroMagBetaDeg, "aero/mag-beta-deg") \
  X(AeroAlphadotRadSec, "aero/alphadot-rad_sec") \
  X(AeroAlphadotDegSec, "aero/alphadot-deg_sec") \
  X(AeroBetadotRadSec, "aero/betadot-rad_sec") \
  X(AeroBetadotDegSec, "aero/betadot-deg_sec") \
  X(AeroQbarPsf, "aero/qbar-psf") \
  X(AeroQbarUWPsf, "aero/qbarUW-psf") \
  X(AeroQbarUVPsf, "aero/qbarUV-psf") \
  X(AeroQbarArea, "aero/qbar-area") \
  X(AeroBi2vel, "aero/bi2vel") \
  X(AeroCi2vel, "aero/ci2vel") \
  X(AeroAlphaWingRad, "aero/alpha-wing-rad") \
  X(AeroHBCgFt, "aero/h_b-cg-ft") \
  X(AeroHBMacFt, "aero/h_b-mac-ft") \
  X(AeroClSquared, "aero/cl-squared") \
  X(AeroRe, "aero/Re") \
  X(FlightPathGammaRad, "flight-path/gamma-rad") \
  X(FlightPathGammaDeg, "flight-path/gamma-deg") \
  X(FlightPathPsiGtRad, "flight-path/psi-gt-rad") \
  X(FlightPathPsiGtDeg, "flight-path/psi-gt-deg") \
  X(AccelerationsUdotFtSec2, "accelerations/udot-ft_sec2") \
  X(AccelerationsVdotFtSec2, "accelerations/vdot-ft_sec2") \
  X(AccelerationsWdotFtSec2, "accelerations/wdot-ft_sec2") \
  X(AccelerationsPdotRadSec2, "accelerations/pdot-rad_sec2") \
  X(AccelerationsQdotRadSec2, "accelerations/qdot-rad_sec2") \
  X(AccelerationsRdotRadSec2, "accelerations/rdot-rad_sec2") \
  X(AccelerationsAPilotXFtSec2, "accelerations/a-pilot-x-ft_sec2") \
  X(AccelerationsAPilotYFtSec2, "accelerations/a-pilot-y-ft_sec2") \
  X(AccelerationsAPilotZFtSec2, "accelerations/a-pilot-z-ft_sec2") \
  X(AccelerationsNPilotXNorm, "accelerations/n-pilot-x-norm") \
  X(AccelerationsNPilotYNorm, "accelerations/n-pilot-y-norm") \
  X(AccelerationsNPilotZNorm, "accelerations/n-pilot-z-norm") \
  X(AccelerationsNz, "accelerations/Nz") \
  X(AccelerationsGravityFtSec2, "accelerations/gravity-ft_sec2") \
  X(AtmosphereTR, "atmosphere/T-R") \
  X(AtmosphereRhoSlugsFt3, "atmosphere/rho-slugs_ft3") \
  X(AtmospherePPsf, "atmosphere/P-psf") \
  X(AtmosphereAFps, "atmosphere/a-fps") \
  X(AtmosphereTSlR, "atmosphere/T-sl-R") \
  X(AtmosphereRhoSlSlugsFt3, "atmosphere/rho-sl-slugs_ft3") \
  X(AtmospherePSlPsf, "atmosphere/P-sl-psf") \
  X(AtmosphereASlFps, "atmosphere/a-sl-fps") \
  X(AtmosphereTheta, "atmosphere/theta") \
  X(AtmosphereSigma, "atmosphere/sigma") \
  X(AtmosphereDelta, "atmosphere/delta") \
  X(AtmosphereARatio, "atmosphere/a-ratio") \
  X(AtmosphereDensityAltitude, "atmosphere/density-altitude") \
  X(AtmospherePressureAltitude, "atmosphere/pressure-altitude") \
  X(AtmosphereWindNorthFps, "atmosphere/wind-north-fps") \
  X(AtmosphereWindEastFps, "atmosphere/wind-east-fps") \
  X(AtmosphereWindDownFps, "atmosphere/wind-down-fps") \
  X(AtmosphereWindMagFps, "atmosphere/wind-mag-fps") \
  X(AtmospherePsiwRad, "atmosphere/psiw-rad") \
  X(AtmospherePTurbRadSec, "atmosphere/p-turb-rad_sec") \
  X(AtmosphereQTurbRadSec, "atmosphere/q-turb-rad_sec") \
  X(AtmosphereRTurbRadSec, "atmosphere/r-turb-rad_sec") \
  X(AtmosphereTotalWindNorthFps, "atmosphere/total-wind-north-fps") \
  X(AtmosphereTotalWindEastFps, "atmosphere/total-wind-east-fps") \
  X(AtmosphereTotalWindDownFps, "atmosphere/total-wind-down-fps") \
  X(InertiaMassSlugs, "inertia/mass-slugs") \
  X(InertiaWeightLbs, "inertia/weight-lbs") \
  X(InertiaEmptyWeightLbs, "inertia/empty-weight-lbs") \
  X(InertiaCgXIn, "inertia/cg-x-in") \
  X(InertiaCgYIn, "inertia/cg-y-in") \
  X(InertiaCgZIn, "inertia/cg-z-in") \
  X(InertiaIxxSlugsFt2, "inertia/ixx-slugs_ft2") \
  X(InertiaIyySlugsFt2, "inertia/iyy-slugs_ft2") \
  X(InertiaIzzSlugsFt2, "inertia/izz-slugs_ft2") \
  X(InertiaIxySlugsFt2, "inertia/ixy-slugs_ft2") \
  X(InertiaIxzSlugsFt2, "inertia/ixz-slugs_ft2") \
  X(InertiaIyzSlugsFt2, "inertia/iyz-slugs_ft2") \
  X(ForcesFbxAeroLbs, "forces/fbx-aero-lbs") \
  X(ForcesFbyAeroLbs, "forces/fby-aero-lbs") \
  X(ForcesFbzAeroLbs, "forces/fbz-aero-lbs") \
  X(ForcesFwxAeroLbs, "forces/fwx-aero-lbs") \
  X(ForcesFwyAeroLbs, "forces/fwy-aero-lbs") \
  X(ForcesFwzAeroLbs, "forces/fwz-aero-lbs") \
  X(ForcesFbxPropLbs, "forces/fbx-prop-lbs") \
  X(ForcesFbyPropLbs, "forces/fby-prop-lbs") \
  X(ForcesFbzPropLbs, "forces/fbz-prop-lbs") \
  X(ForcesFbxGearLbs, "forces/fbx-gear-lbs") \
  X(ForcesFbyGearLbs, "forces/fby-gear-lbs") \
  X(ForcesFbzGearLbs, "forces/fbz-gear-lbs") \
  X(ForcesFbxTotalLbs, "forces/fbx-total-lbs") \
  X(ForcesFbyTotalLbs, "forces/fby-total-lbs") \
  X(ForcesFbzTotalLbs, "forces/fbz-total-lbs") \
  X(ForcesLoadFactor, "forces/load-factor") \
  X(ForcesLodNorm, "forces/lod-norm") \
  X(MomentsLAeroLbsft, "moments/l-aero-lbsft") \
  X(MomentsMAeroLbsft, "moments/m-aero-lbsft") \
  X(MomentsNAeroLbsft, "moments/n-aero-lbsft") \
  X(MomentsLPropLbsft, "moments/l-prop-lbsft") \
  X(MomentsMPropLbsft, "moments/m-prop-lbsft") \
  X(MomentsNPropLbsft, "moments/n-prop-lbsft") \
  X(MomentsLGearLbsft, "moments/l-gear-lbsft") \
  X(MomentsMGearLbsft, "moments/m-gear-lbsft") \
  X(MomentsNGearLbsft, "moments/n-gear-lbsft") \
  X(MomentsLTotalLbsft, "moments/l-total-lbsft") \
  X(MomentsMTotalLbsft, "moments/m-total-lbsft") \
  X(MomentsNTotalLbsft, "moments/n-total-lbsft") \
  X(GearWowAny, "gear/wow") \
  X(PropulsionTotalFuelLbs, "propulsion/total-fuel-lbs") \
  X(PropulsionTatR, "propulsion/tat-r") \
  X(PropulsionTatC, "propulsion/tat-c") \
  X(PropulsionPtLbsSqft, "propulsion/pt-lbs_sqft")
// clang-format on

/// The properties the physics core publishes, at fixed indices 0 .. Count-1 of every catalog.
enum class CoreProperty : PropertyIndex {
#define FDM_CORE_ENUM(e, n) e,
  FDM_CORE_PROPERTIES(FDM_CORE_ENUM)
#undef FDM_CORE_ENUM
      Count
};

/// @return the catalog index of a core property.
constexpr PropertyIndex index(CoreProperty p) { return static_cast<PropertyIndex>(p); }

/// @return the JSBSim name of a core property, e.g. "aero/qbar-psf".
const char* to_string(CoreProperty p);

/// @return `name` in canonical form: leading '/' and every "[0]" removed, surrounding white space
///         trimmed. An empty result means the name was empty.
std::string canonical_property_name(std::string_view name);

/// @return true if `name` (canonical or not) is a well-formed property path: non-empty segments of
///         letters, digits and `_-.+` separated by '/', each optionally followed by `[N]`.
bool is_valid_property_name(std::string_view name);

/// Name -> index table with a default value per property. Thread-compatible; a catalog is
/// normally filled while an aircraft loads and then only read.
class PropertyCatalog {
 public:
  /// Makes a catalog that already holds every CoreProperty at its fixed index.
  PropertyCatalog();
  PropertyCatalog(const PropertyCatalog&) = default;
  PropertyCatalog& operator=(const PropertyCatalog&) = default;
  PropertyCatalog(PropertyCatalog&&) noexcept = default;
  PropertyCatalog& operator=(PropertyCatalog&&) noexcept = default;

  /// Finds or creates a property.
  /// @param name any form of the name (it is canonicalised).
  /// @param default_value initial value of a property created by this call.
  /// @return its index.
  /// @throws fdm::Error if the name is not a valid property path.
  PropertyIndex intern(std::string_view name, double default_value = 0.0);

  /// @return the index of `name`, or kNoProperty.
  PropertyIndex find(std::string_view name) const;

  /// @return the number of properties.
  std::size_t size() const { return names_.size(); }

  /// @return the canonical name of property `i` (0 <= i < size()).
  const std::string& name(PropertyIndex i) const { return names_[static_cast<std::size_t>(i)]; }

  /// @return the initial value of property `i`.
  double default_value(PropertyIndex i) const { return defaults_[static_cast<std::size_t>(i)]; }

  /// Sets the initial value that make_values() gives property `i`.
  void set_default_value(PropertyIndex i, double value) {
    defaults_[static_cast<std::size_t>(i)] = value;
  }

  /// @return a value vector with every property at its default.
  std::vector<double> make_values() const { return defaults_; }

  /// @return every canonical name, in index order.
  const std::vector<std::string>& names() const { return names_; }

  /// @return true if core property `p` was named to intern() after this catalog was made, i.e.
  ///         an aircraft file (a function, system, sensor, output ...) refers to it. A Model
  ///         computes every step the outputs its aircraft refers to, the others when read.
  bool referenced(CoreProperty p) const { return referenced_[static_cast<std::size_t>(p)] != 0; }

 private:
  // Index of `name` (canonical) whose hash is `hash`, or kNoProperty.
  PropertyIndex lookup(std::string_view name, std::uint32_t hash) const;
  // Appends a canonical, valid name not yet in the catalog.
  PropertyIndex insert(std::string_view name, std::uint32_t hash, double default_value);

  std::vector<std::uint8_t> referenced_;  // per core property
  std::vector<std::string> names_;
  std::vector<double> defaults_;
  std::vector<std::uint32_t> hashes_;  // per name
  std::vector<PropertyIndex> slots_;   // open-addressing table of name indices (kNoProperty: empty)
};

}  // namespace fdm
