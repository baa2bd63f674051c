#pragma once
/// @file
/// Multiple-comparison control across every test of one `compare`: a Monte Carlo report pair
/// makes hundreds of tests (each run, each metric), and at a per-test level of 1e-3 a few
/// would fire on noise alone. The p-values are adjusted together, and a test rejects when its
/// adjusted p is below its rule's alpha.
///  - Holm (1979): the step-down Bonferroni; controls the family-wise error rate (the chance
///    of any false alarm) at alpha under any dependence between the tests. The default.
///  - Benjamini & Hochberg (1995): the step-up procedure; controls the expected share of false
///    alarms among the alarms (FDR) for independent or positively dependent tests. More
///    power, and more false alarms: a gate that must stay quiet takes Holm.

#include <span>
#include <string_view>
#include <vector>

namespace ctrlbench::stats {

enum class Correction { holm, benjamini_hochberg, none };

/// "holm", "bh", "none".
std::string_view to_string(Correction c);
/// The inverse of to_string; false for any other word.
bool parse_correction(std::string_view word, Correction& out);

/// The adjusted p-values, in the order of `p`, each in [0, 1] and never below its own p.
/// Holm: p̃(i) = max over j ≤ i of min(1, (m − j + 1)·p(j)) in ascending order of p;
/// BH: p̃(i) = min over j ≥ i of min(1, m·p(j)/j). NaN p-values are refused.
std::vector<double> adjust_p_values(std::span<const double> p, Correction c);

}  // namespace ctrlbench::stats
