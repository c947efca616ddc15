// The `macrocrash report` subcommand: the crash report (one self-contained HTML file) of a
// results folder.
#pragma once

#include <CLI/CLI.hpp>

namespace macrocrash::app {
void add_report_command(CLI::App& app, int& exit_code);
}
