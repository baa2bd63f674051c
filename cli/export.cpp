// ctrlbench export: a report as a tidy CSV (one row per run and sample) for pandas, R or a
// spreadsheet.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/inputs.hpp"
#include "cli/subcommand.hpp"
#include "core/atomic_file.hpp"
#include "core/same_file.hpp"
#include "reports/export_csv.hpp"

namespace ctrlbench::cli {

void add_export(CLI::App& sub, CliState& state) {
  struct ExportArgs {
    std::string in;
    std::string format = "csv";
    std::string out;
  };
  auto args = std::make_shared<ExportArgs>();
  sub.add_option("report", args->in, "a report of `ctrlbench run` (schema version 1 or 2)")->required();
  sub.add_option("--format", args->format, "output format")->check(CLI::IsMember({"csv"}))->capture_default_str();
  sub.add_option("-o,--output", args->out, "file, written atomically (default: standard output)");
  on_parsed(sub, state, [args](const Registries&) {
    if (!args->out.empty()) {
      check_result_file(args->out, "-o");
      refuse_replacing_input(args->out, "-o", args->in, "the report");
    }
    const report::Report r = read_report_or_fail(args->in);
    std::ostringstream csv;
    report::write_csv(csv, r);
    if (args->out.empty()) {
      std::cout << csv.str();
    } else {
      write_file_atomically(args->out, csv.str());
    }
    return 0;
  });
}

}  // namespace ctrlbench::cli
