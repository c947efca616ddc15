// `macrocrash report RESULTS_DIR [-o report.html]`: writes the crash report of a results folder
// of `macrocrash run` (default RESULTS_DIR/report.html), atomically. A folder that is not a
// results folder is one line `RESULTS_DIR: ...` (or `RESULTS_DIR/FILE[:LINE]: ...` naming the
// damaged file), exit 2, and nothing written. The 3-D view
// inlines Debian's three.js (libjs-three); without it the report is still written, without
// that view, and one line on stderr says so.
#include "macrocrash/app/report_command.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "macrocrash/output/atomic_file.hpp"
#include "macrocrash/output/report.hpp"

namespace macrocrash::app {
namespace {

// Where libjs-three puts the library; MACROCRASH_THREE_JS points elsewhere (the tests use it
// to check the report without it).
constexpr const char* kThreeJs = "/usr/share/javascript/three/three.min.js";

struct ReportArgs {
  std::string dir, output;
};

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  return s.str();
}

int report(const ReportArgs& a) {
  const std::string out = a.output.empty() ? a.dir + "/report.html" : a.output;
  // An HTML name only: "-o RESULTS/history.csv" replaced the run's own history with the report,
  // after which neither report nor plot could read the folder.
  if (!output::has_extension(out, {".html", ".htm"})) {
    std::cerr << "command line: -o: '" << out
              << "' is not an .html file (the report is one HTML page)\n";
    return 2;
  }
  const char* env = std::getenv("MACROCRASH_THREE_JS");
  const std::filesystem::path three = env && *env ? env : kThreeJs;
  output::ReportOptions options;
  options.three_js = read_all(three);
  // The package's OrbitControls (a script on the global THREE) beside the library.
  if (!options.three_js.empty())
    options.orbit_controls_js =
        read_all(three.parent_path() / "examples/js/controls/OrbitControls.js");
  std::string html;
  try {
    html = output::report_html(a.dir, options);
  } catch (const output::ReportInputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    std::cerr << "command line: -o: no directory '" << parent.string() << "'\n";
    return 2;
  }
  try {
    output::write_file_atomically(out, html);
  } catch (const std::runtime_error& e) {
    // An output that cannot be written (no permission) is the command line's.
    std::cerr << out << ": " << e.what() << "\n";
    return 2;
  }
  if (options.three_js.empty())
    std::cerr << "macrocrash report: note: no three.js at " << three.string()
              << " (apt-get install libjs-three): the report has no 3-D view\n";
  std::cout << "report in " << out << "\n";
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Crash report (one self-contained HTML file) of a results folder");
  cmd->add_option("RESULTS_DIR", args->dir, "results folder of macrocrash run")->required();
  cmd->add_option("-o,--output", args->output, "the HTML file (default RESULTS_DIR/report.html)");
  cmd->callback([args, &exit_code] { exit_code = report(*args); });
}

}  // namespace macrocrash::app
