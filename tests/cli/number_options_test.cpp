// Every number option of every subcommand, found by walking the command line CLI11 builds
// (a new option is covered without a line here): NaN and infinities are refused when the
// command line is parsed, as CLI11's own errors (exit 2), never taken as a value.
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ctrlbench_command.hpp"

#include "cli/subcommand.hpp"

namespace {

using ctrlbench::cli::CliState;

// `ctrlbench ARGS` parsed as main() parses it; the name of the CLI11 error, or "" if none.
std::string parse_error_of(const std::vector<std::string>& args) {
  CLI::App app;
  app.require_subcommand(1, 1);
  CliState state;
  for (const auto& s : ctrlbench::cli::subcommands()) s.add(*app.add_subcommand(s.name, s.summary), state);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return e.get_name();
  }
  return "";
}

struct NumberOption {
  std::string subcommand;
  std::string name;  // as given on the command line: "--case-timeout"
};

std::vector<NumberOption> number_options() {
  CLI::App app;
  CliState state;
  std::vector<NumberOption> out;
  // CLI11's type name, then a validator's description after a colon: "FLOAT:POSITIVE".
  const std::set<std::string> numbers = {"FLOAT", "INT", "UINT"};
  for (const auto& s : ctrlbench::cli::subcommands()) {
    CLI::App& sub = *app.add_subcommand(s.name, s.summary);
    s.add(sub, state);
    for (const CLI::Option* o : sub.get_options()) {
      const std::string type = o->get_type_name().substr(0, o->get_type_name().find(':'));
      if (numbers.count(type) && !o->get_lnames().empty()) out.push_back({s.name, "--" + o->get_lnames()[0]});
    }
  }
  return out;
}

TEST(NumberOptions, EveryOneRefusesNanAndInfinities) {
  const std::vector<NumberOption> options = number_options();
  // The floating-point ones the walk must find (it finds the integer ones too).
  std::set<std::string> found;
  for (const auto& o : options) found.insert(o.subcommand + " " + o.name);
  for (const char* known : {"run --case-timeout", "demo --dt", "demo --amplitude-v", "run --max-steps", "cost --steps"}) {
    EXPECT_TRUE(found.count(known)) << known << " was not found among the number options";
  }
  for (const auto& o : options) {
    for (const char* value : {"nan", "-nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e999"}) {
      const std::string error = parse_error_of({o.subcommand, o.name, value});
      EXPECT_TRUE(error == "ValidationError" || error == "ConversionError")
          << o.subcommand << " " << o.name << " " << value << ": " << (error.empty() ? "accepted" : error);
    }
  }
}

TEST(NumberOptions, PositiveFiniteOnesTakeOrdinaryValuesAndRefuseZeroAndNegatives) {
  EXPECT_EQ(parse_error_of({"run", "--case-timeout", "0.5"}), "");
  EXPECT_EQ(parse_error_of({"demo", "--dt", "1e-5", "--amplitude-v", "5"}), "");
  for (const char* value : {"0", "-1", "-0", "x"}) {
    EXPECT_EQ(parse_error_of({"run", "--case-timeout", value}), "ValidationError") << value;
    EXPECT_EQ(parse_error_of({"demo", "--dt", value}), "ValidationError") << value;
  }
}

// The case of the report that found the class: a NaN timeout disabled the --isolate timeout.
TEST(NumberOptions, ANanTimeoutIsExit2NamingTheOptionAndTheValue) {
  const auto r = ctrlbench::testing::run_ctrlbench("run --isolate --case-timeout nan --list-shards 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("--case-timeout: nan is not a finite number > 0"));
}

}  // namespace
