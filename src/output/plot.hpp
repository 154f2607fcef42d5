// Line and scatter plots as PNG through gnuplot (pngcairo): a small value description of a figure,
// rendered in a temporary folder and copied into place atomically.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tpdnet {

struct PlotSeries {
  std::string title;
  std::vector<std::pair<double, double>> points;
  std::string style = "linespoints lw 2 pt 7";  // a gnuplot "with" clause
};

struct LinePlot {
  std::string title;
  std::string x_label;  // with units
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  bool y_from_zero = true;
  bool x_tight = false;  // x range exactly the data's
  std::vector<PlotSeries> series;
};

// Throws tpdnet::Error when gnuplot is missing or fails.
void write_line_plot_png(const LinePlot& plot, const std::filesystem::path& path);

// Discs at (x, y) of radius r coloured by a value (a temperature field of a bed slice).
struct DiscPlot {
  std::string title;
  std::string x_label, y_label, colour_label;
  std::vector<std::array<double, 4>> discs;  // x, y, r, value
};
void write_disc_plot_png(const DiscPlot& plot, const std::filesystem::path& path);

}  // namespace tpdnet
