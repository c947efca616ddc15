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
#include <sstream>

#include "macrocrash/output/atomic_file.hpp"
#include "macrocrash/output/svg_plot.hpp"
#include "macrocrash/validation/axial_validation.hpp"

namespace macrocrash::app {
namespace {

struct PlotArgs {
  std::vector<std::string> dirs, labels;
  std::string x, y, output, title, x_label, y_label;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

int plot(const PlotArgs& a) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"};
  output::Plot p;
  p.title = a.title;
  p.x_label = a.x_label.empty() ? a.x : a.x_label;
  p.y_label = a.y_label.empty() ? a.y : a.y_label;
  const auto xs = split(a.x), ys = split(a.y);
  if (xs.empty() || ys.empty()) {
    std::cerr << "command line: --x and --y each need a column\n";
    return 2;
  }
  for (std::size_t k = 0; k < a.dirs.size(); ++k) {
    const std::string file = a.dirs[k] + "/history.csv";
    if (!std::filesystem::is_regular_file(file)) {
      std::cerr << file << ": no history (run the model with -o " << a.dirs[k] << ")\n";
      return 2;
    }
    const auto header = validation::read_csv_header(file);
    for (const auto* cols : {&xs, &ys})
      for (const auto& c : *cols)
        if (std::find(header.begin(), header.end(), c) == header.end()) {
          std::cerr << file << ":1: " << c << ": no such column\n";
          return 2;
        }
    output::PlotSeries s;
    s.name = k < a.labels.size() ? a.labels[k] : a.dirs[k];
    s.colour = colours[k % 5];
    auto magnitude = [](const validation::CsvRow& row, const std::vector<std::string>& cols) {
      double sum = 0;
      for (const auto& c : cols) {
        const double v = std::stod(row.at(c));
        sum += v * v;
      }
      return cols.size() == 1 ? std::stod(row.at(cols[0])) : std::sqrt(sum);
    };
    // A row cut short or a value that is no number (a history truncated by a full disk) is
    // bad input, named by its line, not an abort.
    std::size_t line = 1;
    for (const auto& row : validation::read_csv(file)) {
      ++line;
      try {
        s.points.emplace_back(magnitude(row, xs), magnitude(row, ys));
      } catch (const std::exception&) {
        std::cerr << file << ":" << line << ": " << a.x << " / " << a.y
                  << ": the row is short or holds a value that is not a number\n";
        return 2;
      }
    }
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
  cmd->add_option("RESULTS", args->dirs, "results folders (each with its history.csv)")->required();
  cmd->add_option("--x", args->x, "x column, or a comma list for their vector magnitude")
      ->required();
  cmd->add_option("--y", args->y, "y column, or a comma list for their vector magnitude")
      ->required();
  cmd->add_option("-o,--output", args->output, "the SVG file to write")->required();
  cmd->add_option("--labels", args->labels, "one legend label per results folder")->delimiter(',');
  cmd->add_option("--title", args->title, "plot title");
  cmd->add_option("--x-label", args->x_label, "x axis label (default: the column)");
  cmd->add_option("--y-label", args->y_label, "y axis label (default: the column)");
  cmd->callback([args, &exit_code] { exit_code = plot(*args); });
}

}  // namespace macrocrash::app
