// avsim.sim: the EO/IR payload model and the other players (avsim/payload.hpp, avsim/players.hpp).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "avsim/payload.hpp"
#include "avsim/players.hpp"
#include "sim_py.hpp"

namespace py = pybind11;
using avsim_py::with_kwargs;

namespace {

template <class E>
void add_str(py::enum_<E>& e) {
  e.def("__str__", [](E v) { return std::string(avsim::to_string(v)); }, "The enumerator name.");
}

}  // namespace

void init_payload_types(py::module_& m) {
  py::enum_<avsim::GimbalMode> gm(m, "GimbalMode", "Gimbal operating mode (#201 System Operating Mode order).");
  gm.value("Stowed", avsim::GimbalMode::Stowed, "At the stow angles, no image.")
      .value("Off", avsim::GimbalMode::Off, "Holds still, no image.")
      .value("Caged", avsim::GimbalMode::Caged, "At the cage angles (fixed to the airframe).")
      .value("Initialising", avsim::GimbalMode::Initialising, "For initialise_s, then Standby.")
      .value("Standby", avsim::GimbalMode::Standby, "Holds the angles, cameras on.")
      .value("Active", avsim::GimbalMode::Active, "Points by the pointing mode.")
      .value("Calibrating", avsim::GimbalMode::Calibrating, "For initialise_s, then Standby.");
  add_str(gm);
  py::enum_<avsim::PointingMode> pm(m, "PointingMode", "How the line of sight is pointed in Active.");
  pm.value("NoValue", avsim::PointingMode::NoValue, "Keep the present angles.")
      .value("AngleRelative", avsim::PointingMode::AngleRelative, "Gimbal angles relative to the vehicle.")
      .value("SlewRelative", avsim::PointingMode::SlewRelative, "Slew rates relative to the vehicle.")
      .value("SlewInertial", avsim::PointingMode::SlewInertial, "Slew rates in the local level frame (stabilised).")
      .value("LatLonSlaved", avsim::PointingMode::LatLonSlaved, "Stare at a point.")
      .value("TargetSlaved", avsim::PointingMode::TargetSlaved, "Track a player or vehicle by id.");
  add_str(pm);
  py::enum_<avsim::ImageOutput> io(m, "ImageOutput", "Which camera's image is output.");
  io.value("None_", avsim::ImageOutput::None, "No image.")
      .value("Eo", avsim::ImageOutput::Eo, "EO camera.")
      .value("Ir", avsim::ImageOutput::Ir, "IR camera.")
      .value("Both", avsim::ImageOutput::Both, "Both (the EO FOV is reported).");
  add_str(io);
  py::enum_<avsim::PayloadCommandResult> pr(m, "PayloadCommandResult", "Outcome of a payload command.");
  pr.value("Accepted", avsim::PayloadCommandResult::Accepted, "Applied.")
      .value("NoSuchStation", avsim::PayloadCommandResult::NoSuchStation, "No payload at that station.")
      .value("OutsideFieldOfRegard", avsim::PayloadCommandResult::OutsideFieldOfRegard,
             "Angles outside the gimbal limits.")
      .value("UnknownTarget", avsim::PayloadCommandResult::UnknownTarget, "No player or vehicle with that id.")
      .value("InvalidValue", avsim::PayloadCommandResult::InvalidValue, "A value missing or out of range.")
      .value("NotAvailable", avsim::PayloadCommandResult::NotAvailable, "Not fitted, or the payload failed.");
  add_str(pr);
  py::enum_<avsim::Side> side(m, "Side", "Allegiance of a player.");
  side.value("Friend", avsim::Side::Friend, "Friendly.")
      .value("Hostile", avsim::Side::Hostile, "Hostile.")
      .value("Neutral", avsim::Side::Neutral, "Neutral.")
      .value("Unknown", avsim::Side::Unknown, "Unknown.");
  add_str(side);
  py::enum_<avsim::PlayerKind> pk(m, "PlayerKind", "What a player is.");
  pk.value("GroundVehicle", avsim::PlayerKind::GroundVehicle, "Drives its route on the terrain.")
      .value("StationaryTarget", avsim::PlayerKind::StationaryTarget, "Stays at its first point.")
      .value("Aircraft", avsim::PlayerKind::Aircraft, "Flies its route at the points' altitudes.");
  add_str(pk);

  using CC = avsim::CameraConfig;
  py::class_<CC> cc(m, "CameraConfig", "One camera: zoom range (horizontal FOV [rad]), aspect, image size.");
  with_kwargs(cc, {"present", "min_hfov_rad", "max_hfov_rad", "aspect", "zoom_time_s", "width_px", "height_px"});
  cc.def_readwrite("present", &CC::present, "False: no such camera.")
      .def_readwrite("min_hfov_rad", &CC::min_hfov_rad, "Narrowest horizontal FOV [rad].")
      .def_readwrite("max_hfov_rad", &CC::max_hfov_rad, "Widest horizontal FOV [rad].")
      .def_readwrite("aspect", &CC::aspect, "Vertical / horizontal FOV.")
      .def_readwrite("zoom_time_s", &CC::zoom_time_s, "Widest to narrowest [s].")
      .def_readwrite("width_px", &CC::width_px, "Image width [px].")
      .def_readwrite("height_px", &CC::height_px, "Image height [px].");

  using MS = avsim::MaskSector;
  py::class_<MS> ms(m, "MaskSector", "Gimbal angles [rad] where the airframe blocks the view.");
  with_kwargs(ms, {"min_azimuth_rad", "max_azimuth_rad", "min_elevation_rad", "max_elevation_rad"});
  ms.def_readwrite("min_azimuth_rad", &MS::min_azimuth_rad, "[rad].")
      .def_readwrite("max_azimuth_rad", &MS::max_azimuth_rad, "[rad] (below min: through 180 deg).")
      .def_readwrite("min_elevation_rad", &MS::min_elevation_rad, "[rad].")
      .def_readwrite("max_elevation_rad", &MS::max_elevation_rad, "[rad].");

  using GC = avsim::GimbalConfig;
  py::class_<GC> gc(m, "GimbalConfig", "EO/IR gimbal definition (SI; see avsim/payload.hpp).");
  with_kwargs(gc, {"station", "name", "min_azimuth_rad", "max_azimuth_rad", "min_elevation_rad",
                   "max_elevation_rad", "max_rate_rad_s", "max_acceleration_rad_s2"});
  gc.def_readwrite("station", &GC::station, "Payload station 1..32.")
      .def_readwrite("name", &GC::name, "EO/IR type name.")
      .def_readwrite("mount_body_m", &GC::mount_body_m, "Mount position from the CG, body axes [m].")
      .def_readwrite("mount_roll_rad", &GC::mount_roll_rad, "Base frame from body, roll [rad].")
      .def_readwrite("mount_pitch_rad", &GC::mount_pitch_rad, "Pitch [rad].")
      .def_readwrite("mount_yaw_rad", &GC::mount_yaw_rad, "Yaw [rad].")
      .def_readwrite("min_azimuth_rad", &GC::min_azimuth_rad, "Azimuth limit [rad].")
      .def_readwrite("max_azimuth_rad", &GC::max_azimuth_rad, "Azimuth limit [rad] (span 2 pi: continuous).")
      .def_readwrite("min_elevation_rad", &GC::min_elevation_rad, "Elevation limit [rad].")
      .def_readwrite("max_elevation_rad", &GC::max_elevation_rad, "Elevation limit [rad].")
      .def_readwrite("max_rate_rad_s", &GC::max_rate_rad_s, "Slew rate limit [rad/s].")
      .def_readwrite("max_acceleration_rad_s2", &GC::max_acceleration_rad_s2, "Slew acceleration limit [rad/s^2].")
      .def_readwrite("servo_gain_1_s", &GC::servo_gain_1_s, "Servo proportional gain [1/s].")
      .def_readwrite("stow_azimuth_rad", &GC::stow_azimuth_rad, "[rad].")
      .def_readwrite("stow_elevation_rad", &GC::stow_elevation_rad, "[rad].")
      .def_readwrite("cage_azimuth_rad", &GC::cage_azimuth_rad, "[rad].")
      .def_readwrite("cage_elevation_rad", &GC::cage_elevation_rad, "[rad].")
      .def_readwrite("initial_mode", &GC::initial_mode, "GimbalMode at start.")
      .def_readwrite("initialise_s", &GC::initialise_s, "Initialising/Calibrating duration [s].")
      .def_readwrite("eo", &GC::eo, "CameraConfig of the EO camera.")
      .def_readwrite("ir", &GC::ir, "CameraConfig of the IR camera.")
      .def_readwrite("rangefinder", &GC::rangefinder, "A laser rangefinder is fitted.")
      .def_readwrite("rangefinder_min_m", &GC::rangefinder_min_m, "[m].")
      .def_readwrite("rangefinder_max_m", &GC::rangefinder_max_m, "[m].")
      .def_readwrite("max_image_range_m", &GC::max_image_range_m, "Longest LOS to the ground [m].")
      .def_readwrite("mask", &GC::mask, "List of MaskSector (a copy: assign a list).")
      .def("validate", &GC::validate, "Empty string when valid, else why not.");

  using PC = avsim::PayloadCommand;
  py::class_<PC> pc(m, "PayloadCommand", R"pbdoc(A payload command: every field that is set is
applied, all or none. Angles [rad], rates [rad/s]; NaN/None = not given.)pbdoc");
  with_kwargs(pc, {"station", "mode", "pointing", "azimuth_rad", "elevation_rad",
                   "azimuth_rate_rad_s", "elevation_rate_rad_s", "latitude_rad", "longitude_rad",
                   "altitude_m", "target_id", "image_output", "eo_hfov_rad", "ir_hfov_rad",
                   "laser_firing"});
  pc.def_readwrite("station", &PC::station, "Payload station addressed.")
      .def_readwrite("mode", &PC::mode, "GimbalMode or None.")
      .def_readwrite("pointing", &PC::pointing, "PointingMode or None.")
      .def_readwrite("azimuth_rad", &PC::azimuth_rad, "AngleRelative azimuth [rad].")
      .def_readwrite("elevation_rad", &PC::elevation_rad, "AngleRelative elevation (up +) [rad].")
      .def_readwrite("azimuth_rate_rad_s", &PC::azimuth_rate_rad_s, "Slew rate [rad/s].")
      .def_readwrite("elevation_rate_rad_s", &PC::elevation_rate_rad_s, "Slew rate [rad/s].")
      .def_readwrite("latitude_rad", &PC::latitude_rad, "Stare point [rad].")
      .def_readwrite("longitude_rad", &PC::longitude_rad, "Stare point [rad].")
      .def_readwrite("altitude_m", &PC::altitude_m, "Stare point WGS-84 [m]; NaN: the terrain.")
      .def_readwrite("target_id", &PC::target_id, "TargetSlaved: player or vehicle id.")
      .def_readwrite("image_output", &PC::image_output, "ImageOutput or None.")
      .def_readwrite("eo_hfov_rad", &PC::eo_hfov_rad, "EO horizontal FOV [rad].")
      .def_readwrite("ir_hfov_rad", &PC::ir_hfov_rad, "IR horizontal FOV [rad].")
      .def_readwrite("laser_firing", &PC::laser_firing, "Fire/stop the rangefinder, or None.");

  using GS = avsim::GimbalStatus;
  py::class_<GS>(m, "GimbalStatus", "State of a gimbal after a step (what #302 reports); SI.")
      .def_readonly("time_s", &GS::time_s, "[s].")
      .def_readonly("mode", &GS::mode, "GimbalMode.")
      .def_readonly("pointing", &GS::pointing, "PointingMode.")
      .def_readonly("image_output", &GS::image_output, "ImageOutput.")
      .def_readonly("azimuth_rad", &GS::azimuth_rad, "Actual azimuth [rad].")
      .def_readonly("elevation_rad", &GS::elevation_rad, "Actual elevation [rad].")
      .def_readonly("azimuth_rate_rad_s", &GS::azimuth_rate_rad_s, "Joint rate [rad/s].")
      .def_readonly("elevation_rate_rad_s", &GS::elevation_rate_rad_s, "Joint rate [rad/s].")
      .def_readonly("servo_azimuth_rate_rad_s", &GS::servo_azimuth_rate_rad_s, "Servo slew [rad/s].")
      .def_readonly("servo_elevation_rate_rad_s", &GS::servo_elevation_rate_rad_s, "Servo slew [rad/s].")
      .def_readonly("demanded_azimuth_rad", &GS::demanded_azimuth_rad, "[rad].")
      .def_readonly("demanded_elevation_rad", &GS::demanded_elevation_rad, "[rad].")
      .def_readonly("eo_hfov_rad", &GS::eo_hfov_rad, "[rad].")
      .def_readonly("eo_vfov_rad", &GS::eo_vfov_rad, "[rad].")
      .def_readonly("ir_hfov_rad", &GS::ir_hfov_rad, "[rad].")
      .def_readonly("ir_vfov_rad", &GS::ir_vfov_rad, "[rad].")
      .def_readonly("hfov_rad", &GS::hfov_rad, "Output image horizontal FOV [rad].")
      .def_readonly("vfov_rad", &GS::vfov_rad, "Output image vertical FOV [rad].")
      .def_readonly("los_ned", &GS::los_ned, "LOS unit vector, local NED.")
      .def_readonly("pointing_error_rad", &GS::pointing_error_rad, "Demanded vs actual LOS [rad].")
      .def_readonly("outside_field_of_regard", &GS::outside_field_of_regard, "Demand beyond the limits.")
      .def_readonly("obstructed", &GS::obstructed, "LOS in a mask sector.")
      .def_readonly("image_valid", &GS::image_valid, "The image centre is valid.")
      .def_readonly("image_latitude_rad", &GS::image_latitude_rad, "[rad].")
      .def_readonly("image_longitude_rad", &GS::image_longitude_rad, "[rad].")
      .def_readonly("image_altitude_m", &GS::image_altitude_m, "WGS-84 [m].")
      .def_readonly("slant_range_m", &GS::slant_range_m, "Mount to image centre [m].")
      .def_readonly("laser_firing", &GS::laser_firing, "Rangefinder firing.")
      .def_readonly("range_valid", &GS::range_valid, "Rangefinder range valid.")
      .def_readonly("laser_range_m", &GS::laser_range_m, "Rangefinder range [m] (0: none).")
      .def_readonly("target_lost", &GS::target_lost, "The tracked target no longer exists.")
      .def_readonly("accepted_commands", &GS::accepted_commands, "Commands applied.")
      .def_readonly("refused_commands", &GS::refused_commands, "Commands refused.")
      .def_readonly("last_refusal", &GS::last_refusal, "PayloadCommandResult of the last refusal.")
      .def_readonly("last_refusal_text", &GS::last_refusal_text, "Why it was refused.");

  using RP = avsim::RoutePoint;
  py::class_<RP> rp(m, "RoutePoint", "A point of a player's route (rad, m WGS-84).");
  with_kwargs(rp, {"latitude_rad", "longitude_rad", "altitude_m"});
  rp.def_readwrite("latitude_rad", &RP::latitude_rad, "[rad].")
      .def_readwrite("longitude_rad", &RP::longitude_rad, "[rad].")
      .def_readwrite("altitude_m", &RP::altitude_m, "[m].");

  using PS = avsim::PlayerSetup;
  py::class_<PS> ps(m, "PlayerSetup", "Definition of another player (see avsim/players.hpp).");
  with_kwargs(ps, {"id", "identity", "side", "kind", "route", "speed_m_s", "start_s", "loop", "height_agl_m"});
  ps.def_readwrite("id", &PS::id, "Unique id.")
      .def_readwrite("identity", &PS::identity, "Free text, e.g. 'truck'.")
      .def_readwrite("side", &PS::side, "Side.")
      .def_readwrite("kind", &PS::kind, "PlayerKind.")
      .def_readwrite("route", &PS::route, "List of RoutePoint (a copy: assign a list).")
      .def_readwrite("speed_m_s", &PS::speed_m_s, "[m/s].")
      .def_readwrite("start_s", &PS::start_s, "Waits at the first point until then [s].")
      .def_readwrite("loop", &PS::loop, "Start again after the last point.")
      .def_readwrite("height_agl_m", &PS::height_agl_m, "Ground players: above the terrain [m].")
      .def("validate", &PS::validate, "Empty string when valid, else why not.");

  using PL = avsim::PlayerState;
  py::class_<PL>(m, "PlayerState", "Where a player is (truth, SI).")
      .def_readonly("time_s", &PL::time_s, "[s].")
      .def_readonly("latitude_rad", &PL::latitude_rad, "[rad].")
      .def_readonly("longitude_rad", &PL::longitude_rad, "[rad].")
      .def_readonly("altitude_m", &PL::altitude_m, "WGS-84 [m].")
      .def_readonly("heading_rad", &PL::heading_rad, "Direction of motion [rad].")
      .def_readonly("speed_m_s", &PL::speed_m_s, "[m/s].")
      .def_readonly("velocity_ned_m_s", &PL::velocity_ned_m_s, "[m/s].")
      .def_readonly("leg", &PL::leg, "Route point it drives from.")
      .def_readonly("finished", &PL::finished, "Reached the last point.");
}
