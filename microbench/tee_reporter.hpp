#pragma once
// The microbenchmarks' reporting: the display Google Benchmark would give, and the file of
// --benchmark_out kept in memory, so that ctrlbench writes it itself, atomically and never
// through a symlink (core/atomic_file.hpp), as every file it writes. Counts the benchmarks
// skipped with an error, so that the run can fail when any was.
#include <benchmark/benchmark.h>

#include <memory>
#include <sstream>
#include <string>

namespace ctrlbench {

class TeeReporter final : public benchmark::BenchmarkReporter {
 public:
  /// `file_format`: json or console, as --benchmark_out_format; empty for no file.
  explicit TeeReporter(const std::string& file_format);
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  /// What the file reporter wrote.
  std::string file_text() const { return file_text_.str(); }
  std::size_t errors() const { return errors_; }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> display_, file_;
  std::ostringstream file_text_;
  std::size_t errors_ = 0;
};

}  // namespace ctrlbench
