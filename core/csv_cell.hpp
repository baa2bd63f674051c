#pragma once
/// @file
/// A text cell of a CSV file that ctrlbench writes (the export, a trace's header): RFC 4180
/// quoting, and OWASP's rule against CSV injection. The text may come from a stranger (a run
/// id or a metric name of a report, a plugin's probe name).

#include <string>

namespace ctrlbench {

/// `text` as one CSV field. A text that a spreadsheet would evaluate as a formula (beginning
/// with =, +, -, @, a tab or a carriage return) gets a leading apostrophe, which spreadsheets
/// show as text; then a field with a comma, a quote or a line break is quoted, its quotes
/// doubled. Numbers are not text cells: write them as they are, so "-1.5" stays a number.
std::string csv_text_cell(const std::string& text);

}  // namespace ctrlbench
