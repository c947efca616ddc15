// SVG line plots; see svg_plot.hpp.
#include "macrocrash/output/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace macrocrash::output {

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

namespace {

constexpr double kWidth = 640, kHeight = 400;
constexpr double kLeft = 70, kRight = 20, kTop = 40, kBottom = 55;

}  // namespace

std::vector<double> nice_ticks(double low, double high, int target) {
  if (!(high > low)) high = low + 1;
  const double raw = (high - low) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double step = (normalised <= 1   ? 1
                       : normalised <= 2 ? 2
                       : normalised <= 5 ? 5
                                         : 10) *
                      magnitude;
  // A thousandth of a step over a tick is round-off of the data (a run's last row a step past
  // its end time), not a reason for another tick: the curve then ends 0.1 % of a step outside.
  const long first = long(std::floor(low / step + 1e-3));
  const long last = long(std::ceil(high / step - 1e-3));
  std::vector<double> ticks;
  for (long i = first; i <= last; ++i) ticks.push_back(std::abs(i) == 0 ? 0.0 : double(i) * step);
  return ticks;
}

std::vector<PlotSeries> stacked_series(const std::vector<PlotSeries>& series) {
  std::size_t n = series.empty() ? 0 : series.front().points.size();
  for (const auto& s : series) n = std::min(n, s.points.size());
  std::vector<PlotSeries> out = series;
  std::vector<double> sum(n, 0.0);
  for (auto& s : out) {
    s.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.points[i].second)) sum[i] += s.points[i].second;
      s.points[i].second = sum[i];
    }
  }
  return out;
}

std::string line_plot_svg(const Plot& given) {
  Plot stacked_plot;
  if (given.stacked) {
    stacked_plot = given;
    stacked_plot.series = stacked_series(given.series);
  }
  const Plot& plot = given.stacked ? stacked_plot : given;
  double x_min = 0, x_max = -std::numeric_limits<double>::infinity();
  double y_min = 0, y_max = -std::numeric_limits<double>::infinity();
  for (const auto& s : plot.series)
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  if (!std::isfinite(x_max)) throw std::invalid_argument("plot without a finite point");
  const auto x_ticks = nice_ticks(x_min, x_max);
  const auto y_ticks = nice_ticks(y_min, y_max);
  const double x0 = x_ticks.front(), x1 = x_ticks.back();
  const double y0 = y_ticks.front(), y1 = y_ticks.back();
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * plot_w; };
  auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * plot_h; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{3}</text>\n",
      kWidth, kHeight, kWidth / 2, xml_escaped(plot.title));
  for (double t : x_ticks)
    svg += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4:g}</text>\n",
        px(t), kTop, kTop + plot_h, kTop + plot_h + 16, t);
  for (double t : y_ticks)
    svg += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5:g}</text>\n",
        kLeft, py(t), kLeft + plot_w, kLeft - 6, py(t) + 4, t);
  svg += fmt::format(
      "<rect x=\"{0}\" y=\"{1}\" width=\"{2}\" height=\"{3}\" fill=\"none\" stroke=\"black\"/>\n"
      "<text x=\"{4}\" y=\"{5}\" text-anchor=\"middle\">{6}</text>\n"
      "<text x=\"16\" y=\"{7}\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
      "{7})\">{8}</text>\n",
      kLeft, kTop, plot_w, plot_h, kLeft + plot_w / 2, kHeight - 12, xml_escaped(plot.x_label),
      kTop + plot_h / 2, xml_escaped(plot.y_label));
  double legend_y = kTop + 16;
  auto coordinates = [&](const std::vector<std::pair<double, double>>& points) {
    std::string text;
    for (const auto& [x, y] : points)
      if (std::isfinite(x) && std::isfinite(y)) text += fmt::format("{:.2f},{:.2f} ", px(x), py(y));
    if (!text.empty()) text.pop_back();
    return text;
  };
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* dash = s.dashed ? " stroke-dasharray=\"6 4\"" : "";
    if (plot.stacked) {
      // The area between this series' top edge and the one below it (the x axis for the first).
      auto below = k > 0 ? plot.series[k - 1].points : s.points;
      if (k == 0)
        for (auto& p : below) p.second = 0;
      std::reverse(below.begin(), below.end());
      svg += fmt::format(
          "<polygon fill=\"{0}\" fill-opacity=\"0.55\" stroke=\"{0}\" stroke-width=\"1\" "
          "points=\"{1} {2}\"/>\n",
          xml_escaped(s.colour), coordinates(s.points), coordinates(below));
      svg += fmt::format(
          "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"30\" height=\"10\" fill=\"{}\" "
          "fill-opacity=\"0.55\"/>",
          kLeft + plot_w - 190, legend_y - 5, xml_escaped(s.colour));
    } else if (s.markers) {
      for (const auto& [x, y] : s.points)
        if (std::isfinite(x) && std::isfinite(y))
          svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", px(x),
                             py(y), xml_escaped(s.colour));
      svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>",
                         kLeft + plot_w - 175, legend_y, xml_escaped(s.colour));
    } else {
      svg += fmt::format(
          "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"{} points=\"{}\"/>\n",
          xml_escaped(s.colour), dash, coordinates(s.points));
      svg += fmt::format(
          "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"{3}\" "
          "stroke-width=\"1.5\"{4}/>",
          kLeft + plot_w - 190, legend_y, kLeft + plot_w - 160, xml_escaped(s.colour), dash);
    }
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", kLeft + plot_w - 154,
                       legend_y + 4, xml_escaped(s.name));
    legend_y += 18;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace macrocrash::output
