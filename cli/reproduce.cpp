// ctrlbench reproduce: docs/reproduction.md from a report of the `reproduction` suite.
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/inputs.hpp"
#include "cli/subcommand.hpp"
#include "core/atomic_file.hpp"
#include "core/same_file.hpp"
#include "reports/reproduction.hpp"

namespace ctrlbench::cli {

void add_reproduce(CLI::App& sub, CliState& state) {
  struct ReproduceArgs {
    std::string in;
    std::string out = "docs/reproduction.md";
  };
  auto args = std::make_shared<ReproduceArgs>();
  sub.add_option("report", args->in, "report of `ctrlbench run reproduction`")->required();
  sub.add_option("-o,--output", args->out, "markdown file")->capture_default_str();
  on_parsed(sub, state, [args](const Registries&) {
    check_result_file(args->out, "-o");
    refuse_replacing_input(args->out, "-o", args->in, "the report");
    const report::Report r = read_report_or_fail(args->in);
    std::ostringstream text;
    read_input(args->in, [&] { report::write_reproduction(text, r, args->in); });  // a report of another suite
    write_file_atomically(args->out, text.str());
    std::cout << "wrote " << args->out << "\n";
    return 0;
  });
}

}  // namespace ctrlbench::cli
