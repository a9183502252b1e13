#pragma once
// TOML allows non-ASCII characters only inside strings and comments. toml++ 3.3 classifies a
// non-ASCII character elsewhere with a lookup that reaches __builtin_unreachable for most code
// points (undefined behaviour, found by tests/fuzz), so the scene parser refuses them first.
#include <cstddef>
#include <optional>
#include <string_view>

namespace sandpile {

// The 1-based line of the first byte >= 0x80 outside strings and comments, if any.
inline std::optional<std::size_t> non_ascii_outside_strings(std::string_view text) {
  std::size_t line = 1;
  enum class State { code, comment, basic, literal, multi_basic, multi_literal } state = State::code;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    const std::string_view rest = text.substr(k);
    if (c == '\n') ++line;
    switch (state) {
      case State::code:
        if (static_cast<unsigned char>(c) >= 0x80) return line;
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
          if (text[k + 1] == '\n') ++line;
          ++k;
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
