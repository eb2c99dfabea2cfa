/// @file
/// Scenario files: which vehicles fly (aircraft, vehicle configuration, initial position,
/// altitude, speed, heading), with which mission, loiter or Flight Director command, in which wind,
/// with which failure timeline and random failures. One JSON file, documented key by key in
/// data/scenarios/README.md; shipped examples live in data/scenarios/.
///
/// Loading resolves everything a World needs: aircraft are loaded from the data folder (each
/// aircraft once, shared by every vehicle that flies it), vehicle data files are read, degrees
/// are converted to radians. Every error names the file and the JSON path of the offending value
/// (e.g. `default.json: vehicles[0].failures[1].kind: unknown failure kind 'gps'`).
///
/// Example:
/// @code
///   avsim::Scenario s = avsim::load_scenario("data/scenarios/default.json");
///   avsim::World world = avsim::build_world(s);
///   world.run_batch(s.end_s);
/// @endcode
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "avsim/world.hpp"

namespace avsim {

/// A loaded scenario: world options and fully built vehicle setups.
struct Scenario {
  std::string name;                 ///< "name" of the file (default: the file stem)
  std::string description;          ///< "description", free text
  std::filesystem::path file;       ///< the scenario file (empty when parsed from text)
  std::filesystem::path data_dir;   ///< root of aircraft/ and vehicles/ used
  double end_s{600.0};              ///< default run length [s]
  WorldOptions world{};             ///< seed, clock step, wind
  std::vector<VehicleSetup> vehicles;  ///< one per vehicle ("count" expanded)
  std::vector<PlayerSetup> players;    ///< other players ("players", "count" expanded)
  std::shared_ptr<const Terrain> terrain;  ///< the "terrain" (null: none given), shared by all
};

/// Reads a scenario file.
/// @param file path of the .json file.
/// @param data_dir root of aircraft/ and vehicles/; empty: the file's "data_dir" key, resolved
///        against the file's folder (default "..": data/scenarios/x.json uses data/).
/// @return the scenario.
/// @throws avsim::Error naming the file and JSON path of the problem; fdm::Error from loading an
///         aircraft.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::filesystem::path& data_dir = {});

/// Parses scenario text.
/// @param text the JSON text (comments allowed).
/// @param source name used in error messages.
/// @param data_dir root of aircraft/ and vehicles/ (the text's "data_dir" key is not used).
/// @throws avsim::Error as load_scenario().
Scenario parse_scenario(std::string_view text, std::string_view source,
                        const std::filesystem::path& data_dir);

/// Builds a World with every vehicle of `scenario`.
/// @throws avsim::Error (vehicle setup errors name the vehicle); fdm errors of the vehicles.
World build_world(const Scenario& scenario);

}  // namespace avsim
