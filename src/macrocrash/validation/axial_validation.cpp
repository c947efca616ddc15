// Validation runner: tables, rows and statistics; see axial_validation.hpp.
#include "macrocrash/validation/axial_validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/model/beam_section.hpp"
#include "macrocrash/section/analysis.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "macrocrash/validation/superbeam_runs.hpp"

namespace macrocrash::validation {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

double parse_number(const std::string& text, const std::string& column) {
  // The whole cell, not a prefix: "1.5x" read as 1.5 and "2l.5" as 2 before.
  const std::string t = trimmed(text);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
    throw DataError(fmt::format("{}: '{}' is not a finite number", column, text));
  return v;
}

std::optional<double> csv_number(const CsvRow& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end() || trimmed(it->second).empty()) return std::nullopt;
  return parse_number(it->second, key);
}

int csv_line(const CsvRow& row) {
  const auto it = row.find(kLineKey);
  return it == row.end() ? 0 : std::stoi(it->second);
}

namespace {

// The cells of one record; a quoted cell may hold commas, doubled quotes and line breaks, so a
// record can span several lines of the file (`lines` counts them).
std::vector<std::string> read_record(std::istream& in, int& lines) {
  std::vector<std::string> out;
  std::string cur, line;
  bool quoted = false;
  lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          cur += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        out.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!quoted) break;
    cur += '\n';  // the line break inside the quoted cell
  }
  out.push_back(cur);
  return out;
}

// A table's header, its first record without a UTF-8 byte order mark (a BOM made `id` read as
// "\xEF\xBB\xBFid" and lost the whole table).
std::vector<std::string> read_header(std::istream& in, int& lines) {
  if (in.peek() == 0xEF) {
    char bom[3];
    in.read(bom, 3);
    if (!(bom[0] == '\xEF' && bom[1] == '\xBB' && bom[2] == '\xBF')) {
      in.clear();
      in.seekg(0);
    }
  }
  std::vector<std::string> header = read_record(in, lines);
  for (auto& h : header) h = trimmed(h);
  return header;
}

// Energy under a reference curve (crush_mm, force_kN) up to `d`, trapezoid rule; J.
std::optional<double> curve_energy(const std::vector<std::pair<double, double>>& c, double d) {
  if (c.size() < 2 || c.back().first < d * (1 - 0.01)) return std::nullopt;  // 1 %: sampling
  double e = 0;
  for (std::size_t i = 1; i < c.size() && c[i - 1].first < d; ++i) {
    if (!(c[i].first > c[i - 1].first)) continue;  // a repeated sample
    const double x1 = std::min(c[i].first, d);
    const double f1 = c[i - 1].second + (c[i].second - c[i - 1].second) * (x1 - c[i - 1].first) /
                                            (c[i].first - c[i - 1].first);
    e += 0.5 * (c[i - 1].second + f1) * (x1 - c[i - 1].first);
  }
  return e;
}

}  // namespace

const Comparison* RowResult::find(const std::string& q) const {
  for (const auto& c : comparisons)
    if (c.quantity == q) return &c;
  return nullptr;
}

std::vector<CsvRow> read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  int lines = 0;
  const auto header = read_header(in, lines);
  int line = lines;
  std::vector<CsvRow> rows;
  while (in.peek() != std::char_traits<char>::eof()) {
    const auto cells = read_record(in, lines);
    const int first_line = line + 1;
    line += lines;
    if (cells.size() == 1 && trimmed(cells[0]).empty()) continue;  // a blank line
    CsvRow row;
    for (std::size_t i = 0; i < header.size(); ++i)
      row[header[i]] = i < cells.size() ? cells[i] : "";
    row[kLineKey] = std::to_string(first_line);
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

// Bounds of the section file's reader (section/section_reader.cpp): beyond them a value is a
// unit mistake, not a specimen.
constexpr double kMaxDimension = 10000;  // mm
constexpr double kMaxThickness = 100;    // mm
constexpr double kThinnestWall = 1e-3;   // mm
constexpr double kMaxStressMPa = 5000;
constexpr double kMaxModulusGPa = 1000;
constexpr double kMaxDensity = 25000;  // kg/m^3

double in_range(const std::string& key, double value, double lo, double hi, bool lo_open = true) {
  if (lo_open ? !(value > lo) : !(value >= lo))
    throw InvalidRow(
        fmt::format("{}: {} must be {} {}", key, value, lo_open ? "above" : "at least", lo));
  if (!(value <= hi)) throw InvalidRow(fmt::format("{}: {} is beyond {}", key, value, hi));
  return value;
}

std::optional<double> positive(const CsvRow& row, const std::string& key, double hi) {
  const auto v = csv_number(row, key);
  if (v) in_range(key, *v, 0, hi);
  return v;
}

int whole(const CsvRow& row, const std::string& key, int lo, int hi) {
  const auto v = csv_number(row, key);
  if (!v) throw OutOfScope("missing " + key);
  if (*v != std::floor(*v) || *v < lo || *v > hi)
    throw InvalidRow(fmt::format("{}: {} is not a whole number from {} to {}", key, *v, lo, hi));
  return int(*v);
}

}  // namespace

RowInput row_input(const CsvRow& row) {
  RowInput in;
  section::SectionSpec& spec = in.spec;
  const auto shape_cell = row.find("shape");
  const std::string shape = shape_cell == row.end() ? "" : trimmed(shape_cell->second);
  auto need = [&](const char* k) {
    const auto v = positive(row, k, kMaxDimension);
    if (!v) throw OutOfScope(std::string("missing ") + k);
    return *v;
  };
  const auto t = positive(row, "thickness_mm", kMaxThickness);
  if (!t) throw OutOfScope("no thickness");
  if (*t < kThinnestWall)
    throw InvalidRow(
        fmt::format("thickness_mm: {} is implausibly thin (below {} mm)", *t, kThinnestWall));
  spec.thickness = *t;
  spec.name = row.count("id") ? row.at("id") : "";
  if (shape == "rectangle") {
    spec.shape = section::Shape::rectangle;
    spec.width = need("width_mm");
    spec.height = need("height_mm");
  } else if (shape == "circle") {
    spec.shape = section::Shape::circle;
    spec.diameter = need("diameter_mm");
    if (spec.thickness >= spec.diameter / 2)
      throw InvalidRow("thickness_mm: must be smaller than the radius (diameter_mm / 2)");
  } else if (shape == "polygon") {
    spec.shape = section::Shape::polygon;
    spec.side = need("side_mm");
    spec.sides = whole(row, "sides", 3, 64);
  } else if (shape == "hat" || shape == "double_hat") {
    spec.shape = shape == "hat" ? section::Shape::hat : section::Shape::double_hat;
    spec.width = need("width_mm");
    spec.height = need("height_mm");
    spec.flange = need("flange_mm");
    spec.spotweld_pitch = need("spotweld_pitch_mm");
  } else if (shape == "multicell") {
    spec.shape = section::Shape::multicell;
    spec.width = need("width_mm");
    spec.height = need("height_mm");
    spec.cells_x = whole(row, "cells_x", 1, 20);
    spec.cells_y = whole(row, "cells_y", 1, 20);
  } else {
    throw OutOfScope("shape '" + shape + "' not in scope");
  }
  if (spec.shape != section::Shape::circle && spec.shape != section::Shape::polygon &&
      2 * spec.thickness > std::min(spec.width, spec.height))
    throw InvalidRow("thickness_mm: more than half the section's smaller extent");
  material::Material& mat = in.material;
  const auto E = positive(row, "E_GPa", kMaxModulusGPa);
  const auto density = positive(row, "density_kg_m3", kMaxDensity);
  // Steel's, where the row does not say: the fold geometry and forces do not depend on them;
  // the SuperBeam runs' elastic waves and the striker's deceleration do, a little.
  in.assumed_elastic = !E || !density;
  mat.E = E.value_or(210.0);
  mat.density = density.value_or(7850.0) * 1e-9;
  const auto yield = positive(row, "yield_MPa", kMaxStressMPa);
  const auto flow = positive(row, "flow_stress_MPa", kMaxStressMPa);
  const auto ultimate = positive(row, "ultimate_MPa", kMaxStressMPa);
  const auto n = csv_number(row, "hardening_exponent");
  if (n && !(*n > 0 && *n < 1))
    throw InvalidRow(fmt::format("hardening_exponent: {} must lie between 0 and 1", *n));
  if (yield && ultimate && *ultimate < *yield)
    throw InvalidRow(fmt::format("ultimate_MPa: {} is below yield_MPa ({})", *ultimate, *yield));
  if (auto it = row.find("curve"); it != row.end() && !trimmed(it->second).empty()) {
    std::stringstream ss(it->second);
    std::string item;
    while (std::getline(ss, item, ';')) {
      const auto at = item.find('@');
      if (at == std::string::npos)
        throw DataError(fmt::format("curve: '{}' is not stress@plastic_strain", item));
      const double stress = parse_number(item.substr(0, at), "curve (stress)");
      const double strain = parse_number(item.substr(at + 1), "curve (plastic strain)");
      in_range("curve (stress)", stress, 0, kMaxStressMPa);
      in_range("curve (plastic strain)", strain, 0, 10, false);
      if (!mat.curve.empty() && !(strain > mat.curve.back().first))
        throw InvalidRow("curve: plastic strains must increase");
      mat.curve.emplace_back(strain, stress * 1e-3);
    }
  }
  // The strength: a yield or flow stress, or a curve (which starts at the yield), or the
  // Hollomon law of ultimate strength and exponent, whose 0.2 % proof stress is the yield
  // (sigma = K eps^n, K from the ultimate at necking: material.cpp). An ultimate alone leaves
  // the yield, and with it the flow stress, unknown.
  std::optional<double> yield_MPa = yield;
  if (!yield_MPa && !flow && !mat.curve.empty()) yield_MPa = mat.curve.front().second * 1e3;
  if (!yield_MPa && !flow && ultimate && n) {
    yield_MPa = *ultimate * std::exp(*n) / std::pow(*n, *n) * std::pow(0.002, *n);
    in.assumed_yield = true;
  }
  in.strength_known = yield_MPa || flow;
  // Without a strength the fold geometry (fold length, lobes) is still a prediction: it does
  // not depend on the flow stress. A nominal yield makes the analysis run; forces are not
  // compared.
  mat.yield = (yield_MPa ? *yield_MPa : flow ? *flow : 250.0) * 1e-3;
  if (ultimate) mat.ultimate = *ultimate * 1e-3;
  if (n) mat.hardening_exponent = *n;
  if (flow) mat.flow_stress = *flow * 1e-3;
  const auto D = positive(row, "cs_D_per_s", 1e12);
  const auto q = positive(row, "cs_q", 100);
  if (D.has_value() != q.has_value())
    throw InvalidRow(D ? "cs_q: needed with cs_D_per_s" : "cs_D_per_s: needed with cs_q");
  if (q && *q < 0.1) throw InvalidRow(fmt::format("cs_q: {} is implausibly small (below 0.1)", *q));
  if (D) mat.strain_rate = material::CowperSymonds{*D * 1e-3, *q};
  return in;
}

section::AnalysisOptions row_options(const CsvRow& row) {
  section::AnalysisOptions opt;
  opt.crush = positive(row, "crush_mm", kMaxDimension);
  opt.velocity = positive(row, "velocity_m_s", 10000);
  opt.mass = positive(row, "mass_kg", 1e9);
  opt.length = positive(row, "length_mm", 100 * kMaxDimension);
  if (opt.mass && !opt.velocity) throw InvalidRow("velocity_m_s: needed with mass_kg");
  for (const char* output : {"mean_force_kN", "peak_force_kN", "fold_length_mm", "lobes",
                             "energy_kJ", "stop_distance_mm"})
    positive(row, output, 1e9);
  return opt;
}

std::vector<std::pair<double, double>> read_curve(const std::string& path, const std::string& x,
                                                  const std::string& y) {
  const auto header = read_csv_header(path);
  for (const auto& column : {x, y})
    if (std::find(header.begin(), header.end(), column) == header.end())
      throw CurveProblem(
          fmt::format("{}:1: {}: no such column (a curve has {}, {})", path, column, x, y));
  std::vector<std::pair<double, double>> c;
  for (const auto& p : read_csv(path)) {
    try {
      const auto px = csv_number(p, x), py = csv_number(p, y);
      if (!px || !py) throw CurveProblem(fmt::format("{}: no value", !px ? x : y));
      // Repeated abscissae are kept (FE exports often hold them); a curve that goes back is
      // no function of its abscissa.
      if (!c.empty() && *px < c.back().first)
        throw CurveProblem(
            fmt::format("{}: {} is below the row before ({})", x, *px, c.back().first));
      c.emplace_back(*px, *py);
    } catch (const CurveProblem& e) {
      throw CurveProblem(fmt::format("{}:{}: {}", path, csv_line(p), e.what()));
    } catch (const DataError& e) {
      throw LocatedDataError(fmt::format("{}:{}: {}", path, csv_line(p), e.what()));
    }
  }
  if (c.size() < 2) throw CurveProblem(fmt::format("{}: a curve needs at least two points", path));
  return c;
}

std::vector<std::pair<double, double>> read_force_crush_curve(const std::string& path) {
  return read_curve(path, "crush_mm", "force_kN");
}

std::vector<std::string> read_csv_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  int lines = 0;
  return read_header(in, lines);
}

namespace {

// Columns each schema needs (the folder's README), and the outputs of which an axial table has
// at least one: a table of its own kind in the same columns is recognised, another is not.
const std::vector<std::string> kAxialColumns{"id", "kind", "shape", "thickness_mm"};
const std::vector<std::string> kAxialOutputs{"mean_force_kN", "peak_force_kN", "fold_length_mm",
                                             "lobes",         "energy_kJ",     "stop_distance_mm"};
const std::vector<std::string> kBendingColumns{
    "id", "kind", "shape", "thickness_mm", "length_mm", "loading", "peak_moment_kNm"};

bool has_all(const std::vector<std::string>& header, const std::vector<std::string>& keys) {
  return std::all_of(keys.begin(), keys.end(), [&](const std::string& k) {
    return std::find(header.begin(), header.end(), k) != header.end();
  });
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
  return out;
}

// Linear interpolation of y at x on a curve whose x increases; nullopt outside it.
std::optional<double> interpolate(const std::vector<std::pair<double, double>>& c, double x) {
  for (std::size_t i = 1; i < c.size(); ++i)
    if (c[i - 1].first <= x && x <= c[i].first) {
      const double w =
          c[i].first > c[i - 1].first ? (x - c[i - 1].first) / (c[i].first - c[i - 1].first) : 1.0;
      return c[i - 1].second + w * (c[i].second - c[i - 1].second);
    }
  return std::nullopt;
}

// Why a row whose values contradict its schema (a negative thickness, an ultimate below the
// yield) is left out, naming its table, line and column: the other rows are still validated.
std::string invalid_row_reason(const CsvRow& row, const std::string& family, const InvalidRow& e) {
  return fmt::format("invalid data: {}.csv:{}: {}", family, csv_line(row), e.what());
}

// The row's identity, and its section and material in `input`; `skipped` says why there are none.
RowResult row_header(const CsvRow& row, const std::string& family, RowInput& input) {
  RowResult rr;
  auto cell = [&](const char* k) {
    const auto it = row.find(k);
    return it == row.end() ? std::string() : it->second;
  };
  rr.id = cell("id");
  rr.kind = cell("kind");
  rr.shape = cell("shape");
  rr.source = cell("source");
  rr.thickness_mm = cell("thickness_mm");
  rr.velocity_m_s = cell("velocity_m_s");
  rr.loading = cell("loading");
  rr.family = family;
  try {
    input = row_input(row);
  } catch (const InvalidRow& e) {
    rr.skipped = invalid_row_reason(row, family, e);
  } catch (const OutOfScope& e) {
    rr.skipped = e.what();
  }
  return rr;
}

// Runs a SuperBeam model; what stopped it (a member the model refuses, a run gone unstable),
// or nothing when it ran.
template <class Run>
std::optional<std::string> run_failure(Run&& run) {
  try {
    run();
  } catch (const InputError& e) {
    return (e.key.empty() ? "" : e.key + ": ") + e.message;
  } catch (const solver::UnstableRun& e) {
    return "unstable: " + e.message;
  } catch (const section::GeometryError& e) {
    return e.message;
  }
  return std::nullopt;
}

RowResult axial_row(const CsvRow& row, const std::string& dir, const std::string& family,
                    const section::FoldingConstants& constants) {
  RowInput input;
  RowResult rr = row_header(row, family, input);
  if (!rr.skipped.empty()) return rr;
  const section::SectionSpec& spec = input.spec;
  const material::Material& mat = input.material;
  const bool strength_known = input.strength_known;
  rr.note = strength_known ? material::flow_stress_origin(mat)
                           : "strength not given: geometry only (fold length, lobes)";
  if (input.assumed_yield) rr.note += "; yield: the Hollomon law's 0.2 % proof stress";
  if (input.assumed_elastic) rr.note += "; E or density not given: steel's";
  section::AnalysisOptions opt;
  try {
    opt = row_options(row);
  } catch (const InvalidRow& e) {
    rr.skipped = invalid_row_reason(row, family, e);
    return rr;
  }
  opt.folding = constants;
  section::SectionResult res;
  try {
    res = section::analyse(spec, mat, opt);
  } catch (const section::GeometryError& e) {
    rr.skipped = "geometry: " + e.message;
    return rr;
  }
  auto add = [&](const std::string& q, double pred, std::optional<double> ref, double tol) {
    if (ref && *ref != 0) rr.comparisons.push_back({q, pred, *ref, tol});
  };
  if (strength_known) {
    add("mean_force_kN", res.mean_force, csv_number(row, "mean_force_kN"), 0.10);
    add("peak_force_kN", res.peak_force, csv_number(row, "peak_force_kN"), 0.0);
    if (res.crush) add("energy_kJ", res.crush->energy * 1e-3, csv_number(row, "energy_kJ"), 0.12);
    if (res.stop_distance) {
      // A striker the member cannot stop within its useful stroke compacts it: the prediction
      // is then that stroke, not a stop beyond the member's end (833 mm for a 250 mm tube).
      double stop = *res.stop_distance;
      if (res.stroke_check && res.stroke_check->bottoms_out &&
          csv_number(row, "stop_distance_mm")) {
        stop = std::min(stop, res.stroke_check->useful_stroke);
        rr.note += fmt::format(
            "; compacts: the striker is not stopped within the useful stroke "
            "({:.0f} mm)",
            res.stroke_check->useful_stroke);
      }
      add("stop_distance_mm", stop, csv_number(row, "stop_distance_mm"), 0.10);
    }
  }
  add("fold_length_mm", res.fold_length, csv_number(row, "fold_length_mm"), 0.15);
  if (res.crush) add("lobes", res.crush->lobes, csv_number(row, "lobes"), 0.10);
  const auto stop_reference = csv_number(row, "stop_distance_mm");
  const auto mean_reference = csv_number(row, "mean_force_kN");
  if (strength_known && opt.mass && opt.velocity && (stop_reference || mean_reference)) {
    // The drop again as a SuperBeam run, compared as the reference measures it: the largest
    // travel of the striker, and the energy it lost over that travel. Without the specimen's
    // length, a member long enough for the section module's own stop (never the reference's).
    rr.drop_test = true;
    const double length =
        opt.length.value_or(2 * res.stop_distance.value_or(0) + 4 * res.fold_length);
    // A striker that compacts the member and goes unstable on the stack, or a member too
    // short for one fold: the section module's figures stand, this one is not made.
    const auto failed = run_failure([&] {
      const DropRun run = superbeam_drop(spec, mat, *opt.mass, *opt.velocity, length, constants);
      add("stop_distance_superbeam_mm", run.max_travel_mm, stop_reference, 0.10);
      add("mean_force_superbeam_kN", run.absorbed_J / run.max_travel_mm, mean_reference, 0.10);
    });
    if (failed) rr.note += "; SuperBeam drop run not made: " + *failed;
  } else if (strength_known && opt.mass && opt.velocity && res.stroke_check) {
    rr.compaction_predicted = res.stroke_check->bottoms_out;
  }
  const std::string curve_path = dir + "/curves/" + rr.id + ".csv";
  std::vector<std::pair<double, double>> c;
  if (strength_known && opt.crush && std::filesystem::exists(curve_path)) {
    try {
      c = read_force_crush_curve(curve_path);
    } catch (const CurveProblem& e) {
      rr.note += std::string("; curve not used: ") + e.what();
    }
  }
  if (!c.empty()) {
    rr.reference_curve = c;
    constexpr int kPlotPoints = 600;  // a few points per mm: lobes of ~20 mm stay resolved
    for (int i = 0; i <= kPlotPoints; ++i) {
      const double d = *opt.crush * i / kPlotPoints;
      rr.predicted_curve.emplace_back(
          d, section::static_crush_response(res, d).force * res.dynamic_factor);
    }
    for (double frac : {0.5, 1.0}) {
      const double d = *opt.crush * frac;
      const auto ref = curve_energy(c, d);
      const double pred = section::static_crush_response(res, d).energy * res.dynamic_factor;
      add(frac < 1 ? "energy_half_kJ" : "energy_full_kJ", pred * 1e-3,
          ref ? std::optional<double>(*ref * 1e-3) : std::nullopt, 0.12);
    }
    add("later_peak_kN", res.later_peak_force * res.dynamic_factor,
        mean_later_peak(c, res.fold_length), 0.25);
  }
  if (const auto* c = rr.find("mean_force_kN")) {
    rr.flow_stress_MPa = res.flow_stress * 1e3;
    rr.implied_flow_stress_MPa = rr.flow_stress_MPa * c->reference / c->predicted;
  }
  if (rr.comparisons.empty() && !rr.compaction_predicted)
    rr.skipped = strength_known ? "nothing to compare: none of its reference outputs is one the "
                                  "program predicts from the row's data (energy_kJ and lobes "
                                  "need crush_mm, stop_distance_mm a mass and velocity)"
                                : "nothing to compare: without a strength only fold_length_mm "
                                  "and lobes (with crush_mm) are predicted";
  return rr;
}

// The first number followed by `unit` in `text` (e.g. "40 rad/s"), and then, when `then` is
// given, by letters and spaces up to `then` ("4 ms linear ramp"); nullopt when there is none.
// (Hand-parsed: GCC 12's <regex> trips -Wmaybe-uninitialized in the sanitizer build.)
std::optional<double> number_before(const std::string& text, const std::string& unit,
                                    const std::string& then = "") {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!digit(text[i]) || (i > 0 && (digit(text[i - 1]) || text[i - 1] == '.'))) continue;
    std::size_t j = i;
    while (j < text.size() && digit(text[j])) ++j;
    if (j < text.size() && text[j] == '.')
      for (++j; j < text.size() && digit(text[j]);) ++j;
    std::size_t k = j;
    while (k < text.size() && text[k] == ' ') ++k;
    if (text.compare(k, unit.size(), unit) != 0) continue;
    k += unit.size();
    if (!then.empty()) {
      while (k < text.size() && ((text[k] >= 'a' && text[k] <= 'z') || text[k] == ' ') &&
             text.compare(k, then.size(), then) != 0)
        ++k;
      if (text.compare(k, then.size(), then) != 0) continue;
    }
    return std::stod(text.substr(i, j - i));
  }
  return std::nullopt;
}

// The whole number n of a column named prefix + n + suffix ("moment_at_10_deg_kNm").
std::optional<double> number_in_name(const std::string& key, const std::string& prefix,
                                     const std::string& suffix) {
  if (key.size() <= prefix.size() + suffix.size() || key.compare(0, prefix.size(), prefix) != 0 ||
      key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string middle = key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
  if (!std::all_of(middle.begin(), middle.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::stod(middle);
}

// A bending row run as a one-SuperBeam cantilever with the loading its `loading` cell states:
// the tip turned at a rate in rad/s after a ramp of some ms, about the axis parallel to one side.
RowResult bending_row(const CsvRow& row, const std::string& dir, const std::string& family,
                      const section::FoldingConstants& constants) {
  constexpr double kPi = std::numbers::pi;
  RowInput input;
  RowResult rr = row_header(row, family, input);
  if (!rr.skipped.empty()) return rr;
  const std::string& loading = rr.loading;
  const auto rate = number_before(loading, "rad/s");
  const auto length = csv_number(row, "length_mm");
  if (!rate || !length) {
    rr.skipped =
        !length ? "no length_mm" : "loading not understood (no tip rotation rate in rad/s)";
    return rr;
  }
  if (!input.strength_known) {
    rr.skipped =
        "strength not given (yield_MPa, flow_stress_MPa, curve or ultimate_MPa with "
        "hardening_exponent): no moment to compare";
    return rr;
  }
  const double ramp = number_before(loading, "ms", "ramp").value_or(0.0);
  // The cantilever bends about the axis parallel to the section's width unless the loading
  // names the height's side or the axis of the other second moment; the section is then
  // turned, not its width and height swapped (which would make a hat of other proportions).
  const section::SectionSpec& spec = input.spec;
  bool about_height = false;
  std::optional<double> side = number_before(loading, "mm side");
  if (!side) side = number_before(loading, "-mm side");
  auto mentions = [&](const char* words) { return loading.find(words) != std::string::npos; };
  const bool major = mentions("major axis") || mentions("strong axis");
  const bool minor = mentions("minor axis") || mentions("weak axis");
  if (side) {
    const bool is_width = std::abs(*side - spec.width) < 1e-6;
    const bool is_height = std::abs(*side - spec.height) < 1e-6;
    if (!is_width && !is_height) {
      rr.skipped = fmt::format(
          "loading names the axis parallel to a {:g} mm side, which is neither width_mm nor "
          "height_mm",
          *side);
      return rr;
    }
    about_height = is_height && !is_width;
  } else if (major || minor) {
    const model::BeamSection b = model::thin_walled_section(spec);
    // Iy: about the axis parallel to the width (the height across it).
    about_height = major ? b.Iz > b.Iy : b.Iz < b.Iy;
  } else if (mentions("axis")) {
    // A section with equal second moments about every axis (a circle, a regular polygon, a
    // square tube or cell grid) bends alike about any: the default axis is as good as the one
    // named. Any other needs the axis known.
    const bool square =
        (spec.shape == section::Shape::rectangle || spec.shape == section::Shape::multicell) &&
        std::abs(spec.width - spec.height) < 1e-9 && spec.cells_x == spec.cells_y;
    if (spec.shape != section::Shape::circle && spec.shape != section::Shape::polygon && !square) {
      rr.skipped =
          "loading names an axis that is not understood (the axis parallel to the N mm "
          "side, or the major or minor axis)";
      return rr;
    }
  }
  rr.note = material::flow_stress_origin(input.material);
  if (input.assumed_yield) rr.note += "; yield: the Hollomon law's 0.2 % proof stress";
  // Far enough for every angle the row reports, and the end of the reference curve.
  double final_deg = 0;
  std::vector<std::pair<double, std::string>> at_angles, energy_to;  // degrees, column
  for (const auto& [key, value] : row) {
    if (const auto a = number_in_name(key, "moment_at_", "_deg_kNm"))
      at_angles.emplace_back(*a, key);
    if (const auto a = number_in_name(key, "energy_0_", "_deg_J")) energy_to.emplace_back(*a, key);
  }
  std::sort(at_angles.begin(), at_angles.end());
  for (const auto& a : at_angles) final_deg = std::max(final_deg, a.first);
  for (const auto& a : energy_to) final_deg = std::max(final_deg, a.first);
  const std::string curve_path = dir + "/curves/" + rr.id + ".csv";
  if (std::filesystem::exists(curve_path)) {
    try {
      rr.reference_curve = read_curve(curve_path, "rotation_deg", "moment_kNm");
    } catch (const CurveProblem& e) {
      rr.note += std::string("; curve not used: ") + e.what();
    }
    if (!rr.reference_curve.empty())
      final_deg = std::max(final_deg, rr.reference_curve.back().first);
  }
  if (final_deg <= 0) final_deg = 40;  // a peak alone: deep collapse begins well before 40 deg
  CantileverRun run;
  if (const auto failed = run_failure([&] {
        run = superbeam_cantilever(spec, input.material, *length, *rate * 1e-3, ramp,
                                   final_deg * kPi / 180, constants, about_height);
      })) {
    rr.skipped = "SuperBeam cantilever not run: " + *failed;
    return rr;
  }
  std::vector<std::pair<double, double>> curve;  // degrees, kN*m
  for (const auto& [deg, M] : run.moment_rotation) curve.emplace_back(deg, M * 1e-3);
  double peak = 0, peak_at = 0;
  for (const auto& [deg, M] : curve)
    if (M > peak) {
      peak = M;
      peak_at = deg;
    }
  auto add = [&](const std::string& q, std::optional<double> pred, std::optional<double> ref,
                 double tol) {
    if (pred && ref && *ref != 0) rr.comparisons.push_back({q, *pred, *ref, tol});
  };
  add("peak_moment_kNm", peak, csv_number(row, "peak_moment_kNm"), 0.10);
  add("rotation_at_peak_deg", peak_at, csv_number(row, "rotation_at_peak_deg"), 0.0);
  for (const auto& [deg, key] : at_angles)
    add(key, interpolate(curve, deg), csv_number(row, key), 0.15);
  for (const auto& [deg, key] : energy_to) {
    // kN*m x rad = kJ; the run's own steps, not the plotted points. A step that turned the tip
    // back (none does under a prescribed rotation) does no work here.
    double e = 0;
    for (std::size_t i = 1; i < curve.size() && curve[i - 1].first < deg; ++i) {
      if (curve[i].first <= curve[i - 1].first) continue;
      const double d1 = std::min(curve[i].first, deg);
      const double M1 = interpolate({curve[i - 1], curve[i]}, d1).value_or(curve[i].second);
      e += 0.5 * (curve[i - 1].second + M1) * (d1 - curve[i - 1].first) * kPi / 180 * 1e3;
    }
    add(key, e, csv_number(row, key), 0.10);
  }
  // The plot at the reference's spacing (0.2 deg): one point per step would be thousands.
  constexpr double kPlotSpacingDeg = 0.2;
  for (double deg = 0; deg <= final_deg + 1e-9; deg += kPlotSpacingDeg)
    if (const auto M = interpolate(curve, deg)) rr.predicted_curve.emplace_back(deg, *M);
  return rr;
}

}  // namespace

std::string table_schema(const std::vector<std::string>& header, std::string* problem) {
  if (has_all(header, kBendingColumns)) return "bending";
  if (has_all(header, kAxialColumns) &&
      std::any_of(kAxialOutputs.begin(), kAxialOutputs.end(),
                  [&](const std::string& k) { return has_all(header, {k}); }))
    return "axial";
  if (problem)
    *problem = "columns of neither schema of the folder's README: axial rows need " +
               joined(kAxialColumns) + " and one of " + joined(kAxialOutputs) +
               "; bending rows need " + joined(kBendingColumns);
  return "";
}

std::optional<double> mean_later_peak(const std::vector<std::pair<double, double>>& curve,
                                      double fold_length) {
  // 2 mm moving average, centred: the FE curves are sampled every 0.5 mm and carry contact noise.
  constexpr double kAverageWidth = 2.0;
  std::vector<double> smooth(curve.size());
  for (std::size_t i = 0, lo = 0, hi = 0; i < curve.size(); ++i) {
    const double x = curve[i].first;
    while (curve[lo].first < x - kAverageWidth / 2) ++lo;
    while (hi + 1 < curve.size() && curve[hi + 1].first <= x + kAverageWidth / 2) ++hi;
    double sum = 0;
    for (std::size_t j = lo; j <= hi; ++j) sum += curve[j].second;
    smooth[i] = sum / double(hi - lo + 1);
  }
  const double reach = 0.35 * fold_length;
  if (curve.empty() || !(fold_length > 0)) return std::nullopt;
  const double end = curve.back().first;
  double sum = 0;
  int peaks = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const double x = curve[i].first;
    if (x < fold_length || x > end - reach) continue;
    bool highest = true;
    for (std::size_t j = 0; j < curve.size() && highest; ++j)
      if (std::abs(curve[j].first - x) <= reach && smooth[j] > smooth[i]) highest = false;
    if (highest) {
      sum += smooth[i];
      ++peaks;
    }
  }
  if (!peaks) return std::nullopt;
  return sum / peaks;
}

std::vector<std::filesystem::path> validation_tables(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("no folder " + dir);
  std::vector<std::filesystem::path> tables;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      tables.push_back(entry.path());
  if (tables.empty()) throw std::runtime_error("no validation table (*.csv) in " + dir);
  std::sort(tables.begin(), tables.end());
  return tables;
}

void for_each_row(const std::filesystem::path& path, const std::function<void(const CsvRow&)>& f) {
  for (const auto& row : read_csv(path.string())) {
    try {
      f(row);
    } catch (const LocatedDataError&) {
      throw;  // a curve file's: it names its own file and line
    } catch (const DataError& e) {
      throw LocatedDataError(fmt::format("{}:{}: {}", path.string(), csv_line(row), e.what()));
    }
  }
}

Summary validate_directory(const std::string& dir, const ConstantsForRow& constants) {
  auto constants_of = [&](const CsvRow& row) {
    const auto it = row.find("id");
    return constants && it != row.end() ? constants(it->second)
                                        : section::calibrated_folding_constants();
  };
  Summary s;
  s.directory = dir;
  for (const auto& path : validation_tables(dir)) {
    TableFile file;
    file.name = path.filename().string();
    file.schema = table_schema(read_csv_header(path.string()), &file.problem);
    const std::string family = path.stem().string();
    if (!file.schema.empty())
      for_each_row(path, [&](const CsvRow& row) {
        ++file.rows;
        if (file.schema == "bending")
          s.bending.push_back(bending_row(row, dir, family, constants_of(row)));
        else
          s.rows.push_back(axial_row(row, dir, family, constants_of(row)));
      });
    s.files.push_back(file);
  }
  for (const auto& rr : s.rows) {
    if (const auto* c = rr.find("mean_force_kN")) {
      ++s.force_rows;
      s.force_within += c->passes();
      s.force_mean_abs_error += std::abs(c->error());
    }
    if (const auto* c = rr.find("fold_length_mm")) {
      ++s.fold_rows;
      s.fold_within += c->passes();
    }
    if (const auto* c = rr.find("lobes")) {
      ++s.lobe_rows;
      s.lobe_within += c->passes();
    }
    for (const char* q : {"energy_half_kJ", "energy_full_kJ"})
      if (const auto* c = rr.find(q)) {
        ++s.energy_points;
        s.energy_within += c->passes();
      }
  }
  if (s.force_rows) s.force_mean_abs_error /= s.force_rows;
  return s;
}

std::vector<Criterion> criteria(const Summary& s) {
  // Pooled over the rows of every table, as the issue states its figures.
  struct Pool {
    int n = 0, within = 0;
    double abs_sum = 0;
  };
  std::map<std::string, Pool> pool;
  for (const auto* rows : {&s.rows, &s.bending})
    for (const auto& r : *rows)
      for (const auto& c : r.comparisons) {
        Pool& p = pool[c.quantity == "energy_full_kJ" ? "energy_half_kJ" : c.quantity];
        ++p.n;
        p.within += c.tolerance > 0 && c.passes();
        p.abs_sum += std::abs(c.error());
      }
  std::vector<Criterion> out;
  auto fraction = [&](const std::string& q, const std::string& what, double target) {
    const Pool& p = pool[q];
    if (p.n) out.push_back({what, double(p.within) / p.n, target, true, "%", p.n});
  };
  fraction("mean_force_kN", "mean force within +-10 %, share of rows", 0.90);
  if (pool["mean_force_kN"].n)
    out.push_back({"mean force, mean absolute error",
                   pool["mean_force_kN"].abs_sum / pool["mean_force_kN"].n, 0.07, false, "%",
                   pool["mean_force_kN"].n});
  fraction("stop_distance_mm", "stop distance (section module) within +-10 %", 0.90);
  fraction("stop_distance_superbeam_mm", "stop distance (SuperBeam run) within +-10 %", 0.90);
  fraction("fold_length_mm", "fold length within +-15 %", 1.0);
  fraction("energy_half_kJ", "energy at half and full crush within +-12 %", 1.0);
  fraction("later_peak_kN", "later-lobe peaks within +-25 % of the curve's mean later peak", 1.0);
  fraction("peak_moment_kNm", "bending peak within +-10 %", 1.0);
  for (const auto& [q, p] : pool)
    if (number_in_name(q, "moment_at_", "_deg_kNm"))
      fraction(q, "bending " + q + " within +-15 %", 1.0);
  for (const auto& [q, p] : pool)
    if (number_in_name(q, "energy_0_", "_deg_J"))
      fraction(q, "bending " + q + " within +-10 %", 1.0);
  return out;
}

const QuantityStats* FamilyStats::find(const std::string& q) const {
  for (const auto& x : quantities)
    if (x.quantity == q) return &x;
  return nullptr;
}

std::vector<FamilyStats> family_statistics(const Summary& s) {
  std::vector<FamilyStats> out;
  auto family = [&](const std::string& name, const std::string& schema) -> FamilyStats& {
    for (auto& f : out)
      if (f.family == name) return f;
    out.push_back({name, schema, 0, {}});
    return out.back();
  };
  for (const auto& f : s.files)
    if (!f.schema.empty()) family(f.name.substr(0, f.name.size() - 4), f.schema).rows = f.rows;
  for (const auto* rows : {&s.rows, &s.bending})
    for (const auto& r : *rows)
      for (const auto& c : r.comparisons) {
        FamilyStats& f = family(r.family, rows == &s.rows ? "axial" : "bending");
        auto it = std::find_if(f.quantities.begin(), f.quantities.end(),
                               [&](const QuantityStats& q) { return q.quantity == c.quantity; });
        if (it == f.quantities.end()) {
          f.quantities.push_back({c.quantity, c.tolerance, 0, 0, 0, 0, 0, 0, 0});
          it = f.quantities.end() - 1;
        }
        const double e = c.error();
        ++it->n;
        it->within_tolerance += c.tolerance > 0 && c.passes();
        it->within_10 += std::abs(e) <= 0.10;
        it->within_15 += std::abs(e) <= 0.15;
        it->mean_error += e;
        it->mean_abs_error += std::abs(e);
        it->max_abs_error = std::max(it->max_abs_error, std::abs(e));
      }
  for (auto& f : out)
    for (auto& q : f.quantities)
      if (q.n) {
        q.mean_error /= q.n;
        q.mean_abs_error /= q.n;
      }
  return out;
}

}  // namespace macrocrash::validation
