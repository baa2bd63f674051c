// ctrlbench demo: the open-loop hysteresis loop of the paper's Figure 1.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/number_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/atomic_file.hpp"
#include "sim/hysteresis_loop.hpp"

namespace ctrlbench::cli {
namespace {

struct DemoArgs {
  std::string plant = "li2014";
  double amplitude_v = 10.0;
  double dt_s = 1e-6;
  std::string csv = "reports/demo/hysteresis_loop.csv";
};

int run_demo(const Registries& reg, const DemoArgs& args) {
  if (args.csv != "-") check_result_file(args.csv, "--csv");  // before anything is simulated
  auto plant = reg.plants.create(args.plant, nullptr);
  std::cerr << "demo: open-loop 1 Hz input 0.." << args.amplitude_v << " V into " << args.plant
            << " at dt = " << args.dt_s << " s (integrator " << plant->plant().integrator() << ")\n";
  // A row every 0.1 ms; clamped in double first: a tiny --dt's quotient does not fit an int.
  const int decimation = static_cast<int>(std::clamp(1e-4 / args.dt_s, 1.0, 1e9));
  const HysteresisLoop loop = measure_hysteresis_loop(*plant, args.amplitude_v, 1.0, args.dt_s, decimation);

  if (args.csv == "-") {
    loop.trace.write_csv(std::cout, loop.last_period_begin);
  } else {
    std::ostringstream os;
    loop.trace.write_csv(os, loop.last_period_begin);
    write_file_atomically(args.csv, os.str());  // never through a planted symlink, never half a file
    std::cout << "hysteresis loop (Figure 1), last period: "
              << loop.trace.size() - loop.last_period_begin << " rows in " << args.csv << "\n";
  }
  std::printf("plant %s, input 0..%g V at 1 Hz, 40 periods (loop of the last), %lld steps of %g s\n",
              args.plant.c_str(), args.amplitude_v, loop.trace.steps, args.dt_s);
  std::printf("  output range        %.4f um\n", loop.range_m * 1e6);
  std::printf("  loop width          %.4f um at u = %.3f V  (%.2f %% of range)\n",
              loop.width_m * 1e6, loop.u_at_width_v, loop.width_pct);
  std::printf("  loop closure        %.3e um (end of the last period vs a period before)\n",
              loop.closure_m * 1e6);
  return 0;
}

}  // namespace

void add_demo(CLI::App& sub, CliState& state) {
  auto args = std::make_shared<DemoArgs>();
  sub.add_option("--plant", args->plant, "plant (see `ctrlbench list plants`)")->capture_default_str();
  sub.add_option("--amplitude-v", args->amplitude_v, "peak input voltage U of u = U/2 (1 - cos 2 pi t)")
      ->check(positive_finite())
      ->capture_default_str();
  sub.add_option("--dt", args->dt_s, "simulation period, s (the plant is exact at any period)")
      ->check(positive_finite())
      ->capture_default_str();
  sub.add_option("--csv", args->csv,
                 "where to write the last period's loop as CSV (u_v is the input, y_m the output); - for stdout")
      ->capture_default_str();
  on_parsed(sub, state, [args](const Registries& reg) { return run_demo(reg, *args); });
}

}  // namespace ctrlbench::cli
