#pragma once
/// @file
/// Loading plugins: dlopen, the entry point, the ABI check, registration. Every failure is a
/// ConfigError naming the file and the cause. A loaded plugin stays loaded for the process's
/// life: the factories it registered live in it.

#include <string>
#include <vector>

#include "framework/plugin.hpp"

namespace ctrlbench {

/// Loads one plugin into `registries`; its entries' origin is `path`.
void load_plugin(const std::string& path, Registries& registries);

/// Every `*.so` in the colon-separated directories of `path_list` (CTRLBENCH_PLUGIN_PATH),
/// sorted within each directory. A directory that does not exist is an error.
std::vector<std::string> plugins_on_path(const std::string& path_list);

}  // namespace ctrlbench
