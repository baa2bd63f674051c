// libFuzzer target: a report file, read as `ctrlbench compare`, `report` and `reproduce` read
// one (results/report.hpp), then what they do with it that needs no gnuplot: the comparison
// with itself, the summary tables, and writing it back. A refusal is a std::runtime_error
// naming the file (exit 2); a report that was read must compare, print and round-trip
// without throwing; any crash or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "compare/compare.hpp"
#include "core/json_file.hpp"
#include "reports/summary.hpp"
#include "results/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ctrlbench::report::Report r;
  try {
    r = ctrlbench::report::from_json(ctrlbench::parse_json_text(text, "fuzz.json", ctrlbench::kReportJsonLimits),
                                     "fuzz.json");
  } catch (const std::runtime_error&) {
    return 0;
  }
  namespace rep = ctrlbench::report;
  std::ostringstream out;
  const rep::Comparison c = rep::compare(r, r, rep::Policy::builtin(), rep::Scope::all, true);
  rep::write_text(out, c, true);
  (void)rep::to_json(c).dump();
  rep::write_summary(out, r);
  // What ctrlbench writes it reads back: the same runs, the same JSON.
  const nlohmann::json again = rep::to_json(r);
  const rep::Report back = rep::from_json(nlohmann::json::parse(again.dump()), "round trip");
  if (rep::to_json(back) != again) std::abort();
  return 0;
}
