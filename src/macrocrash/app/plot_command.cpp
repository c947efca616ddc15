// `macrocrash plot RESULTS... --x COLUMNS --y COLUMNS -o FILE.svg`: one curve per results
// folder (its history.csv), y against x. A comma list of columns stands for the magnitude of
// the vector they make (node4_ux_mm,node4_uy_mm: the distance moved in the x-y plane), so that
// a push along a diagonal or a moment about a skew axis plots without arithmetic. Bad input
// (a folder without a history, a column it does not have) is one line naming the file and the
// column, exit 2, and no plot written.
#include "macrocrash/app/plot_command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "macrocrash/output/atomic_file.hpp"
#include "macrocrash/output/history_file.hpp"
#include "macrocrash/output/svg_plot.hpp"

namespace macrocrash::app {
namespace {

struct PlotArgs {
  std::vector<std::string> dirs, labels;
  bool labels_given = false;  // even with no label after it
  std::string x, y, output, title, x_label, y_label;
};

// The columns of a comma list; an empty name (a stray comma) is refused, not dropped, so that
// "--y kinetic_J," is not read as a magnitude of one column.
std::optional<std::vector<std::string>> columns_of(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  if (!list.empty() && list.back() == ',') out.emplace_back();
  if (out.empty() || std::find(out.begin(), out.end(), "") != out.end()) return std::nullopt;
  return out;
}

// A history column's unit: the suffix its name ends in (node4_vx_m_per_s: m_per_s), "" for a
// column of no unit (lobes, mode, energy_balance_error).
std::string unit_of(const std::string& column) {
  // Longest first: "_kN_mm" before "_mm" and "_kN".
  static const char* const units[] = {"m_per_s", "rad_per_ms", "kg_mm2", "kN_mm", "mm", "kN",
                                      "kJ",      "J",          "deg",    "ms",    "kg", "g"};
  for (const char* u : units) {
    const std::string suffix = std::string("_") + u;
    if (column.size() > suffix.size() && column.ends_with(suffix)) return u;
  }
  return "";
}

int plot(const PlotArgs& a) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"};
  output::Plot p;
  p.title = a.title;
  p.x_label = a.x_label.empty() ? a.x : a.x_label;
  p.y_label = a.y_label.empty() ? a.y : a.y_label;
  const auto xs = columns_of(a.x), ys = columns_of(a.y);
  if (!xs || !ys) {
    std::cerr << "command line: " << (xs ? "--y" : "--x") << ": '" << (xs ? a.y : a.x)
              << "' is not a column or a comma list of columns (an empty name in it)\n";
    return 2;
  }
  // A magnitude adds squares: of one quantity only (mm with m/s plotted a number of no unit).
  for (const auto& [option, cols] : {std::pair{"--x", &*xs}, std::pair{"--y", &*ys}})
    for (const auto& c : *cols)
      if (unit_of(c) != unit_of(cols->front())) {
        std::cerr << "command line: " << option << ": " << cols->front() << " and " << c
                  << " are in different units ('" << unit_of(cols->front()) << "', '" << unit_of(c)
                  << "'): a magnitude takes columns of one unit\n";
        return 2;
      }
  // An SVG name only: "-o RESULTS/history.csv" replaced the run's own history with the plot,
  // and "-o p.png" wrote SVG under a PNG's name.
  if (!output::has_extension(a.output, {".svg"})) {
    std::cerr << "command line: -o: '" << a.output << "' is not an .svg file (plot writes SVG)\n";
    return 2;
  }
  // CLI11 gives "--labels" with no value after it as one empty label.
  if (a.labels_given && std::all_of(a.labels.begin(), a.labels.end(),
                                    [](const std::string& l) { return l.empty(); })) {
    std::cerr << "command line: --labels: no label after it (one per results folder)\n";
    return 2;
  }
  if (a.labels_given && a.labels.size() != a.dirs.size()) {
    std::cerr << "command line: --labels: " << a.labels.size() << " label"
              << (a.labels.size() == 1 ? "" : "s") << " for " << a.dirs.size() << " results folder"
              << (a.dirs.size() == 1 ? "" : "s")
              << (a.dirs.empty() ? " (--labels took every name after it: put it after the "
                                   "folders, or give the labels as one comma list)"
                                 : "")
              << "\n";
    return 2;
  }
  if (a.dirs.empty()) {
    std::cerr << "command line: RESULTS: no results folder\n";
    return 2;
  }
  for (std::size_t k = 0; k < a.dirs.size(); ++k) {
    const std::string file = (std::filesystem::path(a.dirs[k]) / "history.csv").string();
    if (!std::filesystem::exists(file)) {
      std::cerr << file << ": no history (run the model with -o " << a.dirs[k] << ")\n";
      return 2;
    }
    output::HistoryTable history;
    try {
      history = output::read_history_file(file);
    } catch (const output::HistoryFileError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
    for (const auto* cols : {&*xs, &*ys})
      for (const auto& c : *cols)
        if (!history.has(c)) {
          std::cerr << file << ":1: " << c << ": no such column\n";
          return 2;
        }
    if (history.rows() == 0) {
      std::cerr << file << ": no rows (the header only): nothing to plot\n";
      return 2;
    }
    output::PlotSeries s;
    s.name = a.labels_given ? a.labels[k] : a.dirs[k];
    s.colour = colours[k % 5];
    auto magnitude = [&](const std::vector<std::string>& cols, std::size_t row) {
      if (cols.size() == 1) return history.at(cols[0])[row];  // keeps its sign
      double sum = 0;
      for (const auto& c : cols) sum += history.at(c)[row] * history.at(c)[row];
      return std::sqrt(sum);
    };
    for (std::size_t row = 0; row < history.rows(); ++row)
      s.points.emplace_back(magnitude(*xs, row), magnitude(*ys, row));
    p.series.push_back(std::move(s));
  }
  try {
    output::write_files_atomically({{a.output, output::line_plot_svg(p)}});
  } catch (const std::exception& e) {
    // An output that cannot be written (no such folder, no permission) is the command line's.
    std::cerr << a.output << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Line plot (SVG) of history columns of runs");
  // Not required here: when --labels took the folders, plot() says so (CLI11 would only say
  // "RESULTS is required").
  cmd->add_option("RESULTS", args->dirs, "results folders (each with its history.csv)");
  cmd->add_option("--x", args->x, "x column, or a comma list for their vector magnitude")
      ->required();
  cmd->add_option("--y", args->y, "y column, or a comma list for their vector magnitude")
      ->required();
  cmd->add_option("-o,--output", args->output, "the SVG file to write")->required();
  // Zero values allowed: with one required, CLI11 takes the next argument whatever it is, and
  // "--labels -o p.svg" lost -o (plot() refuses the empty list).
  cmd->add_option("--labels", args->labels, "one legend label per results folder")
      ->delimiter(',')
      ->expected(0, CLI::detail::expected_max_vector_size);
  cmd->add_option("--title", args->title, "plot title");
  cmd->add_option("--x-label", args->x_label, "x axis label (default: the column)");
  cmd->add_option("--y-label", args->y_label, "y axis label (default: the column)");
  cmd->callback([args, cmd, &exit_code] {
    args->labels_given = cmd->count("--labels") > 0;
    exit_code = plot(*args);
  });
}

}  // namespace macrocrash::app
