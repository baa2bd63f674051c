#include "core/stats/multiplicity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ctrlbench::stats {

std::string_view to_string(Correction c) {
  switch (c) {
    case Correction::holm: return "holm";
    case Correction::benjamini_hochberg: return "bh";
    case Correction::none: return "none";
  }
  return "?";
}

bool parse_correction(std::string_view word, Correction& out) {
  for (const Correction c : {Correction::holm, Correction::benjamini_hochberg, Correction::none}) {
    if (word == to_string(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

std::vector<double> adjust_p_values(std::span<const double> p, Correction c) {
  for (const double x : p) {
    if (!(x >= 0 && x <= 1)) throw std::invalid_argument("adjust_p_values: a p-value outside [0, 1]");
  }
  std::vector<double> out(p.begin(), p.end());
  if (c == Correction::none || p.empty()) return out;
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  if (c == Correction::holm) {
    double running = 0;  // step-down: an adjusted p never falls below a smaller p's
    for (std::size_t j = 0; j < m; ++j) {
      running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p[order[j]]));
      out[order[j]] = running;
    }
  } else {
    double running = 1;  // step-up: from the largest p down
    for (std::size_t j = m; j-- > 0;) {
      running = std::min(running, static_cast<double>(m) * p[order[j]] / static_cast<double>(j + 1));
      out[order[j]] = running;
    }
  }
  return out;
}

}  // namespace ctrlbench::stats
