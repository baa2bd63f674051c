#include "microbench/tee_reporter.hpp"

namespace ctrlbench {

TeeReporter::TeeReporter(const std::string& file_format) : display_(benchmark::CreateDefaultDisplayReporter()) {
  if (file_format == "json") file_.reset(new benchmark::JSONReporter);
  if (file_format == "console") file_.reset(new benchmark::ConsoleReporter(benchmark::ConsoleReporter::OO_None));
  if (file_) {
    file_->SetOutputStream(&file_text_);
    file_->SetErrorStream(&file_text_);
  }
}

bool TeeReporter::ReportContext(const Context& context) {
  const bool go = display_->ReportContext(context);
  if (file_) file_->ReportContext(context);
  return go;
}

void TeeReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& r : runs) errors_ += r.error_occurred;
  display_->ReportRuns(runs);
  if (file_) file_->ReportRuns(runs);
}

void TeeReporter::Finalize() {
  display_->Finalize();
  if (file_) file_->Finalize();
}

}  // namespace ctrlbench
