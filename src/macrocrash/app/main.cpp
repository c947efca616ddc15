// The `macrocrash` executable: one program, one subcommand per capability.
#include <CLI/CLI.hpp>
#include <iostream>

#include "macrocrash/app/plot_command.hpp"
#include "macrocrash/app/report_command.hpp"
#include "macrocrash/app/run_command.hpp"
#include "macrocrash/app/section_command.hpp"
#include "macrocrash/app/validate_command.hpp"
#include "macrocrash/core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MacroCrash: crash analysis of thin-walled structures by the macro element method"};
  app.set_version_flag("--version", std::string("macrocrash ") + macrocrash::kVersion);
  app.require_subcommand(1);
  int exit_code = 0;
  macrocrash::app::add_section_command(app, exit_code);
  macrocrash::app::add_validate_command(app, exit_code);
  macrocrash::app::add_run_command(app, exit_code);
  macrocrash::app::add_plot_command(app, exit_code);
  macrocrash::app::add_report_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line, exit 2 (bad input), named as the options our commands check themselves.
    std::cerr << "command line: " << e.what() << "\n";
    return 2;
  }
  return exit_code;
}
