// The comparison as text for a terminal and as Markdown for a pull-request comment. Cells of
// any length keep their row whole (the verdict is the row's last cell), and Markdown cells
// escape what would end them.
#include <cstdio>
#include <string>

#include "compare/compare.hpp"
#include "core/stats/statistics.hpp"

namespace ctrlbench::report {
namespace {

// `text` as a Markdown table cell: a `|` would end the cell and a line break the row; a
// backslash is escaped so that one before a `|` of the text cannot undo that `|`'s escape.
std::string md_cell(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    if (ch == '|' || ch == '\\') out += '\\';
    out += ch == '\n' || ch == '\r' ? ' ' : ch;
  }
  return out;
}

// A number as printf's `fmt` gives it; the formats used are bounded well below the buffer.
std::string number(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// `text` in `width` columns, right-aligned where the width is negative, never cut: a longer
// text pushes the rest of its row on.
std::string aligned(const std::string& text, int width) {
  const auto w = static_cast<std::size_t>(width < 0 ? -width : width);
  if (text.size() >= w) return text;
  return width < 0 ? std::string(w - text.size(), ' ') + text : text + std::string(w - text.size(), ' ');
}

// A row of `cells`: a Markdown table row, or the text's columns of `widths` (aligned), one
// space apart.
std::string row(const std::vector<std::string>& cells, const std::vector<int>& widths, bool md) {
  std::string out;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    // append, not +: GCC 12 sees a memcpy overlap in `"| " + std::string` (-Wrestrict)
    if (md) {
      out.append("| ").append(md_cell(cells[k])).append(" ");
    } else {
      out.append(k ? " " : "").append(aligned(cells[k], widths[k]));
    }
  }
  return out.append(md ? "|\n" : "\n");
}

void write_param_changes(std::ostream& os, const Comparison& c, bool md) {
  if (c.param_changes.empty()) return;
  os << (md ? "**Parameters changed** (runs matched by id):\n\n| run | parameter | base | new |\n|---|---|---|---|\n"
            : "parameters changed (runs matched by id):\n");
  for (const auto& p : c.param_changes) {
    if (md) {
      os << row({p.id, p.param, p.base, p.next}, {}, true);
    } else {
      os << "  " << row({p.id, p.param, p.base + " -> " + p.next}, {34, 26, 0}, false);
    }
  }
  os << "\n";
}

// The words of a Monte Carlo rule and of a correction, for a reader.
std::string rule_words(const std::string& rule) {
  if (rule == to_string(AccuracyRule::paired)) return "paired t";
  if (rule == to_string(AccuracyRule::unpaired)) return "Welch t";
  if (rule == to_string(AccuracyRule::mcnemar_exact)) return "McNemar exact";
  if (rule == to_string(AccuracyRule::fisher_exact)) return "Fisher exact";
  return rule;
}

std::string correction_words(stats::Correction c) {
  switch (c) {
    case stats::Correction::holm: return "Holm's step-down correction (family-wise error at most the largest rule alpha)";
    case stats::Correction::benjamini_hochberg:
      return "Benjamini-Hochberg (false discovery rate at most the largest rule alpha)";
    case stats::Correction::none: return "no correction (each test at its rule's alpha alone)";
  }
  return "?";
}

// What judged the Monte Carlo runs, truthfully counted: every test by its rule, the correction
// over all of them, and what was too small to test.
void write_monte_carlo_note(std::ostream& os, const Comparison& c, bool md) {
  if (c.paired_runs + c.unpaired_runs == 0) return;
  std::size_t total = 0;
  std::string by_rule;
  for (const auto& [rule, count] : c.tests_by_rule) {
    total += count;
    by_rule.append(by_rule.empty() ? "" : ", ").append(std::to_string(count)).append(" ").append(rule_words(rule));
  }
  os << (md ? "*" : "") << "Monte Carlo runs: " << c.paired_runs << " paired on the same draws, " << c.unpaired_runs
     << " unpaired. " << total << " test(s)" << (by_rule.empty() ? "" : " (" + by_rule + ")") << ", judged together by "
     << correction_words(c.correction) << "; a change must also exceed its tolerance. " << c.within_noise
     << " change(s) beyond tolerance were not significant. " << c.too_few_values << " metric(s) had fewer than "
     << stats::kMinIntervalN << " values a side: no value test (where an ok sample lacked a value, the share "
        "with one was tested)."
     << (md ? "*" : "") << "\n\n";
}

// A change's verdict; that of a Monte Carlo test names the test, its p before and after the
// correction, and a t test's interval.
std::string verdict_text(const Change& ch) {
  std::string verdict(to_string(ch.verdict));
  if (ch.rule == AccuracyRule::means) return verdict;
  verdict.append(" (").append(rule_words(std::string(to_string(ch.rule)))).append(", p ");
  verdict.append(number("%.3g", ch.p_value)).append(", corrected ").append(number("%.3g", ch.p_adjusted));
  if (ch.rule == AccuracyRule::paired || ch.rule == AccuracyRule::unpaired) {
    verdict.append("; ").append(number("%.4g", 100 * ch.ci_level)).append(" % CI of the shift [");
    verdict.append(number("%.4g", ch.ci_lo)).append(", ").append(number("%.4g", ch.ci_hi)).append("]");
  }
  return verdict.append(")");
}

std::string change_row(const Change& ch, bool md) {
  const std::string norm = ch.normalized_ratio > 0 ? number("%.3f", ch.normalized_ratio) : "-";
  std::string verdict = md ? "" : " ";  // the text sets the verdict two spaces off
  verdict.append(verdict_text(ch));
  return row({ch.id, ch.metric, number("%.6g", ch.base), number("%.6g", ch.next), number("%.4g", ch.ratio), norm,
              verdict},
             {34, 28, -12, -12, -8, -10, 0}, md);
}

void write_changes(std::ostream& os, const Comparison& c, bool md) {
  if (c.changes.empty()) {
    os << "no metric changed beyond the policy's tolerances\n";
    return;
  }
  if (md) os << "| run | metric | base | new | ratio | normalized | verdict |\n|---|---|---|---|---|---|---|\n";
  for (const auto& ch : c.changes) os << change_row(ch, md);
}

void write_host_warning(std::ostream& os, const Comparison& c, bool md) {
  if (c.timed_on_other_hosts.empty()) return;
  os << (md ? "\n**" : "") << "WARNING: " << c.timed_on_other_hosts.size()
     << " run(s) timed on different hosts: raw per-step times of two machines are not comparable. Without "
        "--normalize their timing was not judged; with it, only by the calibration-normalised ratio."
     << (md ? "**" : "") << "\n";
  for (const auto& what : c.timed_on_other_hosts) os << (md ? "- " : "  ") << what << "\n";
}

// How the REGRESSED line names an alarm (Comparison::alarms): which test fired, and whether it
// is exact.
std::string alarm_words(const std::string& alarm) {
  if (alarm == to_string(Kind::wall_time)) return "wall time (statistical test)";
  if (alarm == to_string(Kind::instructions)) return "instruction count (exact)";
  return alarm;  // accuracy, problems
}

void write_outcome(std::ostream& os, const Comparison& c) {
  if (!c.regressed()) {
    os << "ok: nothing regressed\n";
    return;
  }
  os << "REGRESSED:";
  const char* sep = " ";
  for (const std::string& alarm : c.alarms()) {
    os << sep << alarm_words(alarm);
    sep = ", ";
  }
  os << "\n";
}

}  // namespace

void write_text(std::ostream& os, const Comparison& c, bool md) {
  write_param_changes(os, c, md);
  write_monte_carlo_note(os, c, md);
  write_changes(os, c, md);
  for (const auto& id : c.missing) os << (md ? "- " : "") << "missing in the new report: " << id << "\n";
  for (const auto& id : c.added) os << (md ? "- " : "") << "new in the new report: " << id << "\n";
  write_host_warning(os, c, md);
  for (const auto& p : c.problems) os << (md ? "- " : "") << "cannot judge: " << p << "\n";
  write_outcome(os, c);
}

}  // namespace ctrlbench::report
