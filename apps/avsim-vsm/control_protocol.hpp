// avsim-vsm's control protocol: one command per line in, one reply line out (docs/avsim-vsm.md,
// "Control channel"). This file only parses a line into a ControlCommand; control_session.cpp
// carries it out on the running simulation, control_channel.cpp moves the lines over a socket
// or the console.
//
// Example:
//   const avsim_vsm_app::ControlCommand c = avsim_vsm_app::parse_control_line("step 10");
//   // c.verb == ControlVerb::Step, c.frames == 10
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace avsim_vsm_app {

/// A line that is not a valid command; what() says why ("step: 'x' is not a frame count").
class ControlError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// What a command does.
enum class ControlVerb {
  Help,        ///< help: the command list
  Status,      ///< status: one JSON object (time, frames, pause, speed, wind, recording, vehicles)
  Pause,       ///< pause: no vehicle moves; the VSM keeps answering (time stamps frozen)
  Resume,      ///< resume: pacing restarts from the present simulated time
  Step,        ///< step N: pause (if running), then exactly N world frames
  Speed,       ///< speed X: simulated seconds per wall-clock second (> 0)
  Fail,        ///< fail VEHICLE KIND [ENGINE]: inject a failure now
  Clear,       ///< clear VEHICLE KIND: end failures of that (recoverable) kind now
  Wind,        ///< wind FROM_DEG SPEED_M_S: the steady wind of every vehicle
  Move,        ///< move VEHICLE LAT_DEG LON_DEG ALT_M [HEADING_DEG]: restart it there
  Add,         ///< add VEHICLE AIRCRAFT LAT_DEG LON_DEG ALT_M SPEED_M_S HEADING_DEG, or add {JSON}
  Remove,      ///< remove VEHICLE
  Record,      ///< record FILE.pcap: start recording every datagram (replaces a running one)
  RecordStop,  ///< record stop
  FlightGear,  ///< flightgear HOST:PORT [VEHICLE]: send a vehicle to FlightGear from now on
  Stop,        ///< stop: end avsim-vsm as a signal would
  Close,       ///< close (or bye): end this connection only
};

/// @return the command word of a verb ("record stop" for RecordStop).
const char* to_string(ControlVerb v);

/// One parsed command; the fields its verb does not use keep their defaults.
struct ControlCommand {
  ControlVerb verb{ControlVerb::Help};
  std::string vehicle;                ///< scenario vehicle id (fail/clear/move/add/remove)
  std::string text;                   ///< failure kind, aircraft name, JSON entry, file, or address
  std::uint64_t frames{0};            ///< step: 1 .. kMaxStepFrames
  double value{0.0};                  ///< speed factor [-]; wind direction from [deg]
  double wind_speed_m_s{0.0};         ///< wind: [0, 100]
  double latitude_deg{0.0};           ///< move/add: [-90, 90]
  double longitude_deg{0.0};          ///< move/add: [-180, 180]
  double altitude_m{0.0};             ///< move/add: MSL [-500, 30000]
  double speed_m_s{0.0};              ///< add: true airspeed (0, 400]
  std::optional<double> heading_deg;  ///< move (optional)/add: true heading
  int engine{-1};                     ///< fail: -1 all engines, or an engine index
};

/// Largest `step N` (about 33 min at the default 0.02 s step; a larger N is a typo).
inline constexpr std::uint64_t kMaxStepFrames = 100000;

/// Parses one line (white space separated words; a line may end in CR).
/// @param line the text, without the newline.
/// @return the command, or nullopt for a blank line or a comment ('#' first).
/// @throws ControlError naming the command and the bad word.
std::optional<ControlCommand> parse_control_line(std::string_view line);

/// @return the help text: one line per command, each "word arguments: what it does".
std::string control_help();

}  // namespace avsim_vsm_app
