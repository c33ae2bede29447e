// summary.json is valid JSON whatever the names and messages hold (services/orchestrator/json_text.hpp, issue 12):
// quotes, backslashes, control characters, bytes that are no UTF-8.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "json_text.hpp"

using landsim::orchestrator::json_number;
using landsim::orchestrator::json_string;

namespace {

TEST(JsonText, QuotesBackslashesAndControlCharactersAreEscaped) {
  EXPECT_EQ(json_string("pilot, glideslope"), "\"pilot, glideslope\"");
  EXPECT_EQ(json_string("a \"b\" \\ c"), "\"a \\\"b\\\" \\\\ c\"");
  EXPECT_EQ(json_string("line\nnext\ttab\r"), "\"line\\nnext\\ttab\\r\"");
  EXPECT_EQ(json_string(std::string("bell\x07 nul", 9) + '\0' + "\x1f\x7f"), "\"bell\\u0007 nul\\u0000\\u001f\\u007f\"");
}

TEST(JsonText, WellFormedUtf8IsKeptAndEveryOtherByteReplaced) {
  EXPECT_EQ(json_string("Ä ϑ γ → 🛬"), "\"Ä ϑ γ → 🛬\"");
  const std::string replacement = "\xEF\xBF\xBD";
  EXPECT_EQ(json_string("a\xFF" "b"), "\"a" + replacement + "b\"");        // never UTF-8
  EXPECT_EQ(json_string("\xC3"), "\"" + replacement + "\"");               // cut sequence
  EXPECT_EQ(json_string("\xC0\xAF"), "\"" + replacement + replacement + "\"");  // overlong '/'
  EXPECT_EQ(json_string("\xED\xA0\x80"), "\"" + replacement + replacement + replacement + "\"");  // a surrogate
  EXPECT_EQ(json_string("\xF4\x90\x80\x80").substr(0, 4), "\"" + replacement);  // beyond U+10FFFF
}

TEST(JsonText, NumbersHaveTenDigitsAndNoneIsNaN) {
  EXPECT_EQ(json_number(72.123456789012), "72.12345679");
  EXPECT_EQ(json_number(-0.5), "-0.5");
  EXPECT_EQ(json_number(1e300), "1e+300");
  EXPECT_EQ(json_number(std::nan("")), "null");
  EXPECT_EQ(json_number(-INFINITY), "null");
}

// Python's json module, strict (no NaN, no raw control characters, UTF-8 only), reads what json_string writes.
TEST(JsonText, PythonsStrictParserReadsEveryString) {
  std::string every_byte;
  for (int c = 0; c < 256; ++c) every_byte += static_cast<char>(c);
  const std::string path = testing::TempDir() + "/landsim-json-text.json";
  std::ofstream(path) << "{\"name\": " << json_string(every_byte + "Ä\xE2\x82") << ", \"x\": " << json_number(NAN)
                      << "}\n";
  const std::string check = "/usr/bin/python3 -c \"import json,sys; json.load(open(sys.argv[1], encoding='utf-8'), "
                            "parse_constant=lambda c: sys.exit('not JSON: ' + c))\" " + path;
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

}  // namespace
