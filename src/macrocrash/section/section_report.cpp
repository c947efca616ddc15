// Section analysis output in JSON, CSV and text; internal units (kN, mm, J, GPa) are converted
// to the units named in each key.
#include "macrocrash/section/section_report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace macrocrash::section {

nlohmann::json to_json(const SectionResult& r) {
  using nlohmann::json;
  json j;
  j["name"] = r.name;
  j["shape"] = r.shape;
  j["folding_model"] = r.folding_model;
  j["flow_stress_MPa"] = r.flow_stress * 1e3;
  j["flow_stress_origin"] = r.flow_stress_origin;
  j["representative_strain"] = r.representative_strain;
  j["mean_force_kN"] = r.mean_force;
  j["static_mean_force_kN"] = r.static_mean_force;
  j["dynamic_factor"] = r.dynamic_factor;
  j["strain_rate_per_s"] = r.strain_rate * 1e3;
  j["fold_length_mm"] = r.fold_length;
  j["fold_half_length_mm"] = r.fold_half_length;
  j["effective_crush_ratio"] = r.effective_crush_ratio;
  j["effective_crush_per_lobe_mm"] = r.effective_crush_per_lobe;
  j["peak_force_kN"] = r.peak_force;
  j["dynamic_peak_force_kN"] = r.peak_force * r.dynamic_factor;
  j["later_peak_force_kN"] = r.later_peak_force;
  j["stack_height_per_fold_mm"] = r.stack_height_per_fold;
  j["squash_load_kN"] = r.squash_load;
  j["folding_mechanism_force_kN"] = r.folding_mechanism_force;
  j["area_mm2"] = r.area;
  j["perimeter_mm"] = r.perimeter;
  j["mass_per_length_kg_per_m"] = r.mass_per_length * 1e3;
  if (r.euler_load > 0) {
    j["euler_load_kN"] = r.euler_load;
    j["critical_length_mm"] = r.critical_length;
  }
  j["walls"] = json::array();
  for (const auto& w : r.walls)
    j["walls"].push_back({{"id", w.id},
                          {"start_mm", {w.y0, w.z0}},
                          {"end_mm", {w.y1, w.z1}},
                          {"length_mm", w.length},
                          {"thickness_mm", w.thickness},
                          {"plies", w.plies},
                          {"role", w.role},
                          {"first_lobe", w.first_lobe}});
  j["sfe"] = json::array();
  for (const auto& e : r.sfe) {
    j["sfe"].push_back(
        {{"id", e.node + 1},
         {"kind", e.kind},
         {"position_mm", {e.y, e.z}},
         {"angle_deg", e.angles_deg.size() == 1 ? json(e.angles_deg[0]) : json(e.angles_deg)},
         {"arm_lengths_mm", e.arm_lengths},
         {"thickness_mm", e.thickness},
         {"H_mm", e.H},
         {"r_mm", e.r},
         {"mode", e.mode},
         {"mean_force_kN", e.mean_force}});
  }
  j["findings"] = json::array();
  for (const auto& f : r.findings)
    j["findings"].push_back(
        {{"severity", f.severity}, {"where", f.where}, {"message", f.message}, {"fix", f.fix}});
  if (r.crush) {
    j["crush"] = {{"distance_mm", r.crush->distance},
                  {"lobes", r.crush->lobes},
                  {"energy_kJ", r.crush->energy * 1e-3},
                  {"sea_kJ_per_kg", r.crush->sea * 1e-3},
                  {"crush_force_efficiency", r.crush->crush_force_efficiency}};
  }
  if (r.stop_distance) j["stop_distance_mm"] = *r.stop_distance;
  if (r.stroke_check) {
    // stop_distance_mm stays the crush the striker needs; bottoms_out says the member is too
    // short for it.
    const StrokeCheck& c = *r.stroke_check;
    j["bottoms_out"] = c.bottoms_out;
    j["useful_stroke_mm"] = c.useful_stroke;
    j["kinetic_energy_J"] = c.kinetic_energy;
    if (c.bottoms_out) {
      j["absorbable_energy_J"] = c.absorbable_energy;
      j["excess_energy_J"] = c.kinetic_energy - c.absorbable_energy;
    }
  }
  return j;
}

std::string curve_csv(const SectionResult& r) {
  std::string s = "crush_mm,force_kN,energy_kJ\n";
  for (const auto& p : r.curve)
    s += fmt::format("{:.6g},{:.6g},{:.6g}\n", p.crush, p.force, p.energy * 1e-3);
  return s;
}

std::string text_report(const SectionResult& r) {
  std::string s;
  s += fmt::format("Section {} ({})\n", r.name.empty() ? "(unnamed)" : r.name, r.shape);
  s += fmt::format("Folding model: {}\n\n", r.folding_model);
  if (!r.walls.empty()) {
    // The numbers the findings use ("wall 3 ...", "dents on walls 2 and 4").
    s += fmt::format("{:>4} {:>16} {:>16} {:>11} {:>7} {:>5} {:<7} {}\n", "wall", "from [mm]",
                     "to [mm]", "length [mm]", "t [mm]", "plies", "role", "first lobe");
    for (const auto& w : r.walls)
      s += fmt::format("{:>4} {:>16} {:>16} {:>11.1f} {:>7.2f} {:>5} {:<7} {}\n", w.id,
                       fmt::format("({:.1f}, {:.1f})", w.y0, w.z0),
                       fmt::format("({:.1f}, {:.1f})", w.y1, w.z1), w.length, w.thickness, w.plies,
                       w.role, w.first_lobe);
    s += "\n";
  }
  if (!r.sfe.empty()) {
    s += fmt::format("{:>4} {:<15} {:>16} {:>18} {:>14} {:>7} {:>7} {:<11} {:>9}\n", "SFE", "kind",
                     "angle [deg]", "arms [mm]", "t [mm]", "H [mm]", "r [mm]", "mode", "Pm [kN]");
    for (const auto& e : r.sfe) {
      std::string angles, arms, thicknesses;
      for (double a : e.angles_deg) angles += fmt::format("{}{:.0f}", angles.empty() ? "" : "/", a);
      for (double a : e.arm_lengths) arms += fmt::format("{}{:.1f}", arms.empty() ? "" : "/", a);
      // Each arm's, as the arms (a junction's flange pair is thicker than its webs); one figure
      // when they are all equal.
      const bool equal = std::all_of(e.thickness.begin(), e.thickness.end(),
                                     [&](double t) { return t == e.thickness.front(); });
      for (std::size_t k = 0; k < (equal ? std::size_t(1) : e.thickness.size()); ++k)
        thicknesses += fmt::format("{}{:.2f}", k == 0 ? "" : "/", e.thickness[k]);
      s += fmt::format("{:>4} {:<15} {:>16} {:>18} {:>14} {:>7.2f} {:>7.2f} {:<11} {:>9.2f}\n",
                       e.node + 1, e.kind, angles, arms, thicknesses, e.H, e.r, e.mode,
                       e.mean_force);
    }
    s += "\n";
  }
  auto row = [&](const char* label, double v, const char* unit, int prec = 2) {
    s += fmt::format("  {:<34} {:>10.{}f} {}\n", label, v, prec, unit);
  };
  s += "Results\n";
  row("flow stress", r.flow_stress * 1e3, "MPa", 1);
  s += fmt::format("  {:<34} {}\n", "  from", r.flow_stress_origin);
  row("mean crushing force (static)", r.static_mean_force, "kN");
  if (r.dynamic_factor != 1.0) {
    row("dynamic factor", r.dynamic_factor, "", 3);
    row("mean crushing force (dynamic)", r.mean_force, "kN");
  }
  row("peak (first-fold) force", r.peak_force, "kN");
  if (r.dynamic_factor != 1.0) row("peak force (dynamic)", r.peak_force * r.dynamic_factor, "kN");
  row("peak of the later lobes", r.later_peak_force, "kN");
  row("squash load (area x flow stress)", r.squash_load, "kN");
  if (r.folding_mechanism_force > r.squash_load)
    row("folding mechanism force (capped)", r.folding_mechanism_force, "kN");
  row("fold length 2H", r.fold_length, "mm");
  row("effective crushing distance ratio", r.effective_crush_ratio, "", 3);
  row("crush per lobe", r.effective_crush_per_lobe, "mm");
  row("mass per length", r.mass_per_length * 1e3, "kg/m", 3);
  if (r.euler_load > 0) {
    row("Euler load (clamped ends)", r.euler_load, "kN", 1);
    row("critical length (Euler = peak)", r.critical_length, "mm", 0);
  }
  if (r.crush) {
    row("crush distance", r.crush->distance, "mm", 1);
    row("lobes", r.crush->lobes, "", 1);
    row("energy absorbed", r.crush->energy * 1e-3, "kJ", 3);
    row("specific energy absorption", r.crush->sea * 1e-3, "kJ/kg", 2);
    row("crush force efficiency", r.crush->crush_force_efficiency, "", 3);
  }
  if (r.stroke_check && r.stroke_check->bottoms_out) {
    const StrokeCheck& c = *r.stroke_check;
    s += fmt::format("  {:<34} not reached: bottoms out (needs {:.1f} mm)\n",
                     "stop distance of the striker", r.stop_distance.value_or(0));
    row("useful stroke kappa L", c.useful_stroke, "mm", 1);
    row("kinetic energy of the striker", c.kinetic_energy * 1e-3, "kJ", 3);
    row("energy over the useful stroke", c.absorbable_energy * 1e-3, "kJ", 3);
    row("excess energy (bottoming out)", (c.kinetic_energy - c.absorbable_energy) * 1e-3, "kJ", 3);
  } else if (r.stop_distance) {
    row("stop distance of the striker", *r.stop_distance, "mm", 1);
    if (r.stroke_check) row("useful stroke kappa L", r.stroke_check->useful_stroke, "mm", 1);
  }
  s += "\nFindings\n";
  for (const auto& f : r.findings)
    s += fmt::format("  [{}] {}: {}\n      fix: {}\n", f.severity, f.where, f.message, f.fix);
  return s;
}

}  // namespace macrocrash::section
