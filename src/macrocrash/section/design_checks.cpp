// Design checks of a section for progressive axial folding; rules in docs/design-checks.md.
#include "macrocrash/section/design_checks.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace macrocrash::section {
namespace {

using std::numbers::pi;

std::string wall_where(const WallGraph& g, int w) {
  const auto& wall = g.walls[w];
  const Point a = g.nodes[wall.a].p, b = g.nodes[wall.b].p;
  return fmt::format(FMT_COMPILE("wall {} ({:.1f}, {:.1f})-({:.1f}, {:.1f})"), w + 1, a.x(), a.y(),
                     b.x(), b.y());
}

std::string sfe_where(const ElementResult& e) {
  return fmt::format(FMT_COMPILE("SFE {} ({} at y={:.1f}, z={:.1f})"), e.node + 1, e.kind, e.y,
                     e.z);
}

}  // namespace

std::vector<Finding> design_checks(const CheckInput& in, const SectionResult& r) {
  std::vector<Finding> out;
  auto add = [&](const char* sev, std::string where, std::string msg, std::string fix) {
    out.push_back({sev, std::move(where), std::move(msg), std::move(fix)});
  };
  const auto& g = in.graph;
  const double H = r.fold_half_length;

  // 0. Squashing instead of folding (docs/derivations.md §4.1, design-checks.md rule 0).
  if (r.folding_mechanism_force > r.squash_load)
    add("warning", "section",
        fmt::format(
            FMT_COMPILE(
                "the folding mechanism needs {:.1f} kN, more than the squash load A sigma0 = "
                "{:.1f} kN: the walls are too thick for their width to fold progressively; "
                "the section squashes and its mean force is capped at the squash load"),
            r.folding_mechanism_force, r.squash_load),
        g.circular ? "a larger diameter-to-thickness ratio D/t"
                   : "thinner walls or wider faces (a larger width-to-thickness ratio C/t)");

  if (!g.circular) {
    // 1. Central angles (derivations.md §2.2, design-checks.md rule 1).
    for (std::size_t e = 0; e < in.decomposition.elements.size(); ++e) {
      const auto& el = in.decomposition.elements[e];
      const auto& er = r.sfe[e];
      for (int pidx : el.pairs) {
        const auto& p = in.decomposition.pairs[pidx];
        const double deg = p.central_angle * 180 / pi;
        if (deg < 45) {
          add("error", sfe_where(er),
              fmt::format(FMT_COMPILE("central angle {:.1f} deg is too sharp: the "
                                      "lobes of the two walls touch as they fold"),
                          deg),
              "open the angle to at least 60 deg");
        } else if (deg < 60) {
          add("warning", sfe_where(er),
              fmt::format(FMT_COMPILE("central angle {:.1f} deg is sharp: the "
                                      "walls come close to contact in each lobe"),
                          deg),
              "open the angle to at least 60 deg");
        }
        if (!folds_symmetric(p, in.wall_sign) && !p.free_arm && el.walls.size() == 2) {
          const double roll = H * std::tan(p.central_angle / 2);
          const double arm = std::min(er.arm_lengths[0], er.arm_lengths[1]);
          if (roll > arm) {
            const double max_deg = 2 * std::atan(arm / H) * 180 / pi;
            add("warning", sfe_where(er),
                fmt::format(
                    FMT_COMPILE(
                        "the asymmetric fold rolls H tan(phi0) = {:.1f} mm of wall round the "
                        "corner but the shorter arm is {:.1f} mm: neighbouring lobes interfere"),
                    roll, arm),
                // A smaller angle only where it stays clear of check 1's sharp corners (60 deg):
                // a 3 mm wall's corner "below 14 deg" would be an error there.
                max_deg >= 60
                    ? fmt::format(FMT_COMPILE("reduce the central angle below {:.0f} deg or widen "
                                              "the adjacent walls to at least {:.1f} mm"),
                                  max_deg, 2 * roll)
                    : fmt::format(FMT_COMPILE("widen the adjacent walls to at least {:.1f} mm"),
                                  2 * roll));
          }
        }
        if (el.walls.size() == 2 && deg > 170)
          add("info", sfe_where(er),
              fmt::format(FMT_COMPILE("central angle {:.0f} deg is nearly flat: the "
                                      "corner folds as part of a wall"),
                          deg),
              "none needed");
      }
      if (er.r > 0 && er.r < er.thickness[0] * 0.5)
        add("warning", sfe_where(er),
            fmt::format(
                FMT_COMPILE("rolling radius {:.2f} mm is below half the wall thickness: the walls "
                            "are too thick for the folding mechanism (C/t too small)"),
                er.r),
            "use thinner walls or wider faces");
      if (er.mode == "mixed" || (er.mode == "symmetric" && el.walls.size() == 2))
        add("info", sfe_where(er),
            "folds extensionally (symmetric lobes): the corner line stretches in every lobe; this "
            "pattern needs the lower force here but folds less regularly than alternating lobes",
            "central angles nearer 90 deg and an even number of faces per cell let every corner "
            "fold asymmetrically");
    }
    // 2. Wall widths against the fold length (design-checks.md rule 2).
    for (std::size_t w = 0; w < g.walls.size(); ++w) {
      const auto& wall = g.walls[w];
      const bool free_edge = g.nodes[wall.a].walls.size() == 1 || g.nodes[wall.b].walls.size() == 1;
      const double t = wall.thickness;
      if (!free_edge) {
        if (wall.length < H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE(
                      "wall {:.1f} mm is narrower than the fold half-length H = {:.1f} mm: the "
                      "lobes of its two corners overlap (internal contact)"),
                  wall.length, H),
              fmt::format(
                  FMT_COMPILE("widen the wall to at least {:.1f} mm or merge the two corners"), H));
        if (wall.length > 5 * H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE("wall {:.1f} mm is wider than 5 H = {:.1f} mm: it may form an extra "
                              "lobe across its width and fold irregularly"),
                  wall.length, 5 * H),
              fmt::format(FMT_COMPILE("add a bead or a corner so that no face exceeds {:.1f} mm"),
                          5 * H));
        if (wall.length / t > 100)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE("width-to-thickness ratio {:.1f} is above 100: elastic buckling "
                              "and irregular folding are likely"),
                  wall.length / t),
              "thicker sheet or narrower faces");
      } else {
        // 3. Flanges.
        if (wall.length > 2 * H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE("flange {:.1f} mm is wider than the fold length 2H = {:.1f} mm: it "
                              "buckles on its own wavelength"),
                  wall.length, 2 * H),
              fmt::format(FMT_COMPILE("narrow the flange to at most {:.1f} mm"), 2 * H));
        if (wall.spotweld_pitch > 0 && wall.length < 12)
          add("info", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE("flange {:.1f} mm is narrower than 12 mm, the usual minimum for "
                              "resistance spot welding"),
                  wall.length),
              "widen the flange to 12-15 mm");
      }
      // 4. Spot welds against the fold length.
      if (wall.spotweld_pitch > 0) {
        const double p = wall.spotweld_pitch;
        if (p > 2 * H)
          add("error", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE(
                      "spot-weld pitch {:.2f} mm exceeds the fold length 2H = {:.2f} mm: the "
                      "flanges separate inside a lobe"),
                  p, 2 * H),
              fmt::format(FMT_COMPILE("reduce the pitch to at most H = {:.1f} mm"), H));
        else if (p > H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE(
                      "spot-weld pitch {:.2f} mm exceeds the fold half-length H = {:.2f} mm: "
                      "some half-folds hold no weld"),
                  p, H),
              fmt::format(FMT_COMPILE("reduce the pitch to at most {:.1f} mm"), H));
      }
    }
  }
  // 5. Global buckling (theory.md §1.9).
  if (in.options.length) {
    const double L = *in.options.length;
    const double peak = r.peak_force * r.dynamic_factor;  // with a velocity, the dynamic peak
    if (r.euler_load < peak)
      add("error", "member",
          fmt::format(
              FMT_COMPILE(
                  "peak force {:.1f} kN{} exceeds the Euler load {:.1f} kN of the {:.0f} mm "
                  "member (clamped ends): it bends globally instead of folding"),
              peak, r.dynamic_factor != 1.0 ? " (dynamic)" : "", r.euler_load, L),
          fmt::format(
              FMT_COMPILE("shorten the member below the critical length {:.0f} mm, stiffen the "
                          "section, or trigger it to lower the peak force"),
              r.critical_length));
    else
      add("info", "member",
          fmt::format(
              FMT_COMPILE("length {:.0f} mm is below the critical length {:.0f} mm for global "
                          "buckling at the peak force (Euler load {:.0f} kN)"),
              L, r.critical_length, r.euler_load),
          "none needed");
    if (r.crush && r.crush->distance > r.effective_crush_ratio * L)
      add("warning", "member",
          fmt::format(
              FMT_COMPILE(
                  "crush {:.0f} mm exceeds the useful stroke kappa L = {:.0f} mm: the folds "
                  "compact"),
              r.crush->distance, r.effective_crush_ratio * L),
          "a longer member or a shorter stroke");
    // 5c. A striker the useful stroke cannot stop (design-checks.md rule 5c).
    if (r.stroke_check && r.stroke_check->bottoms_out) {
      const StrokeCheck& c = *r.stroke_check;
      add("warning", "member",
          fmt::format(
              FMT_COMPILE(
                  "kinetic energy {:.2f} kJ exceeds the {:.2f} kJ the member absorbs over its "
                  "useful stroke kappa L = {:.0f} mm: the striker bottoms out with {:.2f} kJ "
                  "left, the folds compact and the force rises steeply; the stop distance "
                  "{:.0f} mm is not reached"),
              c.kinetic_energy * 1e-3, c.absorbable_energy * 1e-3, c.useful_stroke,
              (c.kinetic_energy - c.absorbable_energy) * 1e-3, r.stop_distance.value_or(0)),
          [&] {
            const double longer = r.stop_distance.value_or(0) / r.effective_crush_ratio;
            // A member that long may buckle globally: then the section, not the length.
            if (r.critical_length > 0 && longer > r.critical_length)
              return fmt::format(
                  FMT_COMPILE("a stronger section or less impact energy (a member long enough, "
                              "{:.0f} mm, would be beyond the {:.0f} mm critical length for "
                              "global buckling)"),
                  longer, r.critical_length);
            return fmt::format(
                FMT_COMPILE("a member of at least {:.0f} mm (kappa L above the stop distance), "
                            "a stronger section, or less impact energy"),
                longer);
          }());
    }
  }
  // 6. Trigger (design-checks.md rule 6).
  const double ratio = r.peak_force / r.static_mean_force;
  if (ratio > 2) {
    // Dent the walls that fold inward in the first lobe (one set of the pattern: two opposite
    // faces of a square tube), as deep as half to one of their own thickness.
    // Of the pattern's two sets (in and out alternate, and which is which is the solution's
    // choice), the one of the widest walls: the advice must not depend on the order the walls
    // are listed in (a 100 x 50 tube's trigger moved from its 100 mm to its 50 mm faces with the
    // walls listed backwards). Dents there are the shallower change to the section's mean force.
    std::vector<const WallResult*> dented, other;
    double in_width = 0, out_width = 0;
    for (const auto& w : r.walls) {
      if (w.first_lobe == "in") {
        dented.push_back(&w);
        in_width = std::max(in_width, w.length);
      } else if (w.first_lobe == "out") {
        other.push_back(&w);
        out_width = std::max(out_width, w.length);
      }
    }
    if (!other.empty() && out_width > in_width * (1 + 1e-9)) dented.swap(other);
    if (dented.empty())  // every wall folds the same way: all of them, a groove round the cell
      for (const auto& w : r.walls)
        if (!w.first_lobe.empty()) dented.push_back(&w);
    double t_min = in.spec.thickness, t_max = in.spec.thickness;
    std::string names;
    if (!dented.empty()) {
      t_min = t_max = dented.front()->thickness;
      for (std::size_t k = 0; k < dented.size(); ++k) {
        names += (k == 0                   ? ""
                  : k + 1 == dented.size() ? " and "
                                           : ", ") +
                 std::to_string(dented[k]->id);
        t_min = std::min(t_min, dented[k]->thickness);
        t_max = std::max(t_max, dented[k]->thickness);
      }
    }
    const std::string where_dent =
        g.circular ? "an axisymmetric groove round the tube"
        : dented.empty()
            ? "dents on one set of the walls that fold the same way"
            : fmt::format(
                  FMT_COMPILE(
                      "inward dents on {} {} (the walls that fold inward in the first lobe; "
                      "numbers as in the wall list)"),
                  dented.size() == 1 ? "wall" : "walls", names);
    add("warning", "section",
        fmt::format(
            FMT_COMPILE("first-fold peak {:.1f} kN is {:.1f} times the mean force: folding may "
                        "start anywhere, or the member may bend"),
            r.peak_force, ratio),
        fmt::format(
            FMT_COMPILE(
                "trigger it: {} at {:.1f} mm (H) from the loaded end, depth {:.1f}-{:.1f} mm "
                "(0.5-1 wall thickness)"),
            where_dent, H, 0.5 * t_min, t_max));
  } else {
    add("info", "section",
        fmt::format(
            FMT_COMPILE("peak-to-mean force ratio {:.1f}: folding starts without a trigger"),
            ratio),
        "none needed");
  }
  return out;
}

}  // namespace macrocrash::section
