#include "sim/toml_bounds.h"

#include <vector>

#include <fmt/format.h>

#include "sim/input_error.h"
#include "sim/input_file.h"

namespace pheagle {

namespace {

// One pass over the text. "Key context" is where TOML expects a key: the
// start of a line outside any value, inside a [header], and after '{' or
// ',' in an inline table, up to '=' (or ']' for a header). There dots
// separate key parts; in values they are decimals and are not counted.
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& origin) : t_(text), origin_(origin) {}

  void run() {
    start_key();
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        newline();
        continue;
      }
      if (c == '#') {
        skip_comment();
        continue;
      }
      if (c == '"' || c == '\'') {
        skip_string(c);
        continue;
      }
      if (in_key_) key_char(c);
      else value_char(c);
      advance();
    }
  }

 private:
  void fail(const std::string& what, const std::string& expected, const std::string& found) {
    throw InputError(SourcePlace{origin_, line_, col_}, what, expected, found);
  }
  void advance() {
    ++i_;
    ++col_;
    if (col_ > static_cast<int>(kMaxTomlLineChars))
      fail("TOML line", fmt::format("at most {} characters", kMaxTomlLineChars), "a longer line");
  }
  void newline() {
    ++i_;
    ++line_;
    col_ = 1;
    // A new line starts a key unless a multi-line array or inline table is open.
    if (stack_.empty()) start_key();
    else if (stack_.back() == '[') in_key_ = false;
  }
  void start_key() {
    in_key_ = true;
    key_parts_ = 1;
    key_chars_ = 0;
  }
  void count_key_char() {
    if (++key_chars_ > kMaxTomlKeyChars)
      fail("TOML key", fmt::format("a key of at most {} characters", kMaxTomlKeyChars), "a longer one");
  }
  void key_char(char c) {
    if (c == '=') {
      in_key_ = false;
      return;
    }
    if (c == '[' && key_chars_ == 0 && stack_.empty()) return;  // a [header] or [[array]] header
    if (c == ']' && stack_.empty()) {
      in_key_ = false;  // the header ends; a comment or nothing follows
      return;
    }
    if (c == '}') {  // an empty inline table, or a trailing comma
      close_nesting();
      in_key_ = false;
      return;
    }
    if (c == ' ' || c == '\t' || c == '\r') return;
    if (c == '.') {
      if (++key_parts_ > kMaxTomlKeyParts)
        fail("TOML key", fmt::format("at most {} dotted parts", kMaxTomlKeyParts),
             fmt::format("more than {}", kMaxTomlKeyParts));
    }
    count_key_char();
  }
  void value_char(char c) {
    if (c == '[' || c == '{') {
      stack_.push_back(c);
      if (stack_.size() > kMaxTomlNesting)
        fail("TOML value", fmt::format("arrays and inline tables nested at most {} deep", kMaxTomlNesting),
             "deeper nesting");
      if (c == '{') start_key();
      return;
    }
    if (c == ']' || c == '}') {
      close_nesting();
      return;
    }
    if (c == ',' && !stack_.empty() && stack_.back() == '{') start_key();
  }
  void close_nesting() {
    if (!stack_.empty()) stack_.pop_back();  // unbalanced: toml++ reports it
  }
  void skip_comment() {
    while (i_ < t_.size() && t_[i_] != '\n') advance();
  }
  // Skips a string of any of TOML's four forms; in a key its characters
  // count toward the key's length.
  void skip_string(char q) {
    const bool multi = t_.substr(i_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
    const std::string_view end = multi ? (q == '"' ? "\"\"\"" : "'''") : std::string_view(&q, 1);
    for (std::size_t k = 0; k < (multi ? 3u : 1u); ++k) advance();
    while (i_ < t_.size()) {
      if (t_.substr(i_, end.size()) == end) {
        for (std::size_t k = 0; k < end.size(); ++k) advance();
        return;
      }
      if (q == '"' && t_[i_] == '\\' && i_ + 1 < t_.size()) advance();  // an escape: skip what it escapes
      if (t_[i_] == '\n') {
        if (!multi) return;  // unterminated: toml++ reports it
        ++i_;
        ++line_;
        col_ = 1;
        continue;
      }
      if (in_key_) count_key_char();
      advance();
    }
  }

  std::string_view t_;
  const std::string& origin_;
  std::size_t i_ = 0;
  int line_ = 1, col_ = 1;
  bool in_key_ = true;
  std::size_t key_parts_ = 1, key_chars_ = 0;
  std::vector<char> stack_;  // open '[' (array) and '{' (inline table)
};

}  // namespace

void check_toml_bounds(std::string_view text, const std::string& origin) {
  if (text.size() > kMaxTomlInputBytes)
    throw InputError(SourcePlace{origin, 0, 0}, "TOML text", fmt::format("at most {} bytes", kMaxTomlInputBytes),
                     fmt::format("{} bytes", text.size()));
  Scanner(text, origin).run();
}

}  // namespace pheagle
