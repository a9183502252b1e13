// The pre-check that keeps toml++ 3.3 from classifying a non-ASCII character where its lookup is
// undefined (sim/scene/toml_ascii_guard.hpp): TOML that puts such characters only in strings
// and comments passes, whatever its layout; each place toml++ would classify one is refused,
// with its line.
#include <gtest/gtest.h>

#include "sim/scene/toml_ascii_guard.hpp"

namespace sandpile {
namespace {

TEST(TomlAsciiGuard, PassesNonAsciiInStringsAndComments) {
  const char* accepted[] = {
      "name = \"\u00d6l\"  # \u00b5m\n",
      "name=\"\u00d6l\"\n",
      "name = '\u00d6l'\n",
      "a = [\n  # \u00b0\n  \"\u00e9\",\n  '\u00e9'\n]\n",
      "b = { c = \"\u00e9\", d = [ \"\u00e9\" ] }\n",
      "\"k\".\"\u00e9\" = 1\n",
      "[t.\"\u00e9\"]\nx = 1\n",
      "'@'.'h. ' = \"\u00e9\"\n",
      "m = \"\"\"\n\u00e9 \\n \u00e9\"\"\"\n",
      "m = '''\\\n\u00e9'''\n",
      "[[runs]]\nnote = \"\u0416\"\n",
      "a = [\r\n  \"\u00e9\",\r\n]\r\n",                       // CRLF line ends
      "\xEF\xBB\xBFname = \"\u00e9\"\n",                         // a byte-order mark
      "t = 1979-05-27 07:32:00\nname = \"\u00e9\"\n",             // a date-time with a space
      "t = [1979-05-27, 1979-05-28]\nname = \"\u00e9\"\n",
  };
  for (const char* text : accepted) EXPECT_FALSE(unreadable_non_ascii(text).has_value()) << text;
}

TEST(TomlAsciiGuard, RefusesEachPlaceTomlPlusPlusClassifiesOne) {
  struct Case {
    const char* text;
    std::size_t line;
  };
  const Case refused[] = {
      {"x = 1\ny = 2 \u00b5m\n", 2},                // a unit after a number
      {"\u00e9 = 1\n", 1},                           // a bare key
      {"x = 1\"\u00e9\"\n", 1},                      // a quote inside a bare value opens no string
      {"x = 0.'\u00e9'\n", 1},
      {"x = \"\"\"a\\\u00e9\"\"\"\n", 1},            // right after a backslash in a """ string
      {"x = \"\"\"a\\\n\n  \u00e9\"\"\"\n", 3},      // first after a line-ending backslash
      {"a = [\n 1,\n 2 \u00e9\n]\n", 3},
      {"[t]\u00e9\n", 1},
      // After a date, a space and a digit, toml++ reads on past the next character unseen.
      {"x = 1979-05-27 0#\u00e9\n", 1},
      {"x = 1979-05-27 07=\"\u00e9\"\n", 1},
      {"x = 1_979-05-27 0,\"\u00e9\"\n", 1},
      {"x = 1979-05-27 0\n\"\u00e9\" = 1\n", 2},
  };
  for (const Case& c : refused) {
    const auto found = unreadable_non_ascii(c.text);
    ASSERT_TRUE(found.has_value()) << c.text;
    EXPECT_EQ(found->line, c.line) << c.text;
  }
}

}  // namespace
}  // namespace sandpile
