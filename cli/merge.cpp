// ctrlbench merge: shard reports into the report one process would have written.
#include <iostream>
#include <memory>

#include "bench/shard/merge.hpp"
#include "cli/subcommand.hpp"
#include "core/same_file.hpp"

namespace ctrlbench::cli {

void add_merge(CLI::App& sub, CliState& state) {
  struct MergeArgs {
    std::vector<std::string> shards;
    std::string out;
  };
  auto args = std::make_shared<MergeArgs>();
  sub.add_option("shards", args->shards, "the N shard reports, in any order")->required();
  sub.add_option("-o,--output", args->out, "merged report, written atomically")->required();
  on_parsed(sub, state, [args](const Registries&) {
    for (const auto& shard : args->shards) refuse_replacing_input(args->out, "-o", shard, "the shard report");
    report::merge_shard_files(args->shards, args->out, std::cout);
    return 0;
  });
}

}  // namespace ctrlbench::cli
