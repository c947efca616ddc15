// The crash report; see report.hpp. The HTML carries its own small scripts: the 3-D view, and
// a self-check that, once the page has loaded, counts what each plot, frame and the 3-D canvas
// drew and the errors the page raised, into <pre id="report-selfcheck"> (the browser test reads
// it; an engineer never sees it).
#include "macrocrash/output/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "macrocrash/core/json_text.hpp"
#include "macrocrash/output/history_file.hpp"
#include "macrocrash/output/svg_plot.hpp"

namespace macrocrash::output {
namespace {

using nlohmann::json;
constexpr double kFrameInterval = 10;  // ms, as the seed's Fig. 20, for runs long enough

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// The text of a file of the results folder, or nothing when there is none; a file that is
// there but cannot be read (a directory of its name, no permission) is bad input.
std::optional<std::string> read_text(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  if (std::filesystem::is_directory(path))
    throw ReportInputError(path.string() + ": a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportInputError(path.string() + ": cannot read it");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// --- vtu / pvd ------------------------------------------------------------------------------

// The value of attribute `name` in the tag starting at `tag` ("" when absent).
std::string attribute(const std::string& text, std::size_t tag, const std::string& name) {
  const std::size_t end = text.find('>', tag);
  const std::size_t at = text.find(" " + name + "=\"", tag);
  if (at == std::string::npos || at > end) return "";
  const std::size_t start = at + name.size() + 3;
  return text.substr(start, text.find('"', start) - start);
}

// The numbers of the first DataArray after `from` whose Name is `name` (any when empty).
std::vector<double> data_array(const std::string& text, std::size_t from, const std::string& name,
                               const char* what) {
  for (std::size_t at = text.find("<DataArray", from); at != std::string::npos;
       at = text.find("<DataArray", at + 1)) {
    if (!name.empty() && attribute(text, at, "Name") != name) continue;
    if (attribute(text, at, "format") != "ascii")
      throw std::runtime_error(std::string(what) + " is not in ASCII");
    const std::size_t start = text.find('>', at) + 1;
    const std::size_t end = text.find("</DataArray>", start);
    if (end == std::string::npos) throw std::runtime_error(std::string(what) + " is not closed");
    std::vector<double> values;
    const char* p = text.c_str() + start;
    const char* const stop = text.c_str() + end;
    while (p < stop) {
      char* next = nullptr;
      const double v = std::strtod(p, &next);
      if (next == p) {
        if (!std::isspace(static_cast<unsigned char>(*p)))
          throw std::runtime_error(std::string(what) + " holds a value that is not a number");
        ++p;
        continue;
      }
      values.push_back(v);
      p = next;
    }
    return values;
  }
  throw std::runtime_error(std::string("no ") + what);
}

// --- history --------------------------------------------------------------------------------

HistoryTable read_history(const std::string& path) {
  HistoryTable h;
  try {
    h = read_history_file(path);
  } catch (const HistoryFileError& e) {
    throw ReportInputError(e.what());
  }
  if (!h.has("time_ms")) throw ReportInputError(path + ":1: time_ms: no such column");
  return h;
}

bool all_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; });
}

// Per history column name (history_column_name), the name summary.json's `group` gives the
// wall, barrier, part or body, for legends and titles; names that come out alike are left out
// (their columns cannot tell them apart) and keep their column name.
std::map<std::string, std::string> real_names(const json& summary, const char* group) {
  std::map<std::string, std::string> out;
  std::map<std::string, int> uses;
  if (summary.contains(group) && summary[group].is_object())
    for (const auto& [name, entry] : summary[group].items()) {
      const std::string column = history_column_name(name);
      out[column] = name;
      ++uses[column];
    }
  std::erase_if(out, [&](const auto& entry) { return uses[entry.first] > 1; });
  return out;
}

std::string real_name(const std::map<std::string, std::string>& names, const std::string& column) {
  const auto found = names.find(column);
  return found == names.end() ? column : found->second;
}

// --- formatting -----------------------------------------------------------------------------

// Four significant digits, but whole numbers (steps, lobes, ids) in full.
std::string number(double v) {
  if (!std::isfinite(v)) return "—";
  if (v == std::round(v) && std::abs(v) < 1e12) return fmt::format("{:.0f}", v);
  return fmt::format("{:.4g}", v);
}

// A string member of the summary, or "" (a missing or null title is no title).
std::string text_of(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

std::string cell(const json& v) {
  if (v.is_null()) return "—";
  if (v.is_number()) return number(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return xml_escaped(v.get<std::string>());
  if (v.is_array()) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + cell(v[i]);
    return s + ")";
  }
  return xml_escaped(json_text(v, -1));
}

struct Column {
  const char* key;
  const char* label;
  // Results folders written before `null` stood for "never" have -1 there (a wall never
  // touched).
  bool negative_is_none = false;
};

// Keys that are whole numbers (element ids) in their numeric order, before any other key in
// its text order: "4" before "10".
bool key_before(const std::string& a, const std::string& b) {
  auto whole = [](const std::string& k) {
    return !k.empty() &&
           std::all_of(k.begin(), k.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  if (whole(a) != whole(b)) return whole(a);
  if (whole(a) && a.size() != b.size()) return a.size() < b.size();
  return a < b;
}

// A table with one row per entry of a JSON object (its key first), the given columns of each
// entry; empty when the object is empty or missing.
std::string table_of(const json& object, const char* heading, const char* first,
                     const std::vector<Column>& columns) {
  if (!object.is_object() || object.empty()) return "";
  std::string s =
      fmt::format("<div class=\"block\"><h3>{}</h3>\n<table>\n<tr><th>{}</th>", heading, first);
  for (const auto& c : columns) s += fmt::format("<th>{}</th>", c.label);
  s += "</tr>\n";
  std::vector<std::string> names;
  for (const auto& item : object.items()) names.push_back(item.key());
  std::sort(names.begin(), names.end(), key_before);
  for (const auto& name : names) {
    const json& entry = object[name];
    s += fmt::format("<tr><td>{}</td>", xml_escaped(name));
    for (const auto& c : columns) {
      const bool none = !entry.contains(c.key) ||
                        (c.negative_is_none && entry[c.key].is_number() && entry[c.key] < 0);
      s += fmt::format("<td>{}</td>", none ? "—" : cell(entry[c.key]));
    }
    s += "</tr>\n";
  }
  return s + "</table></div>\n";
}

// The crash-pulse figures of summary.json "crash", known keys first with their labels, any
// other key after them under its own name.
std::string crash_table(const json& crash) {
  if (!crash.is_object() || crash.empty()) return "";
  static const std::vector<Column> known{
      {"body", "Body"},
      {"dynamic_crush_mm", "Dynamic crush (mm)"},
      {"time_of_dynamic_crush_ms", "Time of dynamic crush (ms)"},
      {"time_to_zero_velocity_ms", "Time to zero velocity (ms)"},
      {"rebound_velocity_m_per_s", "Rebound velocity (m/s)"},
      {"peak_deceleration_g", "Peak deceleration (g)"},
      {"peak_deceleration_cfc60_g", "Peak deceleration, CFC 60 (g)"},
      {"mean_deceleration_g", "Mean deceleration (g)"},
      {"olc_g", "Occupant load criterion, OLC (g)"}};
  std::string s = "<section id=\"crash\">\n<h2>Crash pulse</h2>\n<table class=\"figures\">\n";
  for (const auto& c : known)
    if (crash.contains(c.key))
      s += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", c.label, cell(crash[c.key]));
  for (const auto& [key, value] : crash.items())
    if (std::none_of(known.begin(), known.end(), [&](const Column& c) { return key == c.key; }))
      s += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", xml_escaped(key), cell(value));
  return s + "</table>\n</section>\n";
}

std::string joints_tables(const json& joints) {
  std::string s = table_of(joints, "Joints", "Joint",
                           {{"core", "Core"},
                            {"core_state", "Core state"},
                            {"core_energy_J", "Core energy (J)"},
                            {"rating", "Rating"}});
  std::string rows;
  if (joints.is_object())
    for (const auto& [name, joint] : joints.items()) {
      if (!joint.contains("branches") || !joint["branches"].is_object()) continue;
      for (const auto& [branch, b] : joint["branches"].items()) {
        rows += fmt::format("<tr><td>{}</td><td>{}</td>", xml_escaped(name), xml_escaped(branch));
        for (const char* k : {"mode", "rating", "governs", "core_to_leg_axial",
                              "core_to_leg_in_plane", "core_to_leg_out_of_plane", "advice"})
          rows += fmt::format("<td>{}</td>", b.contains(k) ? cell(b[k]) : "—");
        rows += "</tr>\n";
      }
    }
  if (!rows.empty())
    s += "<div class=\"block\"><h3>Joint branches (weak / strong check)</h3>\n<table>\n"
         "<tr><th>Joint</th>"
         "<th>Branch</th><th>Mode</th><th>Rating</th><th>Governs</th><th>Core / leg, "
         "axial</th><th>in-plane</th><th>out-of-plane</th><th>Advice</th></tr>\n" +
         rows + "</table></div>\n";
  return s;
}

// --- plots ----------------------------------------------------------------------------------

struct Curve {
  std::string column, label;
};

// A figure of history columns against time, or "" when none of the columns is in the history
// (or, with skip_zero, every one that is holds only zeros).
std::string plot_figure(const HistoryTable& h, const std::string& id, const std::string& title,
                        const std::string& y_label, const std::vector<Curve>& curves,
                        bool stacked = false, bool skip_zero = false, double scale = 1) {
  Plot p;
  p.title = title;
  p.x_label = "time (ms)";
  p.y_label = y_label;
  p.stacked = stacked;
  const auto& t = h.at("time_ms");
  for (const auto& c : curves) {
    if (!h.has(c.column)) continue;
    const auto& y = h.at(c.column);
    if (skip_zero && all_zero(y)) continue;
    PlotSeries s;
    s.name = c.label;
    s.colour = kColours[p.series.size() % std::size(kColours)];
    for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
      s.points.emplace_back(t[i], scale * y[i]);
    p.series.push_back(std::move(s));
  }
  std::string svg;
  try {
    svg = line_plot_svg(p);
  } catch (const std::invalid_argument&) {
    return "";  // no finite point: nothing to show
  }
  if (p.series.empty()) return "";
  return fmt::format(
      "<figure class=\"plot\" data-plot=\"{}\">\n{}<figcaption>{}</figcaption>\n</figure>\n", id,
      svg, xml_escaped(title));
}

// The names <N> of the columns <prefix><N><suffix>, in the history's order.
std::vector<std::string> names_of(const HistoryTable& h, const std::string& prefix,
                                  const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& c : h.header)
    if (c.size() > prefix.size() + suffix.size() && c.starts_with(prefix) && c.ends_with(suffix))
      out.push_back(c.substr(prefix.size(), c.size() - prefix.size() - suffix.size()));
  return out;
}

std::string plots(const HistoryTable& h, const json& summary) {
  std::string s;
  const auto walls = real_names(summary, "walls"), barriers = real_names(summary, "barriers");
  const auto part_names = real_names(summary, "parts");
  const auto body_names = real_names(summary, "rigid_bodies");
  // Forces: per wall its CFC 60 force where the history has it, as crash tests read it.
  std::vector<Curve> forces;
  for (const auto& w : names_of(h, "wall_", "_force_kN")) {
    const std::string cfc = "wall_" + w + "_force_cfc60_kN";
    if (h.has(cfc))
      forces.push_back({cfc, "wall " + real_name(walls, w) + " (CFC 60)"});
    else
      forces.push_back({"wall_" + w + "_force_kN", "wall " + real_name(walls, w)});
  }
  for (const auto& b : names_of(h, "barrier_", "_force_kN"))
    forces.push_back({"barrier_" + b + "_force_kN", "barrier " + real_name(barriers, b)});
  s += plot_figure(h, "force", "Wall and barrier force", "force (kN)", forces);
  // The c.g. velocity and shortening of the seed's Fig. 19: the crash body's, else the first
  // rigid body's.
  const auto bodies = names_of(h, "body_", "_vx_m_per_s");
  std::string velocity = "crash_velocity_m_per_s", displacement = "crash_displacement_mm";
  std::string which = "crash body";
  if (!h.has(velocity) && !bodies.empty()) {
    velocity = "body_" + bodies.front() + "_vx_m_per_s";
    displacement = "body_" + bodies.front() + "_ux_mm";
    which = "body " + real_name(body_names, bodies.front()) + ", x";
  }
  s += plot_figure(h, "velocity", "Centre-of-gravity velocity (" + which + ")", "velocity (m/s)",
                   {{velocity, "velocity"}});
  s += plot_figure(h, "displacement", "Centre-of-gravity displacement (" + which + ")",
                   "displacement (mm)", {{displacement, "displacement"}});
  s += plot_figure(h, "deceleration", "Deceleration", "deceleration (g)",
                   {{"crash_deceleration_g", "raw"}, {"crash_deceleration_cfc60_g", "CFC 60"}});
  s += plot_figure(h, "energy", "Energy balance", "energy (J)",
                   {{"kinetic_J", "kinetic"},
                    {"internal_J", "internal"},
                    {"wall_J", "wall"},
                    {"barrier_J", "barrier"},
                    {"damping_J", "damping"},
                    {"friction_J", "friction"},
                    {"added_mass_J", "added mass"},
                    {"mass_scaling_J", "given to scaled mass"},
                    {"external_work_J", "external work"}},
                   false, true);
  s += plot_figure(h, "energy_error", "Energy balance error", "error (%)",
                   {{"energy_balance_error", "balance error"}}, false, false, 100);
  std::vector<Curve> parts;
  for (const auto& p : names_of(h, "part_", "_energy_J"))
    parts.push_back({"part_" + p + "_energy_J", real_name(part_names, p)});
  s += plot_figure(h, "part_energy", "Internal energy per part (stacked)", "energy (J)", parts,
                   true);
  return s;
}

// --- deformed frames ------------------------------------------------------------------------

struct LoadedState {
  double time_ms;
  VtuState state;
};

struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
};

// A rigid wall (an infinite plane, moving with its velocity) or a barrier's block (a box behind
// its face, with the bumper layer in front), from summary.json, drawn behind the members.
struct Obstacle {
  bool wall = true;
  std::array<double, 3> point{}, normal{1, 0, 0}, up{0, 0, 1}, velocity{};
  double width = 0, height = 0, depth = 0, bumper_depth = 0;
};

std::optional<std::array<double, 3>> vec3_of(const json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) return std::nullopt;
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[key][i].is_number()) return std::nullopt;
    v[i] = j[key][i].get<double>();
  }
  return v;
}

// The walls and barriers whose geometry the summary gives (older results folders have none).
std::vector<Obstacle> obstacles_of(const json& summary) {
  std::vector<Obstacle> out;
  for (const char* group : {"walls", "barriers"}) {
    if (!summary.contains(group) || !summary[group].is_object()) continue;
    for (const auto& [name, j] : summary[group].items()) {
      const auto point = vec3_of(j, "point_mm"), normal = vec3_of(j, "normal");
      if (!point || !normal) continue;
      Obstacle o;
      o.wall = std::string(group) == "walls";
      o.point = *point;
      o.normal = *normal;
      if (const auto v = vec3_of(j, "velocity_m_per_s")) o.velocity = *v;
      if (o.wall && j.contains("size_mm") && j["size_mm"].is_array() && j["size_mm"].size() == 2) {
        // A wall of finite size: its rectangle.
        const auto up = vec3_of(j, "up");
        if (!up) continue;
        o.up = *up;
        o.width = j["size_mm"][0].get<double>();
        o.height = j["size_mm"][1].get<double>();
      }
      if (!o.wall) {
        const auto up = vec3_of(j, "up");
        if (!up) continue;
        o.up = *up;
        o.width = j.value("width_mm", 0.0);
        o.height = j.value("height_mm", 0.0);
        o.depth = j.value("depth_mm", 0.0);
        o.bumper_depth = j.value("bumper_depth_mm", 0.0);
      }
      out.push_back(o);
    }
  }
  return out;
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The corners of a barrier's block and bumper: the face at the point, the back `depth` behind
// it, the bumper's front `bumper_depth` before it (corner k: bits across, up, layer).
std::vector<std::array<double, 3>> block_corners(const Obstacle& o) {
  const std::array<double, 3> across = cross(o.up, o.normal);
  std::vector<std::array<double, 3>> c;
  for (double along : {o.bumper_depth, 0.0, -o.depth})
    for (int k = 0; k < 4; ++k) {
      const double a = (k & 1 ? 0.5 : -0.5) * o.width, u = (k & 2 ? 0.5 : -0.5) * o.height;
      c.push_back({o.point[0] + a * across[0] + u * o.up[0] + along * o.normal[0],
                   o.point[1] + a * across[1] + u * o.up[1] + along * o.normal[1],
                   o.point[2] + a * across[2] + u * o.up[2] + along * o.normal[2]});
    }
  return c;
}

// One projection of a state: its members as one path, at `scale` px per mm inside the box's
// (u, v) extent; v up.
std::string view_svg(const VtuState& s, const Box& box, int u, int v, double scale,
                     const char* u_name, const char* v_name, const char* css,
                     const std::vector<Obstacle>& obstacles, double time_ms) {
  constexpr double pad = 14;
  // (At least wide enough for the axis names: a tube seen end-on is a dot.)
  const double width = std::max(80.0, (box.hi[u] - box.lo[u]) * scale + 2 * pad);
  const double height = (box.hi[v] - box.lo[v]) * scale + 2 * pad;
  auto px = [&](const std::array<double, 3>& p) { return pad + (p[u] - box.lo[u]) * scale; };
  auto py = [&](const std::array<double, 3>& p) {
    return height - pad - (p[v] - box.lo[v]) * scale;
  };
  std::string d;
  for (const auto& [a, b] : s.segments)
    d += fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", px(s.points[a]), py(s.points[a]),
                     px(s.points[b]), py(s.points[b]));
  // Walls: the plane's trace in the view at the middle of the hidden axis, as a long line the
  // view clips; barriers: the edges of their block and bumper.
  std::string walls, blocks;
  const int w = 3 - u - v;
  for (const Obstacle& o : obstacles) {
    // A wall where it is at this time.
    Obstacle at = o;
    if (o.wall)
      for (int i = 0; i < 3; ++i) at.point[std::size_t(i)] += time_ms * o.velocity[std::size_t(i)];
    const std::array<double, 3>& p0 = at.point;
    if (o.wall && o.width > 0) {
      // A finite wall: the edges of its rectangle.
      const auto c = block_corners(at);  // layers: bumper_depth = depth = 0, all on the face
      for (auto [i, j] : {std::pair{4, 5}, {5, 7}, {7, 6}, {6, 4}})
        walls += fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", px(c[std::size_t(i)]),
                             py(c[std::size_t(i)]), px(c[std::size_t(j)]), py(c[std::size_t(j)]));
    } else if (o.wall) {
      const double a = o.normal[std::size_t(u)], b = o.normal[std::size_t(v)];
      if (std::hypot(a, b) < 1e-6) continue;  // a plane seen flat-on shows no trace
      const double cu = 0.5 * (box.lo[u] + box.hi[u]), cv = 0.5 * (box.lo[v] + box.hi[v]);
      const double cw = 0.5 * (box.lo[w] + box.hi[w]);
      const double off = a * (cu - p0[std::size_t(u)]) + b * (cv - p0[std::size_t(v)]) +
                         o.normal[std::size_t(w)] * (cw - p0[std::size_t(w)]);
      const double n2 = a * a + b * b, n = std::sqrt(n2), L = 1e5;
      std::array<double, 3> q{}, e{};
      q[std::size_t(u)] = cu - off * a / n2 - L * b / n;
      q[std::size_t(v)] = cv - off * b / n2 + L * a / n;
      e[std::size_t(u)] = cu - off * a / n2 + L * b / n;
      e[std::size_t(v)] = cv - off * b / n2 - L * a / n;
      walls += fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", px(q), py(q), px(e), py(e));
    } else {
      const auto c = block_corners(o);
      for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t j = i + 1; j < c.size(); ++j) {
          // Edges join corners that differ in one bit of (across, up) on a layer, or the same
          // corner on neighbouring layers.
          const bool same_layer = i / 4 == j / 4, next_layer = j / 4 == i / 4 + 1;
          const std::size_t bits = (i % 4) ^ (j % 4);
          if ((same_layer && (bits == 1 || bits == 2)) || (next_layer && bits == 0))
            blocks +=
                fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", px(c[i]), py(c[i]), px(c[j]), py(c[j]));
        }
    }
  }
  std::string behind;
  if (!walls.empty())
    behind += fmt::format(
        "<path class=\"wall\" d=\"{}\" fill=\"none\" stroke=\"#777\" stroke-width=\"3\"/>", walls);
  if (!blocks.empty())
    behind += fmt::format(
        "<path class=\"barrier\" d=\"{}\" fill=\"none\" stroke=\"#b07020\" "
        "stroke-width=\"1.2\"/>",
        blocks);
  return fmt::format(
      "<svg class=\"{0}\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{1:.0f}\" "
      "height=\"{2:.0f}\" viewBox=\"0 0 {1:.0f} {2:.0f}\"><rect width=\"{1:.0f}\" "
      "height=\"{2:.0f}\" fill=\"white\" stroke=\"#ccc\"/>{7}<path class=\"members\" "
      "d=\"{3}\" fill=\"none\" "
      "stroke=\"#1f4e9c\" stroke-width=\"2.5\" stroke-linecap=\"round\"/><text x=\"4\" "
      "y=\"{4:.0f}\" font-size=\"10\" fill=\"#666\">{5} →, {6} ↑</text></svg>",
      css, width, height, d, height - 3, u_name, v_name, behind);
}

std::string frames_section(const std::vector<LoadedState>& states,
                           const std::vector<Obstacle>& obstacles) {
  std::vector<double> times;
  for (const auto& st : states) times.push_back(st.time_ms);
  const double interval =
      frame_interval(times.empty() ? 0 : *std::max_element(times.begin(), times.end()));
  std::string s = fmt::format("<section id=\"frames\">\n<h2>Deformed structure every {} ms</h2>\n",
                              number(interval));
  if (states.empty()) return s + "<p>This folder has no states (states.pvd).</p>\n</section>\n";
  const auto picked = frames_every(times, interval);
  // One scale for every frame and both views, from the extent of all the frames drawn, so
  // that the frames compare at a glance; a flat extent gets a sliver of the largest one.
  Box box;
  auto extend = [&](const std::array<double, 3>& p) {
    for (int i = 0; i < 3; ++i) {
      box.lo[i] = std::min(box.lo[i], p[std::size_t(i)]);
      box.hi[i] = std::max(box.hi[i], p[std::size_t(i)]);
    }
  };
  for (std::size_t k : picked)
    for (const auto& p : states[k].state.points) extend(p);
  // A barrier's block in full (walls are planes: they are drawn where the members are).
  for (const Obstacle& o : obstacles)
    if (!o.wall)
      for (const auto& c : block_corners(o)) extend(c);
  double largest = 0;
  for (int i = 0; i < 3; ++i)
    if (box.hi[i] >= box.lo[i]) largest = std::max(largest, box.hi[i] - box.lo[i]);
  if (!(largest > 0)) largest = 1;
  for (int i = 0; i < 3; ++i) {
    if (!(box.hi[i] >= box.lo[i])) box.lo[i] = box.hi[i] = 0;
    const double grow = std::max(0.0, 0.04 * largest - (box.hi[i] - box.lo[i])) / 2;
    box.lo[i] -= grow;
    box.hi[i] += grow;
  }
  constexpr double kViewWidth = 520, kViewHeight = 300;  // px, the largest a view may take
  const double scale =
      std::min({kViewWidth / (box.hi[0] - box.lo[0]), kViewHeight / (box.hi[1] - box.lo[1]),
                kViewHeight / (box.hi[2] - box.lo[2])});
  s += fmt::format(
      "<p>The states nearest to every {} ms and the last state, from the top (x–y) "
      "and from the side (x–z), all at one scale; rigid walls in grey, barriers' "
      "blocks in brown.</p>\n<div class=\"frames\">\n",
      number(interval));
  for (std::size_t k : picked) {
    const auto& st = states[k];
    s += fmt::format(
        "<div class=\"frame\" data-time=\"{:.6g}\"><h3>t = {:.1f} ms</h3>\n<div "
        "class=\"views\">{}{}</div></div>\n",
        st.time_ms, st.time_ms,
        view_svg(st.state, box, 0, 1, scale, "x", "y", "frame-top", obstacles, st.time_ms),
        view_svg(st.state, box, 0, 2, scale, "x", "z", "frame-side", obstacles, st.time_ms));
  }
  return s + "</div>\n</section>\n";
}

// The states for the 3-D view as JSON: times, every distinct segment list once, and per state
// its flat point coordinates and which segment list it uses.
std::string states_json(const std::vector<LoadedState>& states) {
  std::string times, points, uses, segment_lists;
  std::vector<const std::vector<std::array<int, 2>>*> distinct;
  for (const auto& st : states) {
    times += fmt::format("{}{:.6g}", times.empty() ? "" : ",", st.time_ms);
    std::string p;
    for (const auto& x : st.state.points)
      p += fmt::format("{}{:.6g},{:.6g},{:.6g}", p.empty() ? "" : ",", x[0], x[1], x[2]);
    points += fmt::format("{}[{}]", points.empty() ? "" : ",", p);
    std::size_t use = 0;
    while (use < distinct.size() && *distinct[use] != st.state.segments) ++use;
    if (use == distinct.size()) {
      distinct.push_back(&st.state.segments);
      std::string l;
      for (const auto& [a, b] : st.state.segments)
        l += fmt::format("{}{},{}", l.empty() ? "" : ",", a, b);
      segment_lists += fmt::format("{}[{}]", segment_lists.empty() ? "" : ",", l);
    }
    uses += fmt::format("{}{}", uses.empty() ? "" : ",", use);
  }
  return fmt::format("{{\"times\":[{}],\"segments\":[{}],\"uses\":[{}],\"points\":[{}]}}", times,
                     segment_lists, uses, points);
}

// A script's text inside <script>: "</script" (in any case) would end the element early;
// "<\/script" means the same inside the strings and regular expressions where it can occur.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 1)) {
    std::string next = text.substr(at + 2, 6);
    std::transform(next.begin(), next.end(), next.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (next == "script") text.replace(at, 2, "<\\/");
  }
  return text;
}

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 0 auto; max-width: 1320px; padding: 0 16px 40px; color: #222; }
header { border-bottom: 2px solid #1f4e9c; margin-bottom: 8px; }
h1 { font-size: 1.5em; margin: 16px 0 6px; }
h2 { font-size: 1.2em; margin-top: 28px; border-bottom: 1px solid #ccc; }
h3 { font-size: 1em; margin: 14px 0 4px; }
table { border-collapse: collapse; margin: 4px 0 10px; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
td { font-variant-numeric: tabular-nums; }
.status { display: inline-block; padding: 2px 10px; border-radius: 4px; font-weight: bold; }
.status-ok { background: #d9f2d9; } .status-unstable { background: #f8d0d0; }
.status-interrupted { background: #fbe7c0; }
.facts th { background: #f4f4f4; font-weight: normal; }
.blocks { display: flex; flex-wrap: wrap; gap: 0 28px; align-items: flex-start; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; }
.plots figure { margin: 0; flex: 0 1 calc(50% - 8px); min-width: 420px; }
.plots figure svg { width: 100%; height: auto; }
.frames { display: flex; flex-wrap: wrap; gap: 4px 24px; }
figcaption { display: none; }
.views { display: flex; flex-wrap: wrap; gap: 8px; align-items: flex-start; }
.frame h3 { margin: 10px 0 2px; }
#view3d-canvas { width: 100%; height: 560px; border: 1px solid #ccc; cursor: grab; }
#view3d-controls { margin: 6px 0; }
#state-slider { width: 60%; vertical-align: middle; }
nav a { margin-right: 12px; }
)CSS";

// First in the page: every error the page raises is kept for the self-check (and still shown).
constexpr const char* kErrorCapture = R"JS(
window.reportErrors = [];
(function () {
  var original = console.error;
  console.error = function () {
    window.reportErrors.push(Array.prototype.map.call(arguments, String).join(' '));
    return original.apply(console, arguments);
  };
  window.addEventListener('error', function (e) { window.reportErrors.push('uncaught: ' + e.message); });
  window.addEventListener('unhandledrejection', function (e) { window.reportErrors.push('unhandled rejection: ' + e.reason); });
})();
)JS";

// The 3-D view: the members as line segments, orbiting by mouse drag (three's OrbitControls),
// a slider over the states. The states are shifted to their common centre so that float32
// positions keep sub-millimetre detail.
constexpr const char* kView3d = R"JS(
(function () {
  var box = document.getElementById('view3d-canvas');
  var note = document.getElementById('view3d-note');
  var slider = document.getElementById('state-slider');
  var label = document.getElementById('state-time');
  var data = JSON.parse(document.getElementById('states-data').textContent);
  if (typeof THREE === 'undefined') { window.reportView3d = { status: 'no three.js' }; return; }
  if (!data.times.length) { note.textContent = 'This folder has no states to show.'; window.reportView3d = { status: 'no states' }; return; }
  var canvas = document.createElement('canvas');
  var gl = canvas.getContext('webgl', { preserveDrawingBuffer: true, antialias: true });
  if (!gl) {
    note.textContent = 'This browser has no WebGL: the 3-D view is off (the frames above show the states).';
    window.reportView3d = { status: 'no webgl' };
    return;
  }
  var renderer = new THREE.WebGLRenderer({ canvas: canvas, context: gl, antialias: true, preserveDrawingBuffer: true });
  var width = box.clientWidth || 1000, height = box.clientHeight || 560;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff, 1);
  box.appendChild(canvas);
  var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  data.points.forEach(function (p) {
    for (var i = 0; i < p.length; ++i) { lo[i % 3] = Math.min(lo[i % 3], p[i]); hi[i % 3] = Math.max(hi[i % 3], p[i]); }
  });
  var centre = [0, 1, 2].map(function (i) { return isFinite(lo[i]) ? (lo[i] + hi[i]) / 2 : 0; });
  var radius = Math.max(1, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2 || 1);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(35, width / height, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  camera.position.set(-1.6 * radius, -2.2 * radius, 1.4 * radius);
  camera.lookAt(0, 0, 0);
  var geometry = new THREE.BufferGeometry();
  var members = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x1f4e9c }));
  scene.add(members);
  var axes = new THREE.AxesHelper(radius * 0.25);
  axes.position.set(lo[0] - centre[0], lo[1] - centre[1], lo[2] - centre[2]);
  scene.add(axes);
  function render() { renderer.render(scene, camera); }
  function show(k) {
    var p = data.points[k], s = data.segments[data.uses[k]];
    var xyz = new Float32Array(s.length * 3);
    for (var i = 0; i < s.length; ++i)
      for (var d = 0; d < 3; ++d) xyz[3 * i + d] = p[3 * s[i] + d] - centre[d];
    geometry.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    geometry.computeBoundingSphere();
    label.textContent = 't = ' + data.times[k].toFixed(1) + ' ms (state ' + k + ' of ' + (data.times.length - 1) + ')';
    render();
  }
  if (THREE.OrbitControls) {
    var controls = new THREE.OrbitControls(camera, canvas);
    controls.addEventListener('change', render);
  } else {
    note.textContent = 'three.js came without OrbitControls: the view does not orbit.';
  }
  slider.max = data.times.length - 1;
  slider.value = 0;
  slider.addEventListener('input', function () { show(+slider.value); });
  var playing = null;
  document.getElementById('state-play').addEventListener('click', function () {
    if (playing) { clearInterval(playing); playing = null; return; }
    playing = setInterval(function () {
      slider.value = (+slider.value + 1) % data.times.length;
      show(+slider.value);
    }, 150);
  });
  show(0);
  // For the self-check: draw the last state, count the calls and the pixels that are not the
  // background, and go back to the first.
  window.reportView3d = {
    check: function () {
      show(data.times.length - 1);
      var calls = renderer.info.render.calls;
      var w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, pixels = new Uint8Array(w * h * 4), lit = 0;
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      for (var i = 0; i < pixels.length; i += 4) if (pixels[i] < 250 || pixels[i + 1] < 250 || pixels[i + 2] < 250) ++lit;
      show(+slider.value);
      return { status: 'ok', states: data.times.length, calls: calls, lit_pixels: lit };
    }
  };
})();
)JS";

constexpr const char* kSelfCheck = R"JS(
window.addEventListener('load', function () {
  setTimeout(function () {
    var verdict = { plots: {}, frames: [], view3d: null, errors: window.reportErrors };
    document.querySelectorAll('figure.plot').forEach(function (f) {
      var n = 0;
      f.querySelectorAll('polyline, polygon').forEach(function (e) {
        n += (e.getAttribute('points') || '').trim().split(/\s+/).filter(Boolean).length;
      });
      verdict.plots[f.dataset.plot] = n;
    });
    document.querySelectorAll('.frame').forEach(function (f) {
      var views = [];
      f.querySelectorAll('svg path.members').forEach(function (p) { views.push((p.getAttribute('d').match(/M/g) || []).length); });
      verdict.frames.push({ time_ms: +f.dataset.time, segments: views });
    });
    try {
      var v = window.reportView3d;
      verdict.view3d = v && v.check ? v.check() : (v || { status: 'absent' });
    } catch (e) {
      window.reportErrors.push('self-check: ' + e.message);
    }
    document.getElementById('report-selfcheck').textContent = JSON.stringify(verdict);
  }, 0);
});
)JS";

std::string header(const json& summary, const std::string& dir) {
  const std::string title = text_of(summary, "title");
  const std::string shown = title.empty() ? std::filesystem::path(dir).filename().string() : title;
  std::string status = text_of(summary, "status");
  if (status == "completed") status = "ok";  // the run's word for it; engineers read "ok"
  if (status.empty()) status = "unknown";
  std::string s =
      fmt::format("<header>\n<h1>{}</h1>\n<p><span class=\"status status-{}\">{}</span>",
                  xml_escaped(shown), xml_escaped(status), xml_escaped(status));
  if (summary.contains("message") && summary["message"].is_string())
    s += " " + xml_escaped(summary["message"].get<std::string>());
  s += "</p>\n";
  // One row of headings over one of values: the run at a glance, in little height.
  std::string labels, values;
  auto fact = [&](const char* label, const char* key, const char* unit, double scale = 1) {
    if (!summary.contains(key) || !summary[key].is_number()) return;
    labels += fmt::format("<th>{}</th>", label);
    values += fmt::format("<td>{} {}</td>", number(scale * summary[key].get<double>()), unit);
  };
  fact("Simulated time", "end_time_ms", "ms");
  fact("Steps", "steps", "");
  fact("Time step", "dt_ms", "ms");
  fact("Wall time", "wall_time_s", "s");
  fact("Energy balance error, end", "energy_balance_error", "%", 100);
  fact("largest", "max_energy_balance_error", "%", 100);
  fact("Added mass", "added_mass_kg", "kg");
  s += fmt::format("<table class=\"facts\"><tr>{}</tr>\n<tr>{}</tr></table>\n", labels, values);
  if (summary.contains("notes") && summary["notes"].is_array() && !summary["notes"].empty()) {
    s += "<ul class=\"notes\">\n";
    for (const auto& n : summary["notes"]) s += "<li>" + cell(n) + "</li>\n";
    s += "</ul>\n";
  }
  return s + "</header>\n";
}

std::vector<LoadedState> load_states(const std::filesystem::path& dir) {
  std::vector<LoadedState> out;
  const auto pvd = read_text(dir / "states.pvd");
  if (!pvd) return out;
  std::vector<StateFile> files;
  try {
    files = parse_pvd(*pvd);
  } catch (const std::runtime_error& e) {
    throw ReportInputError((dir / "states.pvd").string() + ": " + e.what());
  }
  for (const auto& f : files) {
    const auto text = read_text(dir / f.file);
    if (!text)
      throw ReportInputError((dir / f.file).string() + ": no such file (listed in states.pvd)");
    try {
      out.push_back({f.time_ms, parse_vtu(*text)});
    } catch (const std::runtime_error& e) {
      throw ReportInputError((dir / f.file).string() + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

VtuState parse_vtu(const std::string& text) {
  const std::size_t piece = text.find("<Piece");
  if (piece == std::string::npos) throw std::runtime_error("no <Piece> (not an UnstructuredGrid)");
  const std::size_t points_at = text.find("<Points>", piece);
  const std::size_t cells_at = text.find("<Cells>", piece);
  if (points_at == std::string::npos || cells_at == std::string::npos)
    throw std::runtime_error("no <Points> or <Cells>");
  const auto xyz = data_array(text, points_at, "", "Points array");
  const auto connectivity = data_array(text, cells_at, "connectivity", "connectivity array");
  const auto offsets = data_array(text, cells_at, "offsets", "offsets array");
  const std::string declared = attribute(text, piece, "NumberOfPoints");
  if (xyz.size() % 3 != 0 || (!declared.empty() && std::to_string(xyz.size() / 3) != declared))
    throw std::runtime_error(
        fmt::format("{} coordinates for NumberOfPoints=\"{}\"", xyz.size(), declared));
  VtuState s;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    s.points.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
  const auto n = double(s.points.size());
  double start = 0;
  for (double end : offsets) {
    if (end < start || end > double(connectivity.size()))
      throw std::runtime_error("offsets do not fit the connectivity");
    for (auto k = std::size_t(start); k + 1 < std::size_t(end); ++k) {
      const double a = connectivity[k], b = connectivity[k + 1];
      if (a < 0 || b < 0 || a >= n || b >= n)
        throw std::runtime_error("a cell names a point that is not there");
      s.segments.push_back({int(a), int(b)});
    }
    start = end;
  }
  return s;
}

std::vector<StateFile> parse_pvd(const std::string& text) {
  // Without this, any text without a <DataSet> would pass for a collection of no states.
  const std::size_t collection = text.find("<Collection");
  if (text.find("<VTKFile") == std::string::npos || collection == std::string::npos ||
      text.find("</Collection>", collection) == std::string::npos)
    throw std::runtime_error(
        "not a ParaView collection (no <VTKFile> with <Collection>...</Collection>)");
  std::vector<StateFile> out;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::string t = attribute(text, at, "timestep"), file = attribute(text, at, "file");
    char* end = nullptr;
    const double time = std::strtod(t.c_str(), &end);
    if (file.empty() || end == t.c_str() || !std::isfinite(time))
      throw std::runtime_error("a DataSet without a file or a timestep");
    out.push_back({time, file});
  }
  return out;
}

double frame_interval(double last_ms) {
  double interval = kFrameInterval;
  for (double decade = 1; last_ms > 0 && last_ms < 3 * interval && decade > 1e-6; decade /= 10)
    for (double step : {5.0, 2.0, 1.0})
      if (last_ms < 3 * interval) interval = step * decade;
  return interval;
}

std::vector<std::size_t> frames_every(const std::vector<double>& times_ms, double interval_ms) {
  std::vector<std::size_t> out;
  if (times_ms.empty() || !(interval_ms > 0)) return out;
  const auto last =
      std::size_t(std::max_element(times_ms.begin(), times_ms.end()) - times_ms.begin());
  for (int k = 0; double(k) * interval_ms <= times_ms[last] + 0.5 * interval_ms; ++k) {
    const double target = double(k) * interval_ms;
    std::size_t best = 0;
    for (std::size_t i = 1; i < times_ms.size(); ++i)
      if (std::abs(times_ms[i] - target) < std::abs(times_ms[best] - target)) best = i;
    if (std::find(out.begin(), out.end(), best) == out.end()) out.push_back(best);
  }
  // Where the run ended (an interrupted or unstable run's last good state) is always shown.
  if (std::find(out.begin(), out.end(), last) == out.end()) out.push_back(last);
  std::sort(out.begin(), out.end(),
            [&](std::size_t a, std::size_t b) { return times_ms[a] < times_ms[b]; });
  return out;
}

std::string report_html(const std::string& dir_name, const ReportOptions& options) {
  const std::filesystem::path dir(dir_name);
  if (!std::filesystem::exists(dir)) throw ReportInputError(dir_name + ": no such folder");
  if (!std::filesystem::is_directory(dir))
    throw ReportInputError(dir_name + ": not a folder (give the results folder of macrocrash run)");
  const auto summary_text = read_text(dir / "summary.json");
  if (!summary_text)
    throw ReportInputError(dir_name + ": no summary.json (not a results folder of macrocrash run)");
  if (!std::filesystem::exists(dir / "history.csv"))
    throw ReportInputError(dir_name + ": no history.csv (not a results folder of macrocrash run)");
  json summary;
  const std::string summary_file = (dir / "summary.json").string();
  try {
    summary = json::parse(*summary_text);
  } catch (const json::parse_error& e) {
    throw ReportInputError(summary_file + ": not valid JSON: " + e.what());
  }
  if (!summary.is_object()) throw ReportInputError(summary_file + ": not a JSON object");
  const HistoryTable history = read_history((dir / "history.csv").string());
  const auto states = load_states(dir);

  const std::string title = text_of(summary, "title");
  std::string h = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n"
      "<script>{}</script>\n<style>{}</style>\n</head>\n<body>\n",
      xml_escaped(title.empty() ? "MacroCrash report" : "MacroCrash report: " + title),
      kErrorCapture, kStyle);
  h += header(summary, dir_name);
  h += "<nav><a href=\"#plots\">Plots</a><a href=\"#frames\">Deformed structure</a>"
       "<a href=\"#view3d\">3-D view</a></nav>\n";
  h += crash_table(summary.value("crash", json()));
  std::string tables;
  tables += table_of(summary.value("walls", json()), "Rigid walls", "Wall",
                     {{"peak_force_kN", "Peak force (kN)"},
                      {"peak_force_cfc60_kN", "CFC 60 peak (kN)"},
                      {"mean_force_kN", "Mean force (kN)"},
                      {"impulse_N_s", "Impulse (N s)"},
                      {"contact_start_ms", "Contact from (ms)", true},
                      {"contact_end_ms", "to (ms)", true}});
  tables += table_of(summary.value("barriers", json()), "Barriers", "Barrier",
                     {{"peak_force_kN", "Peak force (kN)"},
                      {"impulse_N_s", "Impulse (N s)"},
                      {"energy_J", "Energy (J)"},
                      {"max_crush_mm", "Largest crush (mm)"},
                      {"contact_start_ms", "Contact from (ms)", true},
                      {"contact_end_ms", "to (ms)", true}});
  tables += table_of(summary.value("rigid_bodies", json()), "Rigid bodies (centre of mass)", "Body",
                     {{"displacement_mm", "Displacement (mm)"},
                      {"velocity_m_per_s", "Velocity (m/s)"},
                      {"rotation_deg", "Rotation (deg)"},
                      {"max_displacement_mm", "Largest displacement (mm)"},
                      {"time_of_max_displacement_ms", "at (ms)"}});
  tables +=
      table_of(summary.value("body_contacts", json()), "Body contacts", "Body",
               {{"peak_force_kN", "Peak force (kN)"}, {"max_crush_mm", "Largest crush (mm)"}});
  tables += table_of(summary.value("parts", json()), "Parts", "Part",
                     {{"energy_J", "Internal energy (J)"},
                      {"energy_axial_J", "axial folding (J)"},
                      {"energy_bending_J", "bending (J)"},
                      {"energy_torsion_J", "torsion (J)"}});
  tables += joints_tables(summary.value("joints", json()));
  tables += table_of(summary.value("elements", json()), "Output elements", "Element",
                     {{"mode", "Mode"},
                      {"crush_mm", "Crush (mm)"},
                      {"lobes", "Lobes"},
                      {"energy_J", "Energy (J)"},
                      {"max_bending_rotation_deg", "Largest hinge rotation (deg)"}});
  tables +=
      table_of(json{{"end", summary.value("energy_J", json::object())}}, "Energies at the end", "",
               {{"kinetic", "Kinetic (J)"},
                {"internal", "Internal (J)"},
                {"wall", "Wall (J)"},
                {"barrier", "Barrier (J)"},
                {"damping", "Damping (J)"},
                {"friction", "Friction (J)"},
                {"external_work", "External work (J)"},
                {"initial", "Initial (J)"}});
  h += "<section id=\"tables\">\n<h2>Figures</h2>\n<div class=\"blocks\">\n" + tables +
       "</div>\n</section>\n";
  h += "<section id=\"plots\">\n<h2>Plots</h2>\n<div class=\"plots\">\n" + plots(history, summary) +
       "</div>\n</section>\n";
  h += frames_section(states, obstacles_of(summary));
  h += "<section id=\"view3d\">\n<h2>3-D view</h2>\n";
  if (options.three_js.empty()) {
    h += "<p id=\"view3d-note\">three.js was not installed when this report was written "
         "(Debian: apt-get install libjs-three), so there is no 3-D view; the frames above show "
         "the states.</p>\n";
  } else {
    h += "<p id=\"view3d-note\">Drag to orbit, scroll to zoom, right-drag to pan.</p>\n"
         "<div id=\"view3d-controls\"><button id=\"state-play\" type=\"button\">play / "
         "pause</button> <input id=\"state-slider\" type=\"range\" min=\"0\" max=\"0\" "
         "step=\"1\" value=\"0\"> <span id=\"state-time\"></span></div>\n"
         "<div id=\"view3d-canvas\"></div>\n";
    h += "<script type=\"application/json\" id=\"states-data\">" +
         script_safe(states_json(states)) + "</script>\n";
    h += "<script>" + script_safe(options.three_js) + "</script>\n";
    if (!options.orbit_controls_js.empty())
      h += "<script>" + script_safe(options.orbit_controls_js) + "</script>\n";
    h += std::string("<script>") + kView3d + "</script>\n";
  }
  h += "</section>\n<pre id=\"report-selfcheck\" hidden></pre>\n";
  h += std::string("<script>") + kSelfCheck + "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace macrocrash::output
