#pragma once
// toml++ 3.3 classifies some characters as whitespace with a generated lookup that reaches
// __builtin_unreachable for most non-ASCII code points (undefined behaviour, found by tests/fuzz).
// It asks that question of every character outside strings and comments, of the character after
// a backslash in a multi-line basic string, and of the first one after a line-ending backslash.
// Every TOML text we read passes this check first, so toml++ never sees a non-ASCII character
// in one of those places.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sandpile {

struct UnreadableNonAscii {
  std::size_t line = 1;  // 1-based
  std::string where;     // what the character stands in, for the error message
};

// The first byte >= 0x80 where toml++ would classify it, if any.
inline std::optional<UnreadableNonAscii> unreadable_non_ascii(std::string_view text) {
  const auto is_high = [](char c) { return static_cast<unsigned char>(c) >= 0x80; };
  const auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t line = 1;
  enum class State { code, comment, basic, literal, multi_basic, multi_literal } state = State::code;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    const std::string_view rest = text.substr(k);
    if (c == '\n') ++line;
    switch (state) {
      case State::code:
        if (is_high(c)) return UnreadableNonAscii{line, "outside a string or comment (units and names go in comments or quotes)"};
        if (c == '#') state = State::comment;
        else if (rest.starts_with("\"\"\"")) { state = State::multi_basic; k += 2; }
        else if (rest.starts_with("'''")) { state = State::multi_literal; k += 2; }
        else if (c == '"') state = State::basic;
        else if (c == '\'') state = State::literal;
        break;
      case State::comment:
        if (c == '\n') state = State::code;
        break;
      case State::basic:  // an escape skips the next character; a newline ends a (broken) string
        if (c == '\\' && k + 1 < text.size() && text[k + 1] != '\n') ++k;
        else if (c == '"' || c == '\n') state = State::code;
        break;
      case State::literal:
        if (c == '\'' || c == '\n') state = State::code;
        break;
      case State::multi_basic:
        if (c == '\\' && k + 1 < text.size()) {
          if (is_high(text[k + 1])) return UnreadableNonAscii{line, "right after a backslash in a \"\"\" string"};
          if (!is_blank(text[k + 1])) {
            ++k;  // an escape: skip the escaped character
            break;
          }
          // A line-ending backslash: the blanks after it are trimmed, and the first character
          // after them is classified too.
          std::size_t next = k + 1;
          for (; next < text.size() && is_blank(text[next]); ++next) {
            if (text[next] == '\n') ++line;
          }
          if (next < text.size() && is_high(text[next])) {
            return UnreadableNonAscii{line, "first after a line-ending backslash in a \"\"\" string"};
          }
          k = next - 1;
        } else if (rest.starts_with("\"\"\"")) {
          state = State::code;
          k += 2;
        }
        break;
      case State::multi_literal:
        if (rest.starts_with("'''")) {
          state = State::code;
          k += 2;
        }
        break;
    }
  }
  return std::nullopt;
}

}  // namespace sandpile
