/// @file
/// EO/IR payloads: a two-axis gimbal (azimuth, elevation) carrying an EO and an IR camera with
/// zoom and a laser rangefinder, mounted on the airframe at a payload station.
///
/// Frames. The gimbal base frame is the body frame (x forward, y right, z down) turned by the
/// mount orientation (GimbalConfig::mount_roll/pitch/yaw_rad, Z-Y-X Euler angles from body to
/// base). The line of sight (LOS) at azimuth az and elevation el is, in the base frame,
/// (cos el cos az, cos el sin az, -sin el): azimuth positive to the right, elevation positive up
/// (a belly camera looking straight down has el = -90 deg). Angles in commands and in the status
/// are these gimbal angles ("relative to the air vehicle", as STANAG #200/#302 report them).
///
/// Operating modes (GimbalMode, the STANAG 4586 #201 System Operating Mode): Stowed drives to
/// the stow angles and images nothing; Off holds still; Caged holds the cage angles (fixed to the
/// airframe) with the cameras on; Initialising and Calibrating last initialise_s, then Standby;
/// Standby holds the angles, cameras on; Active points by the pointing mode. An image (and a
/// valid image centre) exists in Caged, Standby and Active only.
///
/// Pointing modes (PointingMode, #201 Set EO/IR Pointing Mode), applied in Active:
///  - AngleRelative: hold the commanded gimbal angles;
///  - SlewRelative: move the commanded angles at the commanded rates (relative to the vehicle);
///  - SlewInertial: a stabilised LOS: the LOS direction in the local level frame (azimuth from
///    true north, elevation above the horizon) moves at the commanded rates and is held while
///    the vehicle manoeuvres;
///  - LatLonSlaved: stare at a point (latitude, longitude, altitude; NaN altitude: the terrain
///    there), held while the vehicle manoeuvres;
///  - TargetSlaved: follow a player (avsim/players.hpp) or another vehicle by id, through the
///    TargetSource given to step().
///
/// Servo: each axis follows its demanded angle with a proportional loop plus the demand's own
/// rate (feed-forward), limited to max_rate_rad_s and max_acceleration_rad_s2, and braking so as
/// to stop at the demand with that acceleration. An axis with limits stops at them.
/// Stabilisation: in SlewInertial, LatLonSlaved and TargetSlaved the gimbal first holds the last
/// LOS fixed in the local level frame while the airframe turns under it (as a gyro-stabilised
/// turret does), the servo limits applying to the slew on top of that (its rate and
/// acceleration relative to space); the stabilising joint motion is bounded only by the joint
/// limits and 4 x max_rate_rad_s. Near the nadir an azimuth/elevation gimbal cannot follow a
/// LOS that passes through it (the keyhole: the azimuth would have to turn 180 deg at once);
/// the pointing error then shows it.
///
/// Limits and obstruction: a demand outside the field of regard (azimuth/elevation limits) drives
/// the gimbal to the nearest limit and sets GimbalStatus::outside_field_of_regard; a LOS inside
/// one of the mask sectors (the airframe in the way) sets `obstructed`. In either case the image
/// position is not valid. pointing_error_rad always reports the angle between the demanded LOS
/// and the actual one (also when the demand cannot be reached).
///
/// Image centre: the LOS from the mount position intersected with the terrain (avsim::Terrain:
/// flat or an elevation file; no terrain: flat at 0 m WGS-84) within max_image_range_m; the
/// laser rangefinder, when firing, reports the slant range to it (up to its maximum range).
///
/// Bad commands are refused as a whole (nothing changes) and counted: PayloadCommandResult says
/// why and GimbalStatus::refused_commands counts them.
///
/// Example:
/// @code
///   avsim::GimbalConfig cfg;          // station 1, belly turret, EO + IR
///   avsim::Gimbal g(cfg);
///   avsim::PayloadCommand c;
///   c.station = 1;
///   c.mode = avsim::GimbalMode::Active;
///   c.pointing = avsim::PointingMode::LatLonSlaved;
///   c.latitude_rad = lat_rad; c.longitude_rad = lon_rad;   // altitude NaN: on the terrain
///   auto r = g.command(c, nullptr);                        // Accepted
///   g.step(0.02, vehicle.truth(), terrain.get(), nullptr);
///   if (g.status().image_valid) use(g.status().image_latitude_rad);
/// @endcode
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "avsim/terrain.hpp"
#include "fdm/model.hpp"

namespace avsim {

/// Gimbal operating mode (STANAG 4586 #201 System Operating Mode order).
enum class GimbalMode { Stowed, Off, Caged, Initialising, Standby, Active, Calibrating };
/// @return the enumerator name, e.g. "Active".
const char* to_string(GimbalMode m);

/// How the LOS is pointed in Active (#201 Set EO/IR Pointing Mode order, NoValue = 0).
enum class PointingMode {
  NoValue,        ///< keep the present angles
  AngleRelative,  ///< gimbal angles relative to the vehicle
  SlewRelative,   ///< slew rates relative to the vehicle
  SlewInertial,   ///< slew rates relative to the local level frame (stabilised)
  LatLonSlaved,   ///< stare at a point
  TargetSlaved,   ///< track a player
};
/// @return the enumerator name, e.g. "LatLonSlaved".
const char* to_string(PointingMode m);

/// Which camera's image is output (#201 Image Output order).
enum class ImageOutput { None, Eo, Ir, Both };
/// @return the enumerator name.
const char* to_string(ImageOutput o);

/// One camera. Slots:
/// | name            | type   | unit | default | valid                                  |
/// |-----------------|--------|------|---------|----------------------------------------|
/// | present         | bool   | -    | true    | false: no such camera                  |
/// | min_hfov_rad    | double | rad  | 1 deg   | (0, max_hfov_rad]: narrowest (full zoom in) |
/// | max_hfov_rad    | double | rad  | 30 deg  | [min, 170 deg]: widest                  |
/// | aspect          | double | -    | 0.75    | (0, 2]: vertical / horizontal FOV       |
/// | zoom_time_s     | double | s    | 3       | (0, 60]: time from widest to narrowest  |
/// | width_px, height_px | int | px  | 1280, 720 | [1, 65535]: image size (#301)        |
struct CameraConfig {
  bool present{true};
  double min_hfov_rad{1.0 * 3.14159265358979323846 / 180.0};
  double max_hfov_rad{30.0 * 3.14159265358979323846 / 180.0};
  double aspect{0.75};
  double zoom_time_s{3.0};
  int width_px{1280};
  int height_px{720};
};

/// A sector of gimbal angles where the airframe blocks the view. Angles [rad], base frame.
struct MaskSector {
  double min_azimuth_rad{0.0};
  double max_azimuth_rad{0.0};    ///< may be below min (a sector through +-180 deg)
  double min_elevation_rad{0.0};
  double max_elevation_rad{0.0};
};

/// Gimbal definition (vehicle data file "payloads" entries, see load_payload_configs()). Slots:
/// | name                    | type        | unit  | default   | valid                                  |
/// |-------------------------|-------------|-------|-----------|----------------------------------------|
/// | station                 | int         | -     | 1         | 1..32 (STANAG station number), unique per vehicle |
/// | name                    | string      | -     | "EO/IR"   | #301 EO/IR Type (at most 14 characters on the wire) |
/// | mount_body_m            | Vector3d    | m     | 0         | position from the CG, body axes, each within 100 m |
/// | mount_roll/pitch/yaw_rad| double      | rad   | 0         | [-pi, pi]: base frame from body (Z-Y-X) |
/// | min_azimuth_rad         | double      | rad   | -pi       | max - min >= 2 pi: continuous azimuth   |
/// | max_azimuth_rad         | double      | rad   | pi        | > min                                  |
/// | min_elevation_rad       | double      | rad   | -90 deg   | [-pi/2, max)                           |
/// | max_elevation_rad       | double      | rad   | 10 deg    | (min, pi/2]                            |
/// | max_rate_rad_s          | double      | rad/s | 60 deg/s  | (0, 20]                                |
/// | max_acceleration_rad_s2 | double      | rad/s2| 120 deg/s2| (0, 200]                               |
/// | servo_gain_1_s          | double      | 1/s   | 8         | (0, 100]: proportional gain of each axis |
/// | stow_azimuth_rad, stow_elevation_rad | double | rad | 0, 0 | inside the limits                  |
/// | cage_azimuth_rad, cage_elevation_rad | double | rad | 0, -45 deg | inside the limits            |
/// | initial_mode            | GimbalMode  | -     | Standby   | any                                    |
/// | initialise_s            | double      | s     | 2         | [0, 60]: Initialising/Calibrating duration |
/// | eo, ir                  | CameraConfig| -     | see there | at least one present                   |
/// | rangefinder             | bool        | -     | true      | a laser rangefinder is fitted          |
/// | rangefinder_min_m, rangefinder_max_m | double | m | 20, 10000 | 0 <= min < max <= 100 km         |
/// | max_image_range_m       | double      | m     | 30000     | (0, 200 km]: LOS longer than this hits nothing |
/// | mask                    | MaskSector[]| rad   | none      | elevation min <= max, all finite        |
struct GimbalConfig {
  int station{1};
  std::string name{"EO/IR"};
  Eigen::Vector3d mount_body_m{Eigen::Vector3d::Zero()};
  double mount_roll_rad{0.0};
  double mount_pitch_rad{0.0};
  double mount_yaw_rad{0.0};
  double min_azimuth_rad{-3.14159265358979323846};
  double max_azimuth_rad{3.14159265358979323846};
  double min_elevation_rad{-90.0 * 3.14159265358979323846 / 180.0};
  double max_elevation_rad{10.0 * 3.14159265358979323846 / 180.0};
  double max_rate_rad_s{60.0 * 3.14159265358979323846 / 180.0};
  double max_acceleration_rad_s2{120.0 * 3.14159265358979323846 / 180.0};
  double servo_gain_1_s{8.0};
  double stow_azimuth_rad{0.0};
  double stow_elevation_rad{0.0};
  double cage_azimuth_rad{0.0};
  double cage_elevation_rad{-45.0 * 3.14159265358979323846 / 180.0};
  GimbalMode initial_mode{GimbalMode::Standby};
  double initialise_s{2.0};
  CameraConfig eo{};
  CameraConfig ir{true, 2.0 * 3.14159265358979323846 / 180.0, 24.0 * 3.14159265358979323846 / 180.0,
                  0.8, 3.0, 640, 512};
  bool rangefinder{true};
  double rangefinder_min_m{20.0};
  double rangefinder_max_m{10000.0};
  double max_image_range_m{30000.0};
  std::vector<MaskSector> mask;

  /// @return empty when valid, else a message naming the station, the slot and its value.
  [[nodiscard]] std::string validate() const;
  /// @return whether the azimuth turns without limits.
  [[nodiscard]] bool continuous_azimuth() const;
};

/// Truth of something a payload can track.
struct TargetPosition {
  double latitude_rad{0.0};   ///< [rad]
  double longitude_rad{0.0};  ///< [rad]
  double altitude_m{0.0};     ///< WGS-84 [m]
};

/// Looks targets up by id (a World implements it over its players and vehicles).
class TargetSource {
 public:
  virtual ~TargetSource() = default;
  /// @return the target's present position, or nullopt when there is no such id.
  [[nodiscard]] virtual std::optional<TargetPosition> find_target(std::string_view id) const = 0;
  /// The target nearest to a ground point (e.g. to designate one from a stare point, as the
  /// STANAG #200 steering command has no target id). Default: none.
  /// @param exclude an id not to return (the vehicle asking).
  /// @param max_distance_m farthest horizontal distance accepted [m].
  /// @return its id, or nullopt when none is within max_distance_m.
  [[nodiscard]] virtual std::optional<std::string> nearest_target(double latitude_rad,
                                                                  double longitude_rad,
                                                                  std::string_view exclude,
                                                                  double max_distance_m) const {
    (void)latitude_rad, (void)longitude_rad, (void)exclude, (void)max_distance_m;
    return std::nullopt;
  }
};

/// A payload command: every slot that is set is applied, all or none (see Gimbal::command()).
/// Slots:
/// | name                 | type                 | unit  | default | meaning                         |
/// |----------------------|----------------------|-------|---------|---------------------------------|
/// | station              | int                  | -     | 1       | payload station addressed       |
/// | mode                 | optional<GimbalMode> | -     | none    | operating mode                  |
/// | pointing             | optional<PointingMode> | -   | none    | pointing mode, with the slots below |
/// | azimuth_rad, elevation_rad | double         | rad   | NaN     | AngleRelative (and the start of SlewRelative when given) |
/// | azimuth_rate_rad_s, elevation_rate_rad_s | double | rad/s | 0 | SlewRelative / SlewInertial   |
/// | latitude_rad, longitude_rad | double        | rad   | NaN     | LatLonSlaved: the stare point   |
/// | altitude_m           | double               | m     | NaN     | LatLonSlaved: WGS-84; NaN: the terrain's elevation there |
/// | target_id            | string               | -     | ""      | TargetSlaved: player or vehicle id |
/// | image_output         | optional<ImageOutput>| -     | none    | camera output                   |
/// | eo_hfov_rad, ir_hfov_rad | double           | rad   | NaN     | commanded horizontal FOV (zoom) |
/// | laser_firing         | optional<bool>       | -     | none    | fire / stop the rangefinder     |
struct PayloadCommand {
  int station{1};
  std::optional<GimbalMode> mode;
  std::optional<PointingMode> pointing;
  double azimuth_rad{std::numeric_limits<double>::quiet_NaN()};
  double elevation_rad{std::numeric_limits<double>::quiet_NaN()};
  double azimuth_rate_rad_s{0.0};
  double elevation_rate_rad_s{0.0};
  double latitude_rad{std::numeric_limits<double>::quiet_NaN()};
  double longitude_rad{std::numeric_limits<double>::quiet_NaN()};
  double altitude_m{std::numeric_limits<double>::quiet_NaN()};
  std::string target_id;
  std::optional<ImageOutput> image_output;
  double eo_hfov_rad{std::numeric_limits<double>::quiet_NaN()};
  double ir_hfov_rad{std::numeric_limits<double>::quiet_NaN()};
  std::optional<bool> laser_firing;
};

/// Outcome of a payload command.
enum class PayloadCommandResult {
  Accepted,
  NoSuchStation,          ///< no payload at that station
  OutsideFieldOfRegard,   ///< AngleRelative angles outside the azimuth/elevation limits
  UnknownTarget,          ///< TargetSlaved id that no player or vehicle has
  InvalidValue,           ///< a slot missing, not finite or out of range (e.g. FOV outside the zoom range)
  NotAvailable,           ///< a camera or rangefinder that is not fitted
};
/// @return the enumerator name, e.g. "OutsideFieldOfRegard".
const char* to_string(PayloadCommandResult r);

/// State of a gimbal after a step (what STANAG #302 reports).
struct GimbalStatus {
  double time_s{0.0};                 ///< gimbal clock [s]
  GimbalMode mode{GimbalMode::Standby};
  PointingMode pointing{PointingMode::NoValue};
  ImageOutput image_output{ImageOutput::Eo};
  double azimuth_rad{0.0};            ///< actual gimbal azimuth [rad]
  double elevation_rad{0.0};          ///< actual gimbal elevation [rad]
  double azimuth_rate_rad_s{0.0};     ///< joint rate (stabilisation included) [rad/s]
  double elevation_rate_rad_s{0.0};   ///< joint rate [rad/s]
  double servo_azimuth_rate_rad_s{0.0};   ///< the servo's slew, limited by max_rate/max_acceleration [rad/s]
  double servo_elevation_rate_rad_s{0.0}; ///< [rad/s]
  double demanded_azimuth_rad{0.0};   ///< demand of the pointing mode (before the limits) [rad]
  double demanded_elevation_rad{0.0}; ///< [rad]
  double eo_hfov_rad{0.0}, eo_vfov_rad{0.0};  ///< actual EO FOV [rad]
  double ir_hfov_rad{0.0}, ir_vfov_rad{0.0};  ///< actual IR FOV [rad]
  double hfov_rad{0.0}, vfov_rad{0.0};        ///< FOV of the output image (EO when Both) [rad]
  Eigen::Vector3d los_ned{1.0, 0.0, 0.0};     ///< actual LOS, unit vector, local NED
  double pointing_error_rad{0.0};     ///< angle between the demanded and the actual LOS [rad]
  bool outside_field_of_regard{false};  ///< the demand is beyond the gimbal limits
  bool obstructed{false};             ///< the LOS is in a mask sector
  bool image_valid{false};            ///< the image centre below is valid
  double image_latitude_rad{0.0};     ///< image centre (LOS on the terrain) [rad]
  double image_longitude_rad{0.0};    ///< [rad]
  double image_altitude_m{0.0};       ///< WGS-84 [m]
  double slant_range_m{0.0};          ///< mount to image centre [m] (0 when no ground hit)
  bool laser_firing{false};
  bool range_valid{false};            ///< laser firing and the hit within its range
  double laser_range_m{0.0};          ///< rangefinder's range [m] (0 when not valid)
  bool target_lost{false};            ///< TargetSlaved and the target no longer exists
  std::uint32_t accepted_commands{0};
  std::uint32_t refused_commands{0};
  PayloadCommandResult last_refusal{PayloadCommandResult::Accepted};
  std::string last_refusal_text;      ///< why the last refused command was refused
};

/// One gimbal (see the file comment). Copyable.
class Gimbal {
 public:
  /// @throws avsim::Error when `config` is invalid (the message of GimbalConfig::validate()).
  explicit Gimbal(const GimbalConfig& config);

  /// Applies a command (all its set slots, or nothing). The station is not checked here (see
  /// PayloadSet::command()). Refusals are counted in the status.
  /// @param targets used to check a TargetSlaved id (null: every id is unknown).
  /// @return Accepted, or why it was refused.
  [[nodiscard]] PayloadCommandResult command(const PayloadCommand& command,
                                             const TargetSource* targets);

  /// Advances by `dt_s` (> 0, else nothing happens) on the vehicle's state. Never throws.
  /// @param vehicle the vehicle's truth (position, attitude).
  /// @param terrain ground elevation (null: flat at 0 m).
  /// @param targets resolves TargetSlaved ids (null: the target is lost).
  void step(double dt_s, const fdm::ModelState& vehicle, const Terrain* terrain,
            const TargetSource* targets);

  /// @return the definition.
  [[nodiscard]] const GimbalConfig& config() const { return config_; }
  /// @return the state after the last step.
  [[nodiscard]] const GimbalStatus& status() const { return status_; }
  /// @return the present target id (TargetSlaved).
  [[nodiscard]] const std::string& target_id() const { return target_id_; }

 private:
  PayloadCommandResult refuse(PayloadCommandResult r, std::string why);
  bool in_field_of_regard(double azimuth_rad, double elevation_rad) const;
  void axis(double demand_rad, double demand_rate_rad_s, double dt_s, bool azimuth);

  GimbalConfig config_;
  GimbalStatus status_;
  double eo_hfov_cmd_rad_{0.0}, ir_hfov_cmd_rad_{0.0};
  double az_cmd_rad_{0.0}, el_cmd_rad_{0.0};          // AngleRelative / SlewRelative demand
  double az_rate_cmd_rad_s_{0.0}, el_rate_cmd_rad_s_{0.0};
  double ned_az_rad_{0.0}, ned_el_rad_{0.0};          // SlewInertial LOS
  bool inertial_init_{false};
  double stare_lat_rad_{0.0}, stare_lon_rad_{0.0}, stare_alt_m_{0.0};
  std::string target_id_;
  double mode_timer_s_{0.0};
  Eigen::Vector3d prev_demand_los_ned_{1.0, 0.0, 0.0};  // last demand, local level frame
  bool have_prev_demand_{false};
  Eigen::Vector3d prev_los_ned_{1.0, 0.0, 0.0};  // last actual LOS (stabilisation)
  bool have_prev_los_{false};
  double servo_az_rate_rad_s_{0.0}, servo_el_rate_rad_s_{0.0};
};

/// The payloads of one vehicle, by station. Thread-compatible.
class PayloadSet {
 public:
  PayloadSet() = default;
  /// @throws avsim::Error when a config is invalid or two share a station.
  explicit PayloadSet(const std::vector<GimbalConfig>& configs);

  /// Routes a command to its station's gimbal. A station without a payload is refused
  /// (NoSuchStation) and counted in refused_commands().
  [[nodiscard]] PayloadCommandResult command(const PayloadCommand& command,
                                             const TargetSource* targets);
  /// Steps every gimbal (see Gimbal::step()). Never throws.
  void step(double dt_s, const fdm::ModelState& vehicle, const Terrain* terrain,
            const TargetSource* targets);
  /// @return the gimbal at `station`, or nullptr.
  [[nodiscard]] const Gimbal* find(int station) const;
  /// @return the gimbals, in configuration order.
  [[nodiscard]] const std::vector<Gimbal>& gimbals() const { return gimbals_; }
  /// Counts a refusal decided outside the gimbals (e.g. the payload has failed).
  /// @return `result`.
  PayloadCommandResult refuse(PayloadCommandResult result, std::string why);
  /// @return the number of commands refused here (a station without a payload, refuse()); the
  ///         gimbals count their own refusals in their status.
  [[nodiscard]] std::uint32_t refused_commands() const { return refused_; }
  /// @return why the last command refused here was refused.
  [[nodiscard]] const std::string& last_refusal_text() const { return last_refusal_text_; }

 private:
  std::vector<Gimbal> gimbals_;
  std::uint32_t refused_{0};
  std::string last_refusal_text_;
};

}  // namespace avsim
