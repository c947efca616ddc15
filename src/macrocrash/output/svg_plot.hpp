// Line plots as standalone SVG text (axes with round-number ticks, one polyline per series,
// legend), so that reports can show curves without a plotting program; a stacked-area mode
// shows how a total splits into parts (energy per part). Output only: it draws what it is
// given and computes nothing about the data but the stacking.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace macrocrash::output {

struct PlotSeries {
  std::string name;
  std::string colour;  // SVG colour, e.g. "#1f77b4"
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
  bool markers = false;  // a scatter: a dot at each point and no line between them
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  // Each series an area on top of the ones before it (the top edge is their running sum);
  // the series share their x values point by point (stacked_series).
  bool stacked = false;
};

// The top edges of stacked areas: series k's y is the sum of series 0..k at the same point
// (non-finite values count as 0); every series is cut to the shortest one's length.
std::vector<PlotSeries> stacked_series(const std::vector<PlotSeries>& series);

// Round-number tick values covering [low, high] with about `target` intervals (steps of 1, 2
// or 5 times a power of ten; the first and last tick enclose the range).
std::vector<double> nice_ticks(double low, double high, int target = 6);

// Text made safe inside XML or HTML elements and attribute values (& < > " escaped).
std::string xml_escaped(const std::string& text);

// Throws std::invalid_argument when no series has a finite point.
std::string line_plot_svg(const Plot& plot);

}  // namespace macrocrash::output
