// `macrocrash section FILE [--crush L] [--velocity V] [--mass M] [--length L] [--json P|-]
// [--csv P]`: reads a section file, analyses it and prints or writes the results.
#include "macrocrash/app/section_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/core/json_text.hpp"
#include "macrocrash/core/units.hpp"
#include "macrocrash/output/atomic_file.hpp"
#include "macrocrash/section/analysis.hpp"
#include "macrocrash/section/section_reader.hpp"
#include "macrocrash/section/section_report.hpp"

namespace macrocrash::app {
namespace {

struct SectionArgs {
  std::string file, crush, velocity, mass, length, json, csv;
  int curve_points = 1000;
};

constexpr double kLongestCrush = 1e5;  // mm

double option_value(const std::string& text, units::Dimension d, const char* name) {
  try {
    const double v = units::parse_as(text, d);
    if (!(v > 0)) throw units::UnitError{"must be positive"};
    return v;
  } catch (const units::UnitError& e) {
    throw InputError{"command line", 0, 0, name, e.message};
  }
}

int run_section(const SectionArgs& a) {
  int section_line = 0, section_column = 0;
  try {
    auto input = section::read_section_file(a.file);
    section_line = input.line;
    section_column = input.column;
    section::AnalysisOptions opt;
    if (!a.crush.empty()) {
      opt.crush = option_value(a.crush, units::kLength, "--crush");
      // A crash member crushes over its length, a few metres: 1e9 mm took over a minute to
      // find nothing a member can do.
      if (*opt.crush > kLongestCrush)
        throw InputError{
            "command line", 0, 0, "--crush",
            fmt::format("at most {:g} mm (100 m, longer than any member)", kLongestCrush)};
    }
    if (!a.velocity.empty()) {
      opt.velocity = option_value(a.velocity, units::kVelocity, "--velocity");
      // As a model's velocities are bounded (model_reader.cpp): beyond a crash or a bullet.
      if (*opt.velocity > 1e4)
        throw InputError{"command line", 0, 0, "--velocity",
                         "at most 10000 m/s (beyond a crash or a bullet)"};
    }
    if (!a.mass.empty()) opt.mass = option_value(a.mass, units::kMass, "--mass");
    opt.length = input.length;
    if (!a.length.empty()) opt.length = option_value(a.length, units::kLength, "--length");
    if (opt.mass && !opt.velocity)
      throw InputError{"command line", 0, 0, "--mass", "a striking mass needs --velocity"};
    if (!a.csv.empty() && !opt.crush)
      throw InputError{"command line", 0, 0, "--csv", "the force-crush curve needs --crush"};
    opt.curve_points = a.csv.empty() ? 0 : a.curve_points;
    if (a.csv == "-" && a.json == "-")
      throw InputError{"command line", 0, 0, "--csv",
                       "'-' (standard output) is taken by --json -: write one of them to a file"};
    if (input.spec.name.empty()) input.spec.name = a.file;
    const auto result = section::analyse(input.spec, input.material, opt);
    std::vector<output::FileContent> files;
    // "-" is standard output, as for --json (it wrote a file named "-").
    if (!a.csv.empty() && a.csv != "-") files.push_back({a.csv, section::curve_csv(result)});
    if (!a.json.empty() && a.json != "-")
      files.push_back({a.json, json_text(section::to_json(result)) + "\n"});
    try {
      output::write_files_atomically(files);
    } catch (const std::runtime_error& e) {
      std::cerr << "command line: " << e.what() << "\n";  // an unwritable path is bad input
      return 2;
    }
    if (a.json == "-")
      std::cout << json_text(section::to_json(result)) << "\n";
    else if (a.csv == "-")
      std::cout << section::curve_csv(result);
    else
      std::cout << section::text_report(result);
    return 0;
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const section::GeometryError& e) {
    // At the section map, under its own key once ("section.section" before).
    std::cerr << InputError{a.file, section_line, section_column,
                            e.where == "section" || e.where.empty() ? "section"
                                                                    : "section." + e.where,
                            e.message}
                     .what()
              << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "macrocrash section: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_section_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SectionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "section", "Axial crush analysis of a thin-walled cross-section (Superfolding Elements)");
  cmd->add_option("FILE", args->file, "section file (YAML with section: and material:)")
      ->required();
  cmd->add_option("--crush", args->crush,
                  "crush distance for energy, lobes and the curve (e.g. 150mm)");
  cmd->add_option("--velocity", args->velocity,
                  "impact velocity for strain-rate effects (e.g. 10m/s)");
  cmd->add_option("--mass", args->mass, "striking mass; with --velocity gives the stop distance");
  cmd->add_option("--length", args->length, "member length for the global buckling checks");
  cmd->add_option("--json", args->json, "write the results as JSON to PATH, or '-' for stdout");
  cmd->add_option(
      "--csv", args->csv,
      "write the force-crush curve (crush_mm,force_kN,energy_kJ) to PATH, or '-' for stdout");
  cmd->add_option("--curve-points", args->curve_points, "points of the force-crush curve")
      ->check(CLI::Range(2, 1000000));
  cmd->callback([args, &exit_code] { exit_code = run_section(*args); });
}

}  // namespace macrocrash::app
