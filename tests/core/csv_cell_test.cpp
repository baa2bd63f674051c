// A CSV text cell: RFC 4180 quoting, and a formula a spreadsheet would evaluate neutralised.
#include <gtest/gtest.h>

#include "../common/csv_line.hpp"
#include "core/csv_cell.hpp"

namespace ctrlbench {
namespace {

TEST(CsvCell, PlainTextIsAsItIs) {
  EXPECT_EQ(csv_text_cell("pid/li2014/step_1um"), "pid/li2014/step_1um");
  EXPECT_EQ(csv_text_cell(""), "");
  EXPECT_EQ(csv_text_cell("a-b=c"), "a-b=c");  // only the first character makes a formula
}

TEST(CsvCell, EveryFormulaStartOfOwaspsRuleGetsAnApostrophe) {
  for (const std::string start : {"=", "+", "-", "@", "\t", "\r"}) {
    const std::string text = start + "HYPERLINK(1)";
    const std::string cell = csv_text_cell(text);
    // Read back as a spreadsheet or a CSV reader would: the apostrophe, then the text.
    EXPECT_EQ(ctrlbench::testing::csv_fields(cell), std::vector<std::string>{"'" + text}) << cell;
  }
}

TEST(CsvCell, QuotesCommasQuotesAndLineBreaksAndReadsBackWhole) {
  EXPECT_EQ(csv_text_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_text_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_text_cell("=1,\"2\""), "\"'=1,\"\"2\"\"\"");
  const std::string line = csv_text_cell("x,\"y\"") + "," + csv_text_cell("-3");
  EXPECT_EQ(ctrlbench::testing::csv_fields(line), (std::vector<std::string>{"x,\"y\"", "'-3"}));
}

}  // namespace
}  // namespace ctrlbench
