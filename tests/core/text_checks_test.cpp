#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config_error.hpp"
#include "core/text_checks.hpp"
#include "framework/registry.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text, bool multiline = false) {
  try {
    check_text(text, "controllers[0].label", 64, multiline);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TextChecks, RefusesEveryControlCharacterNamingTheFieldAndTheCode) {
  int refused = 0;
  for (int c = 0; c < 0x20; ++c) {
    std::string text = "p";  // built in steps: GCC 12 warns (-Wrestrict) on "p" + string
    text += static_cast<char>(c);
    const std::string why = error_of(text + "q");
    EXPECT_THAT(why, HasSubstr("controllers[0].label: control character U+00")) << c;
    refused += !why.empty();
  }
  EXPECT_EQ(refused, 32);
  EXPECT_THAT(error_of("a\x7f"), HasSubstr("U+007F"));
  EXPECT_THAT(error_of("a\xc2\x85"), HasSubstr("U+0085"));        // NEL, a C1 newline
  EXPECT_THAT(error_of("a\xe2\x80\xa8"), HasSubstr("U+2028"));    // line separator
  EXPECT_THAT(error_of("a\xe2\x80\xae" "cba"), HasSubstr("U+202E"));  // right-to-left override
  EXPECT_THAT(error_of("a\xe2\x81\xa6"), HasSubstr("U+2066"));    // isolate
}

TEST(TextChecks, RefusesInvalidUtf8AndLongText) {
  EXPECT_THAT(error_of("a\xff"), HasSubstr("not valid UTF-8 at byte 1"));
  EXPECT_THAT(error_of("\xc0\xaf"), HasSubstr("not valid UTF-8"));  // overlong '/'
  EXPECT_THAT(error_of("\xed\xa0\x80"), HasSubstr("not valid UTF-8"));  // a surrogate
  EXPECT_THAT(error_of("\xe2\x80"), HasSubstr("not valid UTF-8"));  // truncated
  EXPECT_THAT(error_of(std::string(65, 'a')), HasSubstr("65 bytes, more than the 64 allowed"));
}

TEST(TextChecks, AcceptsPrintableUnicodeAndMultilineFreeText) {
  for (const char* ok : {"tsm_smdo", "a b", "'quoted\"", "µ ω → 🎛️", "a\\b", "{x}^2", "é"}) EXPECT_EQ(error_of(ok), "") << ok;
  EXPECT_EQ(error_of("line one\nline two\tend", true), "");
  EXPECT_NE(error_of("line one\r\n", true), "");
  EXPECT_THROW(check_name("", "name"), ConfigError);
}

TEST(TextChecks, ARegistryRefusesANameAPluginCouldPutIntoAScript) {
  Registry<int> registry("controller");
  EXPECT_THROW(registry.add({"p\nsystem(\"touch pwned\")", "d", {}, nullptr, "plugin x.so"}), ConfigError);
  EXPECT_THROW(registry.add({"ok", "line\x1b[2J", {}, nullptr, "plugin x.so"}), ConfigError);
  EXPECT_NO_THROW(registry.add({"ok", "fine", {}, nullptr, "plugin x.so"}));
}

}  // namespace
}  // namespace ctrlbench
