#include "plugins/loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/exception_text.hpp"
#include "plugins/elf_check.hpp"

namespace ctrlbench {

void load_plugin(const std::string& path, Registries& registries) {
  if (!std::filesystem::exists(path)) throw ConfigError("plugin " + path + ": no such file");
  check_elf_file(path);  // a truncated file would be a SIGBUS inside dlopen
  // dlopen searches the library path for a name without a slash: "x.so" would load whatever
  // libx.so the search finds, not the file checked here. A slash makes it this file.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw ConfigError("plugin " + path + ": not a loadable shared library (" + (why ? why : "dlopen failed") + ")");
  }
  using AbiFn = int (*)();
  using RegisterFn = void (*)(Registrar&);
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "ctrlbench_plugin_abi_version"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "ctrlbench_plugin_register"));
  if (!abi || !reg) {
    dlclose(handle);
    throw ConfigError("plugin " + path +
                      ": not a ctrlbench plugin (no entry point ctrlbench_plugin_register / "
                      "ctrlbench_plugin_abi_version; declare it with CTRLBENCH_PLUGIN)");
  }
  int version = 0;
  try {
    version = abi();
  } catch (...) {
    throw ConfigError("plugin " + path + ": ctrlbench_plugin_abi_version threw: " + current_exception_text());
  }
  if (version != kPluginAbiVersion) {
    dlclose(handle);
    throw ConfigError("plugin " + path + ": built for plugin ABI version " + std::to_string(version) +
                      ", this ctrlbench has version " + std::to_string(kPluginAbiVersion) +
                      "; rebuild it against this ctrlbench");
  }
  // Absent from a plugin built against headers from before the record: unknown, not unoptimised.
  using OptimizedFn = int (*)();
  auto optimized_fn = reinterpret_cast<OptimizedFn>(dlsym(handle, "ctrlbench_plugin_optimized"));
  std::optional<bool> optimized;
  try {
    if (optimized_fn) optimized = optimized_fn() != 0;
  } catch (...) {
    throw ConfigError("plugin " + path + ": ctrlbench_plugin_optimized threw: " + current_exception_text());
  }
  Registrar registrar(registries, path, optimized);
  try {
    reg(registrar);
  } catch (...) {  // a plugin may throw anything, an int or a type of its own
    throw ConfigError("plugin " + path + ": registration failed: " + current_exception_text());
  }
}

std::vector<std::string> plugins_on_path(const std::string& path_list) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= path_list.size()) {
    const std::size_t end = std::min(path_list.find(':', begin), path_list.size());
    const std::string dir = path_list.substr(begin, end - begin);
    begin = end + 1;
    if (dir.empty()) continue;
    if (!std::filesystem::is_directory(dir)) {
      throw ConfigError("CTRLBENCH_PLUGIN_PATH: " + dir + " is not a directory");
    }
    std::vector<std::string> here;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ".so") here.push_back(e.path().string());
    }
    std::sort(here.begin(), here.end());
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

}  // namespace ctrlbench
