// --version and --log-level / SPDLOG_LEVEL for the applications (app_cli.hpp).
#include "app_cli.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include "vsm/log.hpp"
#include "vsm/version.hpp"

namespace avsim_apps {

std::string version_line(const std::string& program) { return program + " " + VSM_VERSION_STRING; }

void setup_logging(const std::string& level) {
  std::string text = level;
  std::string origin = "--log-level";
  if (text.empty()) {
    const char* env = std::getenv("SPDLOG_LEVEL");
    if (env && *env) {
      text = env;
      origin = "SPDLOG_LEVEL";
    } else {
      text = "warn";
    }
  }
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (text == "warning") text = "warn";
  if (text == "err") text = "error";
  spdlog::level::level_enum l;
  vsm::LogLevel v;
  if (text == "trace") { l = spdlog::level::trace; v = vsm::LogLevel::Debug; }
  else if (text == "debug") { l = spdlog::level::debug; v = vsm::LogLevel::Debug; }
  else if (text == "info") { l = spdlog::level::info; v = vsm::LogLevel::Info; }
  else if (text == "warn") { l = spdlog::level::warn; v = vsm::LogLevel::Warning; }
  else if (text == "error") { l = spdlog::level::err; v = vsm::LogLevel::Error; }
  else if (text == "critical") { l = spdlog::level::critical; v = vsm::LogLevel::Error; }
  else if (text == "off") { l = spdlog::level::off; v = vsm::LogLevel::Off; }
  else {
    throw std::invalid_argument(origin + "=" + text +
                                ": not a log level (trace, debug, info, warn, error, critical, off)");
  }
  // libavsim logs through spdlog's default logger (stdout by default): move it to stderr.
  auto logger = std::make_shared<spdlog::logger>("avsim", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_level(l);
  spdlog::set_default_logger(logger);
  vsm::set_log_level(v);  // libvsm's own logger writes to stderr already
}

}  // namespace avsim_apps
