#include "sim/trace.hpp"

#include <algorithm>
#include <cstdio>

#include "core/csv_cell.hpp"

namespace ctrlbench {

void Trace::write_csv(std::ostream& os, std::size_t begin, std::size_t end) const {
  os << "t_s,r_m,y_m,e_m,u_v";
  for (const auto& name : probe_names) os << ',' << csv_text_cell(name);  // a plugin's: quoted, neutralised
  os << '\n';
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    os << buf;
  };
  for (std::size_t i = begin; i < std::min(end, size()); ++i) {
    put(t[i]);
    for (double v : {r[i], y[i], y[i] - r[i], u[i]}) {
      os << ',';
      put(v);
    }
    for (const auto& column : probes) {
      os << ',';
      put(column[i]);
    }
    os << '\n';
  }
}

Metrics trace_metrics(const Trace& tr, const Reference& reference) {
  const double dt = tr.size() > 1 ? tr.t[1] - tr.t[0] : 0.0;
  MetricsAccumulator acc(metrics_config(reference, dt, static_cast<long long>(tr.size())));
  for (std::size_t i = 0; i < tr.size(); ++i) acc.add(tr.t[i], tr.r[i], tr.y[i], tr.u[i], false);
  return acc.finish();
}

}  // namespace ctrlbench
