#pragma once
// toml++ 3.3 classifies some characters as whitespace with a generated lookup that reaches
// __builtin_unreachable for most non-ASCII code points (undefined behaviour, found by tests/fuzz).
// It asks that question of every character outside strings and comments; of every character of
// a bare value as it scans ahead for the value's end (quotes included: in `x = 1"é"` the quote
// opens no string, and a date followed by " 0" is read on past whatever comes next); of the character after a backslash in a multi-line basic string; and of the
// first one after a line-ending backslash. Every TOML text we read passes this check first, so
// toml++ never sees a non-ASCII character in one of those places.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sandpile {

struct UnreadableNonAscii {
  std::size_t line = 1;  // 1-based
  std::string where;     // what the character stands in, for the error message
};

// The first byte >= 0x80 where toml++ would classify it, if any. Outside strings it follows
// toml++'s own reading closely enough to know where a quote opens a string: at the start of a
// value (after =, or [ or , in an array), and at the start of a key part (at a line's start, or
// after [ { , or . in a key). A quote inside a bare value word (`x = 1"é"`) opens none.
inline std::optional<UnreadableNonAscii> unreadable_non_ascii(std::string_view text) {
  const auto is_high = [](char c) { return static_cast<unsigned char>(c) >= 0x80; };
  const auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  // What ends a bare value word for toml++ (is_value_terminator): whitespace, ] } , and #.
  const auto ends_word = [](char c) {
    return c == ' ' || c == '\t' || (c >= '\n' && c <= '\r') || c == ']' || c == '}' || c == ',' || c == '#';
  };
  enum class Bracket : char { header, array, inline_table };
  std::string brackets;         // open [ and {, innermost last, as Bracket values
  bool in_key = true;           // reading a key (or a table header), not a value
  bool in_value_word = false;   // inside a bare value (number, date, true...), scanned to its end
  char last = '\n';             // the last character of code that is not a space, tab or CR
  const auto inner = [&]() { return brackets.empty() ? Bracket::header : Bracket(brackets.back()); };
  const auto after_close = [&]() {  // after ] or }: a value inside an array or inline table, or a header's end
    if (!brackets.empty()) brackets.pop_back();
    in_key = false;
  };
  std::size_t word_start = 0;    // where that value began
  // toml++'s test for a date that may go on with " HH:MM": 10 characters but underscores, with
  // '-' as the 5th and 8th.
  const auto looks_like_date = [](std::string_view word) {
    std::string kept;
    for (char c : word) {
      if (c != '_') kept += c;
    }
    return kept.size() == 10 && kept[4] == '-' && kept[7] == '-';
  };
  std::size_t line = 1;
  enum class State { code, comment, basic, literal, multi_basic, multi_literal } state = State::code;
  // toml++ skips a UTF-8 byte-order mark at the start.
  for (std::size_t k = text.starts_with("\xEF\xBB\xBF") ? 3 : 0; k < text.size(); ++k) {
    const char c = text[k];
    const std::string_view rest = text.substr(k);
    if (c == '\n') ++line;
    switch (state) {
      case State::code: {
        if (is_high(c)) {
          return UnreadableNonAscii{line, "outside a string or comment (units and names go in comments or quotes)"};
        }
        if (in_value_word && !ends_word(c)) {  // quotes included: toml++ scans on to the word's end
          last = c;
          break;
        }
        if (in_value_word && c == ' ' && k + 1 < text.size() && text[k + 1] >= '0' && text[k + 1] <= '9' &&
            looks_like_date(text.substr(word_start, k - word_start))) {
          // A date, a space and a digit: toml++ reads on for a time of day, taking the character
          // after the digit unseen, whatever it is, and scanning from there to the word's end.
          if (k + 2 < text.size()) {
            if (is_high(text[k + 2])) return UnreadableNonAscii{line, "in a date-time"};
            if (text[k + 2] == '\n') ++line;
          }
          k = std::min(k + 2, text.size() - 1);
          last = text[k];
          break;
        }
        in_value_word = false;
        if (c == ' ' || c == '\t' || c == '\r') break;
        const bool opens_string = (c == '"' || c == '\'') &&
                                  (in_key ? (last == '\n' || last == '[' || last == '{' || last == ',' || last == '.')
                                          : (last == '=' || last == '[' || last == ','));
        if (opens_string) {
          if (rest.starts_with("\"\"\"")) { state = State::multi_basic; k += 2; }
          else if (rest.starts_with("'''")) { state = State::multi_literal; k += 2; }
          else state = c == '"' ? State::basic : State::literal;
          last = c;
          break;
        }
        if (c == '#') {
          state = State::comment;  // like a line break: it leaves `last` as it was
          break;
        }
        if (c == '\n') {
          // A new line of the document starts a key or a header; inside [ or { a line break
          // is only space between the parts.
          if (brackets.empty()) in_key = true, last = '\n';
          break;
        } else if (c == '=') in_key = false;
        else if (c == '[') {
          brackets.push_back(char(in_key ? Bracket::header : Bracket::array));
        } else if (c == '{') {
          brackets.push_back(char(Bracket::inline_table));
          in_key = true;
        } else if (c == ']' || c == '}') after_close();
        else if (c == ',') in_key = inner() == Bracket::inline_table;
        else if (!in_key && (last == '=' || last == '[' || last == ',')) in_value_word = true, word_start = k;
        last = c;
        break;
      }
      case State::comment:
        if (c == '\n') {
          state = State::code;
          if (brackets.empty()) in_key = true, last = '\n';
        }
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
