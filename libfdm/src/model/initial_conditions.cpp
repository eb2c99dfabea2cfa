// Initial conditions: the JSBSim init-file reader and Model::set_initial_conditions.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "fdm/earth.hpp"
#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"
#include "xml/element.hpp"

namespace fdm {

namespace u = units;

namespace internal {
Eigen::Matrix3d R_ned_from_euler(double phi, double theta, double psi);
}  // namespace internal

namespace {

// Geodetic latitude of a point at height h whose geocentric latitude is lat_gc.
double geodetic_from_geocentric(double lat_gc, double h_m) {
  double lat = lat_gc;
  for (int i = 0; i < 8; ++i) {
    const double gc = geocentric_latitude_rad(GeodeticPosition{lat, 0.0, h_m});
    lat += lat_gc - gc;
  }
  return lat;
}

// The value of `e` in `to` (an SI unit name), read in `fallback_unit` when it has no unit=.
// The fallbacks are the units JSBSim's version-1 reader assumes for a bare number (checked
// against the reference JSBSim): latitude, longitude, psi, theta, phi in RAD; alpha, beta, gamma
// and winddir in DEG; altitudes and elevation in FT; vt, vc and vwind in KTS; body and NED
// velocities and roc in FT/SEC; p, q, r in RAD/SEC.
double value_in(const xml::Element& e, const char* to, const char* fallback_unit) {
  const std::string unit = e.attribute("unit");
  return xml::convert(e.number(), unit.empty() ? std::string_view(fallback_unit) : std::string_view(unit), to, e);
}

// Plausibility limits of an initialization file's altitudes (and <elevation>), in feet: from
// below the deepest dry land to beyond geostationary orbit. A value outside is a typo or a
// corrupt file, refused naming the element rather than flown.
constexpr double kMinInitAltitudeFt = -50000.0;
constexpr double kMaxInitAltitudeFt = 2.0e8;

// An altitude-like element in metres (unit attribute, else FT), within the limits above.
double altitude_in(const xml::Element& e) {
  const double h_m = value_in(e, "M", "FT");
  const double h_ft = h_m / u::kFtToM;
  if (!(std::isfinite(h_ft) && h_ft >= kMinInitAltitudeFt && h_ft <= kMaxInitAltitudeFt)) {
    e.fail("<" + e.name() + "> " + e.text() + " is outside -50000..2e8 ft");
  }
  return h_m;
}

// A speed (<vt>, <vc>, <mach>): finite and >= 0.
double speed_in(const xml::Element& e, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) e.fail("<" + e.name() + "> " + e.text() + " must be >= 0");
  return value;
}

// <running> elements (both versions): -1 all engines, or an engine index.
void read_running(const xml::Element& root, InitialConditions& ic) {
  for (const xml::Element& e : root.children("running")) {
    const double n = e.number();
    if (n < -1 || n != std::floor(n)) e.fail("<running> must be -1 (all engines) or an engine index");
    ic.running_engines.push_back(static_cast<int>(n));
  }
}

// <targetNlf>: JSBSim's trim target load factor. Our trims are at 1 g, so 1 is honoured as it
// is and any other value is warned about.
void read_target_nlf(const xml::Element& root) {
  if (xml::Element e = root.child("targetNlf")) {
    const double n = e.number();
    if (n != 1.0) e.warn("<targetNlf> " + e.text() + " is not supported (trims are at 1 g); ignored");
  }
}

void load_v1(const xml::Element& root, InitialConditions& ic) {
  root.warn_unknown_children({"latitude", "longitude", "altitude", "altitudeAGL", "altitudeMSL", "elevation",
                              "vt", "vc", "ve", "mach", "ubody", "vbody", "wbody", "vnorth", "veast", "vdown",
                              "psi", "theta", "phi", "alpha", "beta", "gamma", "roc", "p", "q", "r", "winddir",
                              "vwind", "hwind", "xwind", "running", "targetNlf", "trim", "documentation",
                              "description"});
  // <ve> is not read by JSBSim 2020.3 (a file giving only <ve> starts at rest there): ignored
  // the same way, with a warning.
  if (xml::Element e = root.child("ve")) {
    e.warn("<ve> (equivalent airspeed) is not read by JSBSim 2020.3 either; ignored (give <vt>, <vc> or <mach>)");
  }
  // <trim>1</trim>: JSBSim 2020.3's standalone program trims on the ground (its "Ground Trim")
  // after loading such a file; other values do nothing there (checked with the binary).
  if (xml::Element e = root.child("trim")) {
    const double t = e.number();
    if (t == 1.0) ic.ground_trim_requested = true;
    else if (t != 0.0) e.warn("<trim> " + e.text() + ": JSBSim 2020.3 trims only for 1 (on the ground); ignored");
  }
  read_target_nlf(root);
  std::optional<double> lat_gc;
  if (xml::Element e = root.child("latitude")) {
    const double lat = value_in(e, "RAD", "RAD");
    const std::string type = e.attribute("type");
    if (type == "geod" || type == "geodetic") ic.latitude_geod_rad = lat;
    else if (type.empty() || type == "geoc" || type == "geocentric") lat_gc = lat;
    else e.fail("unknown latitude type '" + type + "' (geod, geoc)");
    if (std::abs(lat) > u::kPi / 2 + 1e-12) e.fail("latitude must be within -90..90 deg");
  }
  if (xml::Element e = root.child("longitude")) ic.longitude_rad = value_in(e, "RAD", "RAD");
  if (xml::Element e = root.child("elevation")) ic.terrain_elevation_m = altitude_in(e);
  // JSBSim's <altitude> is above the <elevation> (checked with the reference JSBSim 2020.3:
  // elevation 1000 ft, altitude 2000 ft flies at 3000 ft MSL); kept as the MSL altitude.
  if (xml::Element e = root.child("altitude")) ic.altitude_msl_m = ic.terrain_elevation_m + altitude_in(e);
  if (xml::Element e = root.child("altitudeMSL")) ic.altitude_msl_m = altitude_in(e);
  if (xml::Element e = root.child("altitudeAGL")) ic.altitude_agl_m = altitude_in(e);
  if (lat_gc) {
    const double h = ic.altitude_msl_m ? *ic.altitude_msl_m
                                       : ic.terrain_elevation_m + ic.altitude_agl_m.value_or(0.0);
    ic.latitude_geod_rad = geodetic_from_geocentric(*lat_gc, h);
  }
  if (xml::Element e = root.child("vt")) ic.true_airspeed_m_s = speed_in(e, value_in(e, "M/S", "KTS"));
  if (xml::Element e = root.child("vc")) ic.calibrated_airspeed_m_s = speed_in(e, value_in(e, "M/S", "KTS"));
  if (xml::Element e = root.child("mach")) ic.mach = speed_in(e, e.number());
  const bool has_body = root.child("ubody") || root.child("vbody") || root.child("wbody");
  if (has_body) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    const char* names[3] = {"ubody", "vbody", "wbody"};
    for (int i = 0; i < 3; ++i) {
      if (xml::Element e = root.child(names[i])) v[i] = value_in(e, "M/S", "FT/SEC");
    }
    ic.velocity_body_m_s = v;
  }
  const bool has_ned = root.child("vnorth") || root.child("veast") || root.child("vdown");
  if (has_ned) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    const char* names[3] = {"vnorth", "veast", "vdown"};
    for (int i = 0; i < 3; ++i) {
      if (xml::Element e = root.child(names[i])) v[i] = value_in(e, "M/S", "FT/SEC");
    }
    ic.velocity_ned_m_s = v;
  }
  auto angle = [&root](const char* n, const char* fallback_unit) -> std::optional<double> {
    if (xml::Element e = root.child(n)) return value_in(e, "RAD", fallback_unit);
    return std::nullopt;
  };
  ic.psi_rad = angle("psi", "RAD").value_or(0.0);
  ic.theta_rad = angle("theta", "RAD").value_or(0.0);
  ic.phi_rad = angle("phi", "RAD").value_or(0.0);
  ic.alpha_rad = angle("alpha", "DEG");
  ic.beta_rad = angle("beta", "DEG");
  ic.gamma_rad = angle("gamma", "DEG");
  // JSBSim reads a version-1 file in a fixed order, each value set keeping the others: <theta>
  // turns the body with the air velocity along it (the flight path then climbs at theta), and a
  // later <alpha> or <beta> turns the body off that path. So without <gamma> (or <roc>, or a
  // velocity vector) the flight path angle is the <theta> given (0 without one) and the pitch
  // follows from alpha (checked with the 2020.3 binary: theta 5, alpha 2, beta 1, phi 10 flies at
  // gamma 5, theta 7.14 deg; alpha 2 alone at theta 2).
  if (!ic.gamma_rad && !root.child("roc") && !has_body && !has_ned && (ic.alpha_rad || ic.beta_rad)) {
    ic.gamma_rad = ic.theta_rad;
  }
  if (xml::Element e = root.child("roc")) {
    const double roc_m_s = value_in(e, "M/S", "FT/SEC");
    if (ic.true_airspeed_m_s && *ic.true_airspeed_m_s > 0) ic.gamma_rad = std::asin(std::clamp(roc_m_s / *ic.true_airspeed_m_s, -1.0, 1.0));
    else e.warn("<roc> needs <vt> in the same file; ignored");
  }
  auto rate = [&root](const char* n) {
    if (xml::Element e = root.child(n)) return value_in(e, "RAD/SEC", "RAD/SEC");
    return 0.0;
  };
  ic.body_rates_rad_s = Eigen::Vector3d(rate("p"), rate("q"), rate("r"));
  // JSBSim's winddir is the direction the air moves toward (its wind heading, psiw).
  if (xml::Element e = root.child("winddir")) {
    const double toward = value_in(e, "RAD", "DEG");
    ic.wind_from_rad = std::remainder(toward + u::kPi, 2.0 * u::kPi);
  }
  if (xml::Element e = root.child("vwind")) ic.wind_speed_m_s = value_in(e, "M/S", "KTS");
  if (xml::Element e = root.child("hwind")) ic.head_wind_m_s = value_in(e, "M/S", "KTS");
  if (xml::Element e = root.child("xwind")) ic.cross_wind_m_s = value_in(e, "M/S", "KTS");
  read_running(root, ic);
}

// JSBSim's very old init files (before its XML format) wrote "UBODY 100.0"-style keyword lines;
// inside an <initialize> element JSBSim 2020.3 reads none of them (the aircraft starts at rest at
// latitude 0, longitude 0, sea level) and says nothing. Warned about here, naming the file.
void warn_text_format(const xml::Element& root) {
  const std::string text = root.text();
  if (text.empty()) return;
  const std::string first = text.substr(0, std::min<std::size_t>(text.find('\n'), 40));
  root.warn("<initialize> holds text ('" + first +
            "' ...): the old text init format, which neither JSBSim 2020.3 nor avsim reads; every value "
            "not given as an element is its default (latitude 0, longitude 0, altitude 0, at rest)");
}

// ---- Version 2 ------------------------------------------------------------------------------
// The format is JSBSim's (FGInitialCondition, version="2.0"): <position>, <orientation>,
// <velocity> and <attitude_rate>, each with a frame= attribute and a unit= that applies to its
// children. Frame names are case-insensitive, as in JSBSim.

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The frame= of `e`, lower case, which must be one of `allowed` (written as the error shows them).
std::string frame_of(const xml::Element& e, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
  if (!e.has_attribute("frame")) e.fail("<" + e.name() + "> needs a frame= attribute (" + list + ")");
  const std::string f = lower(e.attribute("frame"));
  for (const char* a : allowed) {
    if (f == lower(a)) return f;
  }
  e.fail("unknown frame '" + e.attribute("frame") + "' for <" + e.name() + "> (expected " + list + ")");
}

// The one child of `parent` called `name` (or nothing); two of them are an error.
xml::Element single_child(const xml::Element& parent, const char* name) {
  const std::vector<xml::Element> all = parent.children(name);
  if (all.size() > 1) all[1].fail(std::string("more than one <") + name + "> in <" + parent.name() + ">");
  return all.empty() ? xml::Element() : all.front();
}

// A number child of a v2 frame element in unit `to`: its own unit=, else the parent's, else
// `fallback` (the unit JSBSim assumes for a bare number).
double v2_value(const xml::Element& e, const xml::Element& parent, const char* to, const char* fallback) {
  std::string unit = e.attribute("unit");
  if (unit.empty()) unit = parent.attribute("unit");
  if (unit.empty()) unit = fallback;
  return xml::convert(e.number(), unit, to, e);
}

// The three components of a v2 vector element: <x> <y> <z>, or <roll> <pitch> <yaw> when
// `rpy_alias` (JSBSim accepts either name for each axis). With `all_required` each must be there;
// otherwise a missing one reads 0, as JSBSim's FGXMLElement::FindElementTripletConvertTo reads
// it, and so does a vector with none of them (e.g. <u> <v> <w>, which JSBSim's own orbiting
// ball's init file gives and JSBSim 2020.3 flies at rest): warned, naming what is read instead.
Eigen::Vector3d v2_triplet(const xml::Element& e, const char* to, const char* fallback, bool rpy_alias,
                           bool all_required) {
  static constexpr const char* kXyz[3] = {"x", "y", "z"};
  static constexpr const char* kRpy[3] = {"roll", "pitch", "yaw"};
  const std::string expected = rpy_alias ? "<roll>, <pitch>, <yaw> (or <x>, <y>, <z>)" : "<x>, <y>, <z>";
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  int found = 0;
  for (int i = 0; i < 3; ++i) {
    xml::Element c = single_child(e, kXyz[i]);
    if (rpy_alias) {
      if (xml::Element a = single_child(e, kRpy[i])) {
        if (c) a.fail(std::string("<") + e.name() + "> gives both <" + kXyz[i] + "> and <" + kRpy[i] + ">; give one");
        c = a;
      }
    }
    if (!c) {
      if (all_required) {
        e.fail("<" + e.name() + "> is missing its " + (rpy_alias ? kRpy[i] : kXyz[i]) + " coordinate (expected " +
               expected + ")");
      }
      continue;
    }
    v[i] = v2_value(c, e, to, fallback);
    ++found;
  }
  if (found == 0) {
    e.warn("<" + e.name() + "> gives no coordinate (expected " + expected +
           "): all three read 0, as JSBSim reads them");
  }
  return v;
}

// The latitude/longitude form of <position>: latitude, longitude and one of radius,
// altitudeAGL, altitudeMSL or altitude (above <elevation>, as in version 1; JSBSim's version-2
// reader does not know it).
void v2_position_geographic(const xml::Element& pos, const std::string& frame, InitialConditions& ic) {
  const xml::Element lat_e = single_child(pos, "latitude");
  const xml::Element lon_e = single_child(pos, "longitude");
  // JSBSim takes a missing latitude or longitude as 0 (its own manual's example, the orbiting
  // ball's reset00_v2.xml, gives only <altitudeMSL>); so do we, with a warning.
  if (!lat_e) pos.warn("<position> has no <latitude>: 0 deg, as JSBSim takes it");
  if (!lon_e) pos.warn("<position> has no <longitude>: 0 deg, as JSBSim takes it");
  const double lat = lat_e ? v2_value(lat_e, pos, "RAD", "RAD") : 0.0;
  if (!std::isfinite(lat) || std::abs(lat) > u::kPi / 2 + 1e-12) lat_e.fail("latitude must be within -90..90 deg");
  // Latitude type: its type= attribute; the frames geodetic/geocentric name it; ECEF defaults to
  // geocentric as JSBSim does.
  const std::string type = lat_e ? lat_e.attribute("type") : std::string();
  bool geodetic;
  if (type == "geod" || type == "geodetic") geodetic = true;
  else if (type == "geoc" || type == "geocentric") geodetic = false;
  else if (type.empty()) geodetic = frame == "geodetic";
  else lat_e.fail("unknown latitude type '" + type + "' (geodetic, geocentric)");
  if ((frame == "geodetic" && !geodetic) || (frame == "geocentric" && geodetic)) {
    lat_e.fail("latitude type '" + type + "' contradicts <position frame=\"" + pos.attribute("frame") + "\">");
  }
  ic.longitude_rad = lon_e ? v2_value(lon_e, pos, "RAD", "RAD") : 0.0;
  if (!std::isfinite(ic.longitude_rad)) lon_e.fail("longitude must be finite");

  xml::Element height;
  for (const char* n : {"radius", "altitudeAGL", "altitudeMSL", "altitude"}) {
    if (xml::Element e = single_child(pos, n)) {
      if (height) e.fail("<position> gives both <" + height.name() + "> and <" + e.name() + ">; give one");
      height = e;
    }
  }
  if (!height) {
    pos.fail("<position> is missing its altitude (expected one of <altitudeAGL>, <altitudeMSL>, <altitude>, "
             "<radius>)");
  }
  const double h_m = v2_value(height, pos, "M", "FT");
  if (!std::isfinite(h_m)) height.fail(height.name() + " must be finite");
  if (height.name() != "radius" && !(h_m / u::kFtToM >= kMinInitAltitudeFt && h_m / u::kFtToM <= kMaxInitAltitudeFt)) {
    height.fail("<" + height.name() + "> " + height.text() + " is outside -50000..2e8 ft");
  }
  if (height.name() == "radius") {
    if (h_m <= 0.0) height.fail("radius must be > 0");
    if (geodetic) {
      ic.latitude_geod_rad = lat;
      ic.radius_m = h_m;
    } else {  // geocentric latitude and radius: an ECEF point, on any planet
      ic.position_ecef_m = Eigen::Vector3d(h_m * std::cos(lat) * std::cos(ic.longitude_rad),
                                           h_m * std::cos(lat) * std::sin(ic.longitude_rad), h_m * std::sin(lat));
    }
    return;
  }
  if (height.name() == "altitudeAGL") ic.altitude_agl_m = h_m;
  else if (height.name() == "altitude") ic.altitude_msl_m = ic.terrain_elevation_m + h_m;
  else ic.altitude_msl_m = h_m;
  if (geodetic) {
    ic.latitude_geod_rad = lat;
  } else {
    const double h = ic.altitude_msl_m ? *ic.altitude_msl_m : ic.terrain_elevation_m + ic.altitude_agl_m.value_or(0.0);
    ic.latitude_geod_rad = geodetic_from_geocentric(lat, h);
  }
}

void load_v2(const xml::Element& root, InitialConditions& ic) {
  static constexpr const char* kVersion1Only[] = {
      "latitude", "longitude", "altitude", "altitudeAGL", "altitudeMSL", "vt", "vc", "ve", "mach", "ubody",
      "vbody", "wbody", "vnorth", "veast", "vdown", "psi", "theta", "phi", "alpha", "beta", "gamma", "roc",
      "p", "q", "r", "winddir", "vwind", "hwind", "xwind", "vground", "trim"};
  for (xml::Element c = root.first_child(); c; c = c.next_sibling()) {
    const std::string n = c.name();
    if (std::find(std::begin(kVersion1Only), std::end(kVersion1Only), n) != std::end(kVersion1Only)) {
      c.warn("<" + n + "> is a version-1 init file element; ignored in a version-2 file (use <position>, "
             "<orientation>, <velocity>, <attitude_rate>)");
    }
  }
  root.warn_unknown_children({"position", "orientation", "velocity", "attitude_rate", "elevation", "running",
                              "targetNlf", "earth_position_angle", "planet_position_angle",
                              "planet_rotation_rate", "documentation", "description", "latitude", "longitude",
                              "altitude", "altitudeAGL", "altitudeMSL", "vt", "vc", "ve", "mach", "ubody", "vbody",
                              "wbody", "vnorth", "veast", "vdown", "psi", "theta", "phi", "alpha", "beta", "gamma",
                              "roc", "p", "q", "r", "winddir", "vwind", "hwind", "xwind", "vground", "trim"});
  if (xml::Element e = single_child(root, "planet_rotation_rate")) {
    e.warn("<planet_rotation_rate> is not supported (the aircraft's <planet> or a planet file sets it); ignored");
  }
  // The angle from the file's ECI x axis to ECEF's at the initial time. libfdm's ECI is aligned
  // with ECEF then, so the file's ECI values are rotated into ECEF by it.
  double epa = 0.0;
  if (xml::Element e = single_child(root, "earth_position_angle")) epa = value_in(e, "RAD", "RAD");
  if (xml::Element e = single_child(root, "planet_position_angle")) epa = value_in(e, "RAD", "RAD");
  const Eigen::Matrix3d R_ecef_from_file_eci = R_ecef_from_eci(epa);
  if (xml::Element e = single_child(root, "elevation")) ic.terrain_elevation_m = altitude_in(e);

  const xml::Element pos = single_child(root, "position");
  if (!pos) root.fail("a version-2 init file needs a <position> (frame ECEF, ECI, geodetic or geocentric)");
  {
    const std::string frame = frame_of(pos, {"ECEF", "ECI", "geodetic", "geocentric"});
    pos.warn_unknown_children(
        {"x", "y", "z", "latitude", "longitude", "radius", "altitudeAGL", "altitudeMSL", "altitude"});
    const bool xyz = pos.child("x") || pos.child("y") || pos.child("z");
    const bool geographic = pos.child("latitude") || pos.child("longitude") || pos.child("radius") ||
                            pos.child("altitudeAGL") || pos.child("altitudeMSL") || pos.child("altitude");
    if (xyz && geographic) pos.fail("<position> gives both <x>/<y>/<z> and latitude/longitude/altitude; give one form");
    if (frame == "eci" || (frame == "ecef" && xyz)) {
      if (!xyz) pos.fail("<position frame=\"ECI\"> takes <x>, <y>, <z> (use frame=\"ECEF\" for latitude/longitude)");
      const Eigen::Vector3d r = v2_triplet(pos, "M", "FT", false, true);
      if (!r.allFinite() || r.norm() < 1.0) pos.fail("<position> must be a finite point away from the planet's centre");
      ic.position_ecef_m = frame == "eci" ? Eigen::Vector3d(R_ecef_from_file_eci * r) : r;
    } else {
      if (xyz) {
        pos.fail("<position frame=\"" + pos.attribute("frame") +
                 "\"> takes latitude/longitude/altitude, not <x>, <y>, <z>");
      }
      v2_position_geographic(pos, frame, ic);
    }
  }

  if (const xml::Element e = single_child(root, "orientation")) {
    const std::string frame = frame_of(e, {"local", "ECEF", "ECI"});
    e.warn_unknown_children({"x", "y", "z", "roll", "pitch", "yaw"});
    const Eigen::Vector3d euler = v2_triplet(e, "RAD", "RAD", true, false);
    if (!euler.allFinite()) e.fail("<orientation> angles must be finite");
    if (frame == "local") {
      ic.phi_rad = euler.x();
      ic.theta_rad = euler.y();
      ic.psi_rad = euler.z();
    } else {
      // Euler angles (roll, pitch, yaw applied z-y-x) of the body relative to the frame's axes.
      Eigen::Matrix3d R = internal::R_ned_from_euler(euler.x(), euler.y(), euler.z());
      if (frame == "eci") R = R_ecef_from_file_eci * R;
      ic.q_ecef_from_body = Eigen::Quaterniond(R).normalized();
    }
  }

  if (const xml::Element e = single_child(root, "velocity")) {
    const std::string frame = frame_of(e, {"local", "body", "ECEF", "ECI"});
    e.warn_unknown_children({"x", "y", "z"});
    const Eigen::Vector3d v = v2_triplet(e, "M/S", "FT/SEC", false, false);
    if (!v.allFinite()) e.fail("<velocity> components must be finite");
    if (frame == "local") ic.velocity_ned_m_s = v;
    else if (frame == "body") ic.velocity_body_m_s = v;
    else if (frame == "ecef") ic.velocity_ecef_m_s = v;
    else ic.velocity_eci_m_s = R_ecef_from_file_eci * v;
  } else {
    ic.velocity_body_m_s = Eigen::Vector3d::Zero();  // JSBSim: at rest relative to the Earth
  }

  // Without <attitude_rate> (or with one that names no frame, which JSBSim ignores) the body
  // does not turn relative to the local frame.
  ic.body_rates_local_rad_s = Eigen::Vector3d::Zero();
  if (const xml::Element e = single_child(root, "attitude_rate")) {
    if (!e.has_attribute("frame")) {
      e.warn("<attitude_rate> without frame= is ignored (as JSBSim does): the body starts without rotation "
             "relative to the local frame; give frame=\"body\", \"local\", \"ECEF\" or \"ECI\"");
    } else {
      const std::string frame = frame_of(e, {"body", "local", "ECEF", "ECI"});
      e.warn_unknown_children({"x", "y", "z"});
      const Eigen::Vector3d w = v2_triplet(e, "RAD/SEC", "RAD/SEC", false, false);
      if (!w.allFinite()) e.fail("<attitude_rate> components must be finite");
      ic.body_rates_local_rad_s.reset();
      if (frame == "body") ic.body_rates_rad_s = w;
      else if (frame == "local") ic.body_rates_local_rad_s = w;
      else if (frame == "ecef") ic.body_rates_ecef_rad_s = w;
      else ic.body_rates_eci_rad_s = R_ecef_from_file_eci * w;
    }
  }
  read_target_nlf(root);
  read_running(root, ic);
}

}  // namespace

InitialConditions load_initial_conditions(const std::filesystem::path& file) {
  xml::Document doc = [&file] {
    try {
      return xml::load_file(file);
    } catch (const XmlError& e) {
      // A file that is not XML at all: likely the old text format (keyword lines), which JSBSim
      // 2020.3 cannot read either (it stops with an exception).
      std::ifstream in(file);
      char c = 0;
      while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {}
      if (in && c != '<') {
        throw XmlError(e.file(), 1, "not an XML init file: JSBSim's old text format (keyword lines such as "
                                    "'UBODY 100') is read neither by JSBSim 2020.3 nor by avsim; write an "
                                    "<initialize> file (version 1 or 2)");
      }
      throw;
    }
  }();
  const xml::Element root = doc.root();
  if (root.name() != "initialize") root.fail("expected <initialize> as the root element, found <" + root.name() + ">");
  InitialConditions ic;
  warn_text_format(root);
  // JSBSim: no version= is version 1; 1.x version 1; 2.x version 2; 3 and later are refused.
  double version = 1.0;
  if (root.has_attribute("version")) {
    const std::optional<double> v = xml::parse_number(root.attribute("version"));
    if (!v) root.fail("init file version '" + root.attribute("version") + "' is not a number (expected 1.0 or 2.0)");
    version = *v;
  }
  if (version >= 3.0 || version < 1.0) {
    root.fail("init file version " + root.attribute("version") + " is not supported (expected 1.x or 2.x)");
  }
  if (version >= 2.0) load_v2(root, ic);
  else load_v1(root, ic);
  return ic;
}

namespace {

// Pitch angle that gives flight path angle gamma for air-relative alpha, beta at bank phi.
double theta_for_gamma(double gamma, double alpha, double beta, double phi) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const double cp = std::cos(phi), sp = std::sin(phi);
  // sin(gamma) = a sin(theta) - b cos(theta)
  const double a = ca * cb, b = sb * sp + sa * cb * cp;
  const double r = std::hypot(a, b);
  if (r < 1e-12) return gamma;
  const double s = std::clamp(std::sin(gamma) / r, -1.0, 1.0);
  return std::asin(s) + std::atan2(b, a);
}

// Height above the planet of the point at geodetic latitude lat and longitude lon whose distance
// from the centre is radius_m (d|r|/dh is within 1e-5 of 1, so a few fixed-point steps do).
double height_for_radius(const internal::Planet& planet, double lat, double lon, double radius_m) {
  double h = 0.0;
  for (int i = 0; i < 6; ++i) h += radius_m - internal::planet_ecef(planet, GeodeticPosition{lat, lon, h}).norm();
  return h;
}

// Angular velocity of the local NED frame relative to ECEF, NED components, for a velocity
// relative to the Earth v_ned at geodetic latitude lat and height h: (lon_dot cos lat, -lat_dot,
// -lon_dot sin lat) with lat_dot = v_n / (M + h), lon_dot = v_e / ((N + h) cos lat).
Eigen::Vector3d transport_rate_ned(const internal::Planet& planet, double lat, double h, const Eigen::Vector3d& v_ned) {
  const double M = planet.spherical() ? planet.semimajor_axis_m : meridian_radius_m(lat);
  const double N = planet.spherical() ? planet.semimajor_axis_m : prime_vertical_radius_m(lat);
  const double c = std::cos(lat);
  const double down = std::abs(c) < 1e-12 ? 0.0 : -v_ned.y() * std::sin(lat) / ((N + h) * c);
  return Eigen::Vector3d(v_ned.y() / (N + h), -v_ned.x() / (M + h), down);
}

}  // namespace

namespace internal {

// Sets the rigid state from an Earth-relative description at the current time.
void set_rigid_state(ModelImpl& m, double lat, double lon, double alt, const Eigen::Matrix3d& R_ned_b,
                     const Eigen::Vector3d& v_body_earth, const Eigen::Vector3d& w_body_earth) {
  const Eigen::Vector3d r_ecef = planet_ecef(m.def->planet, GeodeticPosition{lat, lon, alt});
  const Eigen::Matrix3d R_ecef_ned = R_ecef_from_ned(lat, lon);
  const Eigen::Matrix3d R_i_e = m.R_ecef_from_eci_at(m.time_s).transpose();
  const Eigen::Vector3d omega_e(0.0, 0.0, m.earth_rate());
  m.x.r_eci_m = R_i_e * r_ecef;
  const Eigen::Matrix3d R_ecef_b = R_ecef_ned * R_ned_b;
  m.x.v_eci_m_s = R_i_e * (R_ecef_b * v_body_earth) + omega_e.cross(m.x.r_eci_m);
  const Eigen::Matrix3d R_i_b = R_i_e * R_ecef_b;
  m.x.q_eci_from_body = Eigen::Quaterniond(R_i_b).normalized();
  m.x.omega_body_rad_s = w_body_earth + R_i_b.transpose() * omega_e;
}

Eigen::Matrix3d R_ned_from_euler(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Evaluates the model at the current state without advancing it (JSBSim's RunIC): systems run
// with dt = 0, loads and published outputs are made consistent.
void settle_outputs(ModelImpl& m, double* v) {
  m.wind.step(0.0, m.state.altitude_agl_m, m.state.true_airspeed_m_s, m.state.q_ned_from_body.toRotationMatrix());
  publish_outputs(m, v, nullptr);
  m.wind.step(0.0, m.state.altitude_agl_m, m.state.true_airspeed_m_s, m.state.q_ned_from_body.toRotationMatrix());
  publish_outputs(m, v, nullptr);
  StepContext ctx{v, 0.0, &m.rng, false};
  m.ground = GroundState{};  // the contacts start afresh (JSBSim's FGLGear::ResetToIC)
  compute_loads(m, v, ctx);
  m.last_derivative = rigid_derivative(m, m.x, m.time_s, m.loads);
  publish_outputs(m, v, &m.last_derivative);
  m.previous_loads = m.loads;
  m.have_previous_loads = false;
  m.history_count = 0;
  m.stiff_last_dM.setZero();
  m.stiff_alternations = {};
  m.stiff_fallback = false;
}

}  // namespace internal

void Model::set_initial_conditions(const InitialConditions& ic) {
  internal::ModelImpl& m = *impl_;
  const PropertyCatalog& cat = catalog();
  // Validate first: a refused IC leaves the model as it was.
  if (!std::isfinite(ic.latitude_geod_rad) || std::abs(ic.latitude_geod_rad) > u::kPi / 2 + 1e-12) {
    throw Error("initial conditions: latitude must be within -90..90 deg");
  }
  auto check_speed = [](const std::optional<double>& s, const char* what) {
    if (s && (!std::isfinite(*s) || *s < 0.0)) throw Error(std::string("initial conditions: ") + what + " must be >= 0");
  };
  check_speed(ic.true_airspeed_m_s, "true airspeed");
  check_speed(ic.calibrated_airspeed_m_s, "calibrated airspeed");
  check_speed(ic.mach, "mach");
  auto check_vector = [](const std::optional<Eigen::Vector3d>& v, const char* what) {
    if (v && !v->allFinite()) throw Error(std::string("initial conditions: ") + what + " must be finite");
  };
  check_vector(ic.position_ecef_m, "position_ecef_m");
  check_vector(ic.velocity_ecef_m_s, "velocity_ecef_m_s");
  check_vector(ic.velocity_eci_m_s, "velocity_eci_m_s");
  check_vector(ic.velocity_ned_m_s, "velocity_ned_m_s");
  check_vector(ic.velocity_body_m_s, "velocity_body_m_s");
  check_vector(ic.body_rates_local_rad_s, "body_rates_local_rad_s");
  check_vector(ic.body_rates_ecef_rad_s, "body_rates_ecef_rad_s");
  check_vector(ic.body_rates_eci_rad_s, "body_rates_eci_rad_s");
  if (!ic.body_rates_rad_s.allFinite()) throw Error("initial conditions: body_rates_rad_s must be finite");
  if (ic.position_ecef_m && ic.position_ecef_m->norm() < 1.0) {
    throw Error("initial conditions: position_ecef_m is at the planet's centre");
  }
  if (ic.radius_m && !(std::isfinite(*ic.radius_m) && *ic.radius_m > 0.0)) {
    throw Error("initial conditions: radius_m must be > 0");
  }
  if (ic.q_ecef_from_body && !(ic.q_ecef_from_body->coeffs().allFinite() && ic.q_ecef_from_body->norm() > 1e-9)) {
    throw Error("initial conditions: q_ecef_from_body must be a finite, non-zero quaternion");
  }
  for (int e : ic.running_engines) {
    if (e < -1 || e >= definition().engine_count()) {
      throw Error("initial conditions: engine " + std::to_string(e) + " does not exist (the aircraft has " +
                  std::to_string(definition().engine_count()) + ")");
    }
  }
  m.time_s = 0.0;
  m.frame = 0;
  m.diverged = false;
  m.restart_tracking();  // the Earth angle at t = 0 from scratch, not turned back from the last step's
  m.terrain_elevation_m = ic.terrain_elevation_m;
  // Position: ECEF, else latitude/longitude with a radius, else with an altitude.
  double lat = ic.latitude_geod_rad, lon = ic.longitude_rad, alt = 0.0;
  if (ic.position_ecef_m) {
    const GeodeticSolution g = internal::planet_geodetic(m.def->planet, *ic.position_ecef_m);
    lat = g.position.lat_rad;
    lon = g.position.lon_rad;
    alt = g.position.alt_m;
  } else if (ic.radius_m) {
    alt = height_for_radius(m.def->planet, lat, lon, *ic.radius_m);
  } else {
    alt = ic.altitude_msl_m ? *ic.altitude_msl_m : ic.terrain_elevation_m + ic.altitude_agl_m.value_or(0.0);
  }
  // Reset every property (FCS and engine state included) to the definition's defaults.
  std::vector<double> fresh = cat.make_values();
  if (m.own_catalog) {
    for (std::size_t i = m.def->catalog.size(); i < fresh.size() && i < values_.size(); ++i) fresh[i] = values_[i];
  }
  values_ = std::move(fresh);
  m.rng.state = m.options.seed * 0x2545F4914F6CDD1Dull + 1;
  m.wind.reset(m.options.seed ^ 0x5DEECE66Dull);
  if (ic.wind_ned_m_s) m.wind.set_steady_wind_ned(*ic.wind_ned_m_s);
  else if (ic.wind_speed_m_s != 0.0) m.wind.set_steady_wind_from(ic.wind_from_rad, ic.wind_speed_m_s);
  const Eigen::Vector3d wind_ned = m.wind.mean_wind_ned_m_s(alt - ic.terrain_elevation_m);

  const double alpha = ic.alpha_rad.value_or(0.0), beta = ic.beta_rad.value_or(0.0);
  const Eigen::Matrix3d R_ned_ecef = R_ecef_from_ned(lat, lon).transpose();
  Eigen::Matrix3d R_ned_b;
  if (ic.q_ecef_from_body) {
    R_ned_b = R_ned_ecef * ic.q_ecef_from_body->normalized().toRotationMatrix();
  } else {
    double theta = ic.theta_rad;
    if (ic.gamma_rad) theta = theta_for_gamma(*ic.gamma_rad, alpha, beta, ic.phi_rad);
    R_ned_b = internal::R_ned_from_euler(ic.phi_rad, theta, ic.psi_rad);
  }
  const Eigen::Matrix3d R_b_ecef = R_ned_b.transpose() * R_ned_ecef;
  const Eigen::Vector3d omega_earth(0.0, 0.0, m.earth_rate());

  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();
  const AtmosphereState atm = m.atmosphere.at_geometric(alt);
  std::optional<double> vt = ic.true_airspeed_m_s;
  if (!vt && ic.mach) vt = *ic.mach * atm.speed_of_sound_m_s;
  if (!vt && ic.calibrated_airspeed_m_s) {
    vt = mach_from_calibrated_airspeed(*ic.calibrated_airspeed_m_s, atm.pressure_pa) * atm.speed_of_sound_m_s;
  }
  if (ic.velocity_eci_m_s) {
    // Our ECI axes coincide with ECEF's at the initial time.
    const Eigen::Vector3d r_ecef = internal::planet_ecef(m.def->planet, GeodeticPosition{lat, lon, alt});
    v_body = R_b_ecef * (*ic.velocity_eci_m_s - omega_earth.cross(r_ecef));
  } else if (ic.velocity_ecef_m_s) {
    v_body = R_b_ecef * *ic.velocity_ecef_m_s;
  } else if (ic.velocity_ned_m_s) {
    v_body = R_ned_b.transpose() * *ic.velocity_ned_m_s;
  } else if (ic.velocity_body_m_s) {
    v_body = *ic.velocity_body_m_s;
  } else if (vt) {
    const Eigen::Vector3d v_air(*vt * std::cos(alpha) * std::cos(beta), *vt * std::sin(beta),
                                *vt * std::sin(alpha) * std::cos(beta));
    v_body = v_air + R_ned_b.transpose() * wind_ned;
  }
  // <hwind>/<xwind> (version 1): as JSBSim's SetHeadWindKtsIC / SetCrossWindKtsIC, the velocity
  // relative to the ground stays what the file gave and the wind's component along the heading
  // (head wind, blowing from ahead: toward -heading) or across it (cross wind, blowing from left to
  // right: toward heading + 90 deg) is replaced; the airspeed, alpha and beta follow (checked with
  // the 2020.3 binary: vt 80 kt, psi 30 deg, hwind 10, xwind 5 kt flies at 90.14 kt, beta -3.18).
  if (ic.head_wind_m_s || ic.cross_wind_m_s) {
    Eigen::Vector3d wind = wind_ned;
    const Eigen::Vector3d toward_tail(-std::cos(ic.psi_rad), -std::sin(ic.psi_rad), 0.0);
    const Eigen::Vector3d toward_right(-std::sin(ic.psi_rad), std::cos(ic.psi_rad), 0.0);
    if (ic.head_wind_m_s) wind += (*ic.head_wind_m_s - wind.dot(toward_tail)) * toward_tail;
    if (ic.cross_wind_m_s) wind += (*ic.cross_wind_m_s - wind.dot(toward_right)) * toward_right;
    m.wind.set_steady_wind_ned(wind);
  }
  // Body rates relative to ECEF, body components.
  Eigen::Vector3d w_body = ic.body_rates_rad_s;
  if (ic.body_rates_eci_rad_s) {
    w_body = R_b_ecef * (*ic.body_rates_eci_rad_s - omega_earth);
  } else if (ic.body_rates_ecef_rad_s) {
    w_body = R_b_ecef * *ic.body_rates_ecef_rad_s;
  } else if (ic.body_rates_local_rad_s) {
    const Eigen::Vector3d transport = transport_rate_ned(m.def->planet, lat, alt, R_ned_b * v_body);
    w_body = R_ned_b.transpose() * (*ic.body_rates_local_rad_s + transport);
  }
  internal::set_rigid_state(m, lat, lon, alt, R_ned_b, v_body, w_body);
  m.start_ecef_m = internal::planet_ecef(m.def->planet, GeodeticPosition{lat, lon, alt});
  internal::update_mass(m, values_.data());
  if (m.def->has_propulsion && !ic.running_engines.empty()) {
    // the engines start in the air of the initial condition (JSBSim's InitRunning: a piston's
    // mixture for the altitude, a rocket's steady-state thrust at the ambient pressure)
    internal::settle_outputs(m, values_.data());
    for (int e : ic.running_engines) m.def->propulsion->set_running(values_.data(), e, true, false, true);
  }
  m.last_ic = ic;
  m.have_ic = true;
  internal::settle_outputs(m, values_.data());
  m.ic_state = m.state;
  m.ic_dirty = false;
  internal::publish_ic_properties(m.ic_properties, ic, m.ic_state, values_.data());
}

}  // namespace fdm
