#include "bench/metrics.hpp"

#include <cmath>

namespace ctrlbench {
namespace {
double row_period(const Trace& tr) { return tr.size() > 1 ? tr.t[1] - tr.t[0] : 0.0; }
}  // namespace

TrackingMetrics tracking_metrics(const Trace& tr, double from_s) {
  TrackingMetrics m;
  const double dt = row_period(tr);
  double sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.t[i] < from_s) continue;
    const double e = tr.y[i] - tr.r[i];
    const double a = std::abs(e);
    ++n;
    sum2 += e * e;
    m.iae += a * dt;
    m.itae += tr.t[i] * a * dt;
    if (a > m.max_abs_error_m) {
      m.max_abs_error_m = a;
      m.error_at_max_m = e;
      m.time_at_max_s = tr.t[i];
    }
  }
  m.ise = sum2 * dt;
  m.rmse_m = n ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  return m;
}

StepMetrics step_metrics(const Trace& tr, double t_step, double y0, double y1, double band) {
  StepMetrics m;
  const double height = y1 - y0;
  const double tol = band * std::abs(height);
  const double dir = height >= 0 ? 1.0 : -1.0;
  double peak = 0.0;  // largest excursion beyond y1, in the step's direction
  std::optional<double> t10, t90;
  double last_out = t_step;
  bool ever_out = false;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.t[i] < t_step) continue;
    const double progress = (tr.y[i] - y0) * dir;  // ≥ 0 towards y1
    if (!t10 && progress >= 0.1 * std::abs(height)) t10 = tr.t[i];
    if (!t90 && progress >= 0.9 * std::abs(height)) t90 = tr.t[i];
    peak = std::max(peak, (tr.y[i] - y1) * dir);
    if (std::abs(tr.y[i] - y1) > tol) {
      last_out = tr.t[i];
      ever_out = true;
    }
  }
  const bool ends_inside = !tr.y.empty() && std::abs(tr.y.back() - y1) <= tol;
  if (ends_inside) m.settling_time_s = ever_out ? last_out + row_period(tr) - t_step : 0.0;
  if (t10 && t90) m.rise_time_s = *t90 - *t10;
  m.overshoot_pct = height != 0 ? 100.0 * peak / std::abs(height) : 0.0;
  const std::size_t tail = std::max<std::size_t>(1, tr.size() / 10);
  double sum = 0.0;
  for (std::size_t i = tr.size() - tail; i < tr.size(); ++i) sum += tr.y[i] - tr.r[i];
  m.steady_state_error_m = tr.size() ? sum / static_cast<double>(tail) : 0.0;
  return m;
}

ControlMetrics control_metrics(const Trace& tr) {
  ControlMetrics m;
  double sum2 = 0.0, tv = 0.0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    m.u_max_abs_v = std::max(m.u_max_abs_v, std::abs(tr.u[i]));
    sum2 += tr.u[i] * tr.u[i];
    if (i > 0) tv += std::abs(tr.u[i] - tr.u[i - 1]);
  }
  if (tr.size()) m.u_rms_v = std::sqrt(sum2 / static_cast<double>(tr.size()));
  const double duration = tr.size() > 1 ? tr.t.back() - tr.t.front() : 0.0;
  m.u_total_variation_v_per_s = duration > 0 ? tv / duration : 0.0;
  return m;
}

}  // namespace ctrlbench
