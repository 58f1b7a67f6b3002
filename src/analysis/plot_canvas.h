#pragma once
// Internal to the plot_*.cpp files: one PLplot stream per file, opened for
// the file's format and closed by the destructor, plus the drawing helpers
// the three kinds of plot share.
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace pheagle::analysis::plotting {

// Colour map 0 indices: 0 background (white), 1 ink (black), 2 grid (light
// grey), 3.. the series palette.
constexpr int kInk = 1;
constexpr int kGrid = 2;
int series_colour(std::size_t i);  // cycles through the palette
int series_style(std::size_t i);   // PLplot line style 1..8, changes every palette cycle

struct Range {
  double lo = 0.0, hi = 1.0;
};
// Range of the finite values in all vectors, padded by `pad` of the span
// (a flat or empty range is widened to +-1).
Range range_of(const std::vector<const std::vector<double>*>& data, double pad = 0.05);

// PLplot treats '#' as its escape character; user text is shown literally.
std::string literal(const std::string& text);

class Canvas {
 public:
  // Throws InputError for an unknown extension or an unwritable path.
  Canvas(const std::filesystem::path& file, int width_px, int height_px);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // A panel at normalized page coordinates; log_x: the x data are log10 values.
  // Labels are shown literally (see literal()); UTF-8 (e.g. "γ²") renders.
  // x_numbers: tick labels on the x axis (only the bottom panel of a stack).
  void panel(double x0, double x1, double y0, double y1, Range x, Range y, bool log_x,
             const std::string& x_label, const std::string& y_label, const std::string& title,
             bool x_numbers = true);
  void line(const std::vector<double>& x, const std::vector<double>& y, int colour, int style,
            double width);
  // Markers drawn as a text glyph (UTF-8, e.g. "×" for poles, "○" for zeros).
  void points(const std::vector<double>& x, const std::vector<double>& y, int colour,
              const std::string& glyph, double scale);
  // Text at data coordinates (x, y), horizontal; just 0 = left end at x, 1 = right end.
  void text(double x, double y, const std::string& text, int colour, double just, double scale);
  struct LegendEntry {
    std::string text;
    int colour;
    int style;          // line style 1..8, or 0 for a marker entry
    std::string glyph;  // marker entries
  };
  enum class Corner { TopRight, BottomRight, BottomLeft, TopLeft };
  void legend(const std::vector<LegendEntry>& entries, Corner corner = Corner::TopRight);
  // The corner whose quarter-size box of the panel holds the fewest data
  // points, so the legend hides as little data as it can (ties: top right).
  static Corner least_crowded_corner(const std::vector<const std::vector<double>*>& xs,
                                     const std::vector<const std::vector<double>*>& ys, Range x,
                                     Range y);

 private:
  std::unique_lock<std::mutex> lock_;
};

}  // namespace pheagle::analysis::plotting
