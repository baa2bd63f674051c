// The timing gate's Mann–Whitney U test on tied samples (the per-step times of a sketch are
// read by a clock with a 20 ns step: ties are the rule), against SciPy's mannwhitneyu
// (asymptotic, continuity corrected, two-sided), which corrects the variance for ties as the
// textbook does. Skipped, saying so, where python3 has no SciPy (python3-scipy:
// scripts/setup.sh --test-tools).
#include <cstdint>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/python_with.hpp"
#include "../common/run_command.hpp"
#include "../common/scratch_dir.hpp"
#include "compare/compare.hpp"

namespace ctrlbench::report {
namespace {

struct Samples {
  std::vector<double> a, b;
};

// Values on a grid of `step` (ties), b shifted by `shift` steps.
Samples grid_samples(std::size_t na, std::size_t nb, int levels, int shift, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Samples s;
  for (std::size_t i = 0; i < na; ++i) s.a.push_back(step * static_cast<double>(100 + rng() % levels));
  for (std::size_t i = 0; i < nb; ++i) s.b.push_back(step * static_cast<double>(100 + shift + rng() % levels));
  return s;
}

// SciPy's two-sided asymptotic p-value with continuity correction for each pair of samples.
std::vector<double> scipy_p(const std::string& python, const std::vector<Samples>& cases, const std::string& dir) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : cases) j.push_back({c.a, c.b});
  const std::string in = dir + "/samples.json";
  std::ofstream(in) << j.dump();
  const std::string script =
      "import json, sys\nfrom scipy.stats import mannwhitneyu\n"
      "for a, b in json.load(open(sys.argv[1])):\n"
      "    print(repr(float(mannwhitneyu(a, b, use_continuity=True, alternative='two-sided', "
      "method='asymptotic').pvalue)))\n";
  std::ofstream(dir + "/mw.py") << script;
  const testing::CommandResult r = testing::run_command(python + " " + dir + "/mw.py " + in);
  EXPECT_EQ(r.code, 0) << r.output;
  std::vector<double> p;
  std::istringstream lines(r.output);
  for (double x; lines >> x;) p.push_back(x);
  return p;
}

TEST(MannWhitney, WithTiesMatchesScipysAsymptoticContinuityCorrectedTest) {
  const std::optional<std::string> python = testing::python_with("scipy.stats");
  if (!python) GTEST_SKIP() << "SciPy is not installed for python3 (python3-scipy: scripts/setup.sh --test-tools)";
  const std::vector<Samples> cases{
      {{1, 2, 2, 3, 3, 3}, {2, 3, 3, 4, 4, 5, 5}},
      {{5, 5, 5, 5, 6}, {5, 5, 5, 5, 5, 5}},  // one value off an all-tied sample
      grid_samples(40, 55, 5, 0, 1.0, 1),      // heavy ties, no shift
      grid_samples(40, 55, 5, 1, 1.0, 2),      // heavy ties, a shift of one level
      grid_samples(200, 200, 12, 1, 20.0, 3),  // sketches of a 20 ns clock
      grid_samples(200, 200, 12, 3, 20.0, 4),
      grid_samples(30, 12, 3, 0, 0.5, 5),
  };
  const testing::ScratchDir scratch("mann_whitney");
  const std::vector<double> want = scipy_p(*python, cases, scratch.path().string());
  ASSERT_EQ(want.size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const double p = mann_whitney_p(cases[k].a, cases[k].b);
    EXPECT_NEAR(p, want[k], 1e-9 * want[k]) << "case " << k;
  }
}

}  // namespace
}  // namespace ctrlbench::report
