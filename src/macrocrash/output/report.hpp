// The crash report (`macrocrash report`): one self-contained HTML file, built from a results
// folder of `macrocrash run` (summary.json, history.csv, states.pvd + states/*.vtu), that an
// engineer opens without network access: the run's status, the crash-pulse figures, tables of
// walls, barriers, bodies, parts and joints, inline SVG plots of what the history holds, the
// deformed structure every 10 ms from the top and the side, and a 3-D view with a time slider
// (three.js inlined). Only what the folder has data for is shown, so it works for any run.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace macrocrash::output {

// One state of states/state_NNNN.vtu, as far as drawing needs it.
struct VtuState {
  std::vector<std::array<double, 3>> points;  // current positions, mm
  std::vector<std::array<int, 2>> segments;   // point indices; a cell of n points gives n - 1
};
// Reads the ASCII UnstructuredGrid our StateWriter writes (any cell of two or more points is
// drawn as a polyline). Throws std::runtime_error saying what is wrong.
VtuState parse_vtu(const std::string& text);

struct StateFile {
  double time_ms = 0;
  std::string file;  // relative to the results folder
};
// The DataSet entries of states.pvd in their order. Throws std::runtime_error.
std::vector<StateFile> parse_pvd(const std::string& text);

// The states drawn as frames: for each of 0, interval, 2 interval, ... the state nearest to it,
// and the last state, each state once, in time order; a target more than half an interval past
// the last state is left out (so a run of 67 ms with states every 5 ms gets 0, 10, ..., 60 and
// 67, nearest to 70, once).
std::vector<std::size_t> frames_every(const std::vector<double>& times_ms, double interval_ms);

// The frames' interval for a run whose last state is at last_ms: 10 ms (the seed's Fig. 20),
// or for a run shorter than 30 ms the largest of 5, 2, 1, 0.5, 0.2 ... ms that still gives
// three intervals, so that a short run shows a few frames and not t = 0 alone.
double frame_interval(double last_ms);

// The folder is not a results folder, or one of its files cannot be read: the message is the
// whole line, starting with the folder or with the file and line that is wrong.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportOptions {
  // The text of three.min.js (a global THREE) and of its OrbitControls; an empty library
  // leaves the 3-D view out with a note saying why, an empty OrbitControls keeps the view
  // and its slider without mouse orbiting.
  std::string three_js, orbit_controls_js;
};

// Throws ReportInputError.
std::string report_html(const std::string& dir, const ReportOptions& options);

}  // namespace macrocrash::output
