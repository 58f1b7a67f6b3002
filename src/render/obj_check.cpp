#include "render/obj_check.h"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle {

namespace {

struct Token {
  std::string_view text;
  int column;  // 1-based
};

std::vector<Token> split_words(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return out;
}

// Counts of v, vt, vn: in the whole file (for positive indices) and so far
// (for negative, relative ones).
struct Counts {
  std::size_t v = 0, vt = 0, vn = 0;
};

Counts count_all(std::string_view text) {
  Counts c;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.starts_with("v ") || line.starts_with("v\t")) ++c.v;
    else if (line.starts_with("vt ") || line.starts_with("vt\t")) ++c.vt;
    else if (line.starts_with("vn ") || line.starts_with("vn\t")) ++c.vn;
    pos = end + 1;
  }
  return c;
}

class Checker {
 public:
  Checker(std::string_view text, const std::string& file) : text_(text), file_(file), total_(count_all(text)) {}

  void run() {
    if (total_.v > kMaxObjVertices)
      fail(0, 0, "vertex count", fmt::format("at most {} v lines", kMaxObjVertices), std::to_string(total_.v));
    std::size_t pos = 0;
    while (pos < text_.size()) {
      std::size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      ++line_no_;
      line(text_.substr(pos, end - pos));
      pos = end + 1;
    }
  }

 private:
  [[noreturn]] void fail(int line, int col, const std::string& what, const std::string& expected,
                         std::string_view found) {
    throw InputError(SourcePlace{file_, line, col}, what, expected, std::string(found));
  }

  void line(std::string_view l) {
    const std::vector<Token> w = split_words(l);
    if (w.empty() || w[0].text.front() == '#') return;
    if (w[0].text == "v") return vertex(w);
    if (w[0].text == "vt") ++seen_.vt;
    if (w[0].text == "vn") ++seen_.vn;
    if (w[0].text == "f") face(w);
  }

  void vertex(const std::vector<Token>& w) {
    ++seen_.v;
    if (w.size() < 4) fail(line_no_, w[0].column, "vertex", "x y z (and optionally r g b)", "fewer numbers");
    for (std::size_t k = 1; k < w.size() && k <= 6; ++k) {
      double x = 0;
      const auto [p, ec] = std::from_chars(w[k].text.data(), w[k].text.data() + w[k].text.size(), x);
      if (ec != std::errc() || p != w[k].text.data() + w[k].text.size() || !std::isfinite(x) ||
          std::fabs(x) > kMaxObjCoordinate_ft)
        fail(line_no_, w[k].column, "vertex coordinate",
             fmt::format("a finite number within +-{:g} ft", kMaxObjCoordinate_ft), w[k].text);
    }
  }

  void face(const std::vector<Token>& w) {
    if (++faces_ > kMaxObjFaces)
      fail(line_no_, 1, "face count", fmt::format("at most {} f lines", kMaxObjFaces), "more");
    const std::size_t n = w.size() - 1;
    if (n < 3 || n > kMaxObjFaceVertices)
      fail(line_no_, w[0].column, "face", fmt::format("3 to {} vertices", kMaxObjFaceVertices), std::to_string(n));
    for (std::size_t k = 1; k < w.size(); ++k) element(w[k]);
  }

  // "v", "v/vt", "v//vn" or "v/vt/vn".
  void element(const Token& t) {
    std::string_view rest = t.text;
    const char* names[3] = {"vertex", "texture coordinate", "normal"};
    const std::size_t seen[3] = {seen_.v, seen_.vt, seen_.vn};
    const std::size_t total[3] = {total_.v, total_.vt, total_.vn};
    for (int part = 0; part < 3; ++part) {
      const std::size_t slash = rest.find('/');
      const std::string_view s = rest.substr(0, slash);
      if (!(part > 0 && s.empty())) index(s, names[part], seen[part], total[part], t);
      if (slash == std::string_view::npos) return;
      rest.remove_prefix(slash + 1);
    }
    fail(line_no_, t.column, "face element", "v, v/vt, v//vn or v/vt/vn", t.text);
  }

  void index(std::string_view s, const char* name, std::size_t seen, std::size_t total, const Token& t) {
    long long i = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
    const bool number = !s.empty() && ec == std::errc() && p == s.data() + s.size();
    const bool ok = number && i != 0 &&
                    (i > 0 ? static_cast<unsigned long long>(i) <= total
                           : static_cast<unsigned long long>(-(i + 1)) < seen);
    if (!ok)
      fail(line_no_, t.column, std::string("face ") + name + " index",
           fmt::format("1 to {} (the {} count of the file) or -1 to -{} (relative)", total, name, seen), t.text);
  }

  std::string_view text_;
  const std::string& file_;
  Counts total_, seen_;
  std::size_t faces_ = 0;
  int line_no_ = 0;
};

}  // namespace

void check_obj_text(std::string_view text, const std::string& file) { Checker(text, file).run(); }

}  // namespace pheagle
