/// @file
/// Command-line manners shared by the applications: the --version line and the log level
/// (--log-level, else the environment variable SPDLOG_LEVEL, else warn), with every log line on
/// standard error so that standard output keeps only status lines and data.
#pragma once

#include <string>

namespace avsim_apps {

/// @param program the executable's name, e.g. "avsim-vsm".
/// @return "<program> <version>" (the project version, e.g. "avsim-vsm 0.1.0").
std::string version_line(const std::string& program);

/// Sets the level of libavsim's and libvsm's logs and sends them to standard error.
/// @param level "trace", "debug", "info", "warn", "error", "critical" or "off"; empty: the
///        environment variable SPDLOG_LEVEL (same names, case-insensitive), else "warn".
/// @throws std::invalid_argument naming the value and where it came from when it is not a level.
void setup_logging(const std::string& level);

}  // namespace avsim_apps
