#pragma once
// The text of an SVG figure (PLplot's svg driver keeps text as <text>
// elements), for tests that check titles, labels and legends of plots.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace pheagle::testing {

// The SVG's text content, character references decoded, one string per <text>.
inline std::vector<std::string> svg_texts(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  std::vector<std::string> out;
  const std::regex text_re("<text[^>]*>([\\s\\S]*?)</text>");
  const std::regex tag_re("<[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_re); it != std::sregex_iterator();
       ++it) {
    const std::string inner = std::regex_replace((*it)[1].str(), tag_re, "");
    std::string decoded;
    for (std::size_t i = 0; i < inner.size(); ++i) {
      if (inner.compare(i, 3, "&#x") == 0) {
        const auto end = inner.find(';', i);
        const unsigned long cp = std::stoul(inner.substr(i + 3, end - i - 3), nullptr, 16);
        if (cp < 0x80) {
          decoded += static_cast<char>(cp);
        } else {
          decoded += '?';  // non-ASCII: enough for these checks
        }
        i = end;
      } else {
        decoded += inner[i];
      }
    }
    out.push_back(decoded);
  }
  return out;
}

inline bool has_text(const std::vector<std::string>& texts, const std::string& s) {
  for (const auto& t : texts) {
    if (t.find(s) != std::string::npos) return true;
  }
  return false;
}

}  // namespace pheagle::testing
