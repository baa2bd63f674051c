// metric_names() is what the metrics produce: every key of every built-in reference's run is
// in it, and every name in it is produced by some built-in reference (no stale names).
#include <set>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "metrics/metric_table.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

TEST(MetricNames, AreExactlyTheKeysTheBuiltInReferencesRunsHave) {
  const Registries reg = builtin_registries();
  std::set<std::string> produced;
  // Every built-in reference with its defaults, and a step with an absolute settling band
  // (settling_time_band_s exists only with one).
  std::vector<std::pair<std::string, nlohmann::json>> runs;
  for (const auto& entry : reg.references.entries()) runs.emplace_back(entry.name, nullptr);
  runs.emplace_back("step", nlohmann::json{{"settle_band_m", 1e-8}});
  for (const auto& [name, params] : runs) {
    auto reference = reg.references.create(name, params);
    auto plant = reg.plants.create("linear2", nullptr);
    auto controller = reg.controllers.create("pid", nullptr);
    SimConfig sim;
    sim.dt_s = reference->duration() / 4000;  // a few thousand steps, whatever the length
    sim.decimation = 4000;
    MetricsAccumulator m(metrics_config(*reference, sim.dt_s, step_count(sim, *reference)));
    simulate(*plant, *controller, *reference, sim, &m);
    for (const auto& [key, value] : m.finish()) {
      EXPECT_TRUE(report::is_metric_name(key)) << key << " of " << name << " is missing from metric_names()";
      produced.insert(key);
    }
  }
  for (const auto& name : report::metric_names()) EXPECT_TRUE(produced.count(name)) << name << " is produced by no reference";
  EXPECT_FALSE(report::is_metric_name("rmse"));
}

}  // namespace
}  // namespace ctrlbench
