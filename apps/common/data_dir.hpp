/// @file
/// Where the applications find avsim's data (aircraft/, engine/, scenarios/ ...).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace avsim_apps {

/// The data folder of an application, in this order:
/// 1. the environment variable AVSIM_DATA_DIR when set and not empty (taken as it is);
/// 2. `<folder of the executable>/../share/avsim` (an installed copy: `cmake --install`);
/// 3. the source tree's data/, only for an executable that lives in the apps/ folder of the build
///    tree it was built in (a developer's build; an installed executable never reads the source
///    tree, even when installed into a prefix inside the build tree);
/// 4. `data` (relative to the working directory).
/// @return the folder (which the caller checks for what it needs).
inline std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("AVSIM_DATA_DIR"); env && *env) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "avsim";
    if (fs::is_directory(installed, ec)) return installed;
#if defined(AVSIM_APPS_BUILD_DIR) && defined(AVSIM_APPS_SOURCE_DATA_DIR)
    const std::string build = AVSIM_APPS_BUILD_DIR;
    const std::string exe_text = exe.string();
    if (exe_text.size() > build.size() && exe_text.compare(0, build.size(), build) == 0 &&
        exe_text[build.size()] == '/')
      return fs::path(AVSIM_APPS_SOURCE_DATA_DIR);
#endif
  }
  return fs::path("data");
}

}  // namespace avsim_apps
