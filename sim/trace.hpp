#pragma once
/// @file
/// A run's recorded signals, decimated, sized before the loop starts.

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "framework/reference.hpp"
#include "framework/sample.hpp"
#include "metrics/metrics.hpp"

namespace ctrlbench {

struct Trace {
  std::vector<double> t;  ///< s
  std::vector<double> r;  ///< reference, m
  std::vector<double> y;  ///< true plant position, m (the sensor's reading may differ)
  std::vector<double> u;  ///< applied input, V
  std::vector<std::string> probe_names;
  std::vector<std::vector<double>> probes;  ///< one column per probe name
  std::vector<Sample> inputs;  ///< controller inputs kept for replay timing (SimConfig::input_samples)

  long long steps = 0;        ///< control periods simulated
  int decimation = 1;         ///< one recorded row every `decimation` periods
  bool diverged = false;      ///< the state left the finite range or the bound
  double diverged_at_s = 0.0;
  std::string cause;          ///< why it diverged: "controller output not finite", ...

  std::size_t size() const noexcept { return t.size(); }
  /// Columns t_s, r_m, y_m, e_m, u_v, then the probes; full precision. Rows [begin, end).
  void write_csv(std::ostream& os, std::size_t begin = 0, std::size_t end = SIZE_MAX) const;
};

/// Feeds every row of `trace` (row spacing from its times) to the metrics of `reference`.
Metrics trace_metrics(const Trace& trace, const Reference& reference);

}  // namespace ctrlbench
