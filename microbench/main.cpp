// ctrlbench_microbench: Google Benchmark over every registered controller, plugins included.
//   ctrlbench_microbench [--plugin PATH]... [Google Benchmark flags, e.g.
//                        --benchmark_out=FILE --benchmark_out_format=json]
// Its JSON is plain Google Benchmark JSON: compare.py of libbenchmark-tools reads it.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "bench/builtins.hpp"
#include "plugins/loader.hpp"

namespace ctrlbench {
void register_controller_benchmarks(const Registries& reg);
}

namespace {

constexpr const char* kUsage =
    "ctrlbench_microbench: Google Benchmark over every registered controller, plugins included.\n"
    "  ctrlbench_microbench [--plugin PATH]... [Google Benchmark flags]\n"
    "  --plugin PATH   load a plugin (.so) first: its controllers get BM_ControllerStep and\n"
    "                  BM_ClosedLoop benchmarks like the built-ins (repeatable; the directories\n"
    "                  in CTRLBENCH_PLUGIN_PATH are loaded too)\n"
    "  e.g. --benchmark_filter=BM_ClosedLoop --benchmark_repetitions=5\n"
    "       --benchmark_out=FILE --benchmark_out_format=json (compare.py reads it)\n"
    "Google Benchmark's own flags:\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace ctrlbench;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") std::cout << kUsage << std::flush;  // then Google Benchmark's
  }
  Registries reg = builtin_registries();
  std::vector<char*> rest{argv[0]};  // what is left for Google Benchmark
  try {
    if (const char* dirs = std::getenv("CTRLBENCH_PLUGIN_PATH")) {
      for (const auto& path : plugins_on_path(dirs)) load_plugin(path, reg);
    }
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--plugin" && i + 1 < argc) {
        load_plugin(argv[++i], reg);
      } else if (a.rfind("--plugin=", 0) == 0) {
        load_plugin(a.substr(9), reg);
      } else {
        rest.push_back(argv[i]);
      }
    }
  } catch (const ConfigError& e) {
    std::cerr << "ctrlbench_microbench: " << e.what() << "\n";
    return 2;
  }
  register_controller_benchmarks(reg);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
