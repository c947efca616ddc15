// Design checks of a section for progressive axial folding; rules in docs/design-checks.md.
#include "macrocrash/section/design_checks.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <optional>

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

// Rule 1's angle limits are compared with a tolerance: an equilateral triangle's corners come out
// at 59.99999... and 60.00000... deg, and a strict '<' warned on two of its three identical
// corners.
constexpr double kAngleToleranceDeg = 1e-6;

// Advised limits are printed to 0.1 mm and rounded towards the safe side: an "at most" down, an
// "at least" up (a pitch "at most 21.3 mm" with H = 21.276 mm still warned).
double round_down_01(double x) {
  return std::floor(x * 10 + 1e-9) / 10;
}
double round_up_01(double x) {
  return std::ceil(x * 10 - 1e-9) / 10;
}

// A fix that changes a wall's width changes the fold half-length H it was measured against
// (H ~ t^(1/3) C^(2/3)), so the width it names is solved on the changed section. A width change
// is a cut across the wall at its middle: every point beyond the cut moves along the wall, so
// the wall (and every wall the same cut crosses: both 12 mm sides of a 100 x 12 tube, as its
// height would) changes width and no angle changes.
struct WidthCut {
  Point middle, direction;  // direction: unit, along the wall, sign fixed so equal cuts compare
  double width = 0;         // the wall's present width
};

WidthCut width_cut(const WallGraph& g, int w) {
  const Point a = g.nodes[g.walls[w].a].p, b = g.nodes[g.walls[w].b].p;
  Point d = (b - a).normalized();
  if (d.x() < -1e-12 || (std::abs(d.x()) <= 1e-12 && d.y() < 0)) d = -d;
  return {(a + b) / 2, d, g.walls[w].length};
}

// The section with the walls of `cuts` at width `width`, as a walls section (a rectangle or a
// hat turned into its polylines and weld lines).
SectionSpec with_width(const SectionSpec& spec, const std::vector<WidthCut>& cuts, double width) {
  SectionSpec out = spec;
  if (spec.shape != Shape::walls) {
    out.shape = Shape::walls;
    out.polylines = shape_polylines(spec);
    out.spotwelds = shape_spotwelds(spec);
  }
  auto moved = [&](const Point& p) {
    Point q = p;
    for (const auto& c : cuts)
      if ((p - c.middle).dot(c.direction) > 1e-9 * std::max(1.0, c.width))
        q += (width - c.width) * c.direction;
    return q;
  };
  for (auto& pl : out.polylines)
    for (auto& p : pl.points) p = moved(p);
  for (auto& sw : out.spotwelds) {
    sw.a = moved(sw.a);
    sw.b = moved(sw.b);
  }
  return out;
}

// The cuts that change `walls`, one per line across the section (walls 2 and 3 of a 100 x 12
// tube share theirs).
std::vector<WidthCut> cuts_of(const WallGraph& g, const std::vector<int>& walls) {
  std::vector<WidthCut> cuts;
  for (int w : walls) {
    const WidthCut c = width_cut(g, w);
    const bool known = std::any_of(cuts.begin(), cuts.end(), [&](const WidthCut& k) {
      return (k.direction - c.direction).norm() < 1e-9 &&
             std::abs((k.middle - c.middle).dot(c.direction)) < 1e-9 * std::max(1.0, c.width);
    });
    if (!known) cuts.push_back(c);
  }
  return cuts;
}

// The width the walls need for `clears(width, H of the changed section)`, the nearest to their
// present width (which does not clear): at least it (`widen`) or at most it, rounded to 0.1 mm
// on the safe side and checked to clear as rounded; none when no such width is found.
std::optional<double> solve_width(const CheckInput& in, const std::vector<int>& walls, bool widen,
                                  const std::function<bool(double, double)>& clears) {
  const auto cuts = cuts_of(in.graph, walls);
  const double present = cuts.front().width;
  auto clears_at = [&](double width) {
    if (!(width > 0)) return false;
    try {
      return clears(width, fold_half_length(with_width(in.spec, cuts, width), in.options.folding));
    } catch (const GeometryError&) {  // the change makes walls cross or vanish
      return false;
    }
  };
  // Bracket: `fails` does not clear, `passes` does.
  double fails = present, passes = present;
  bool found = false;
  for (int k = 0; k < 40 && !found; ++k) {
    passes = widen ? passes * 1.25 : passes / 1.25;
    found = clears_at(passes);
    if (!found) fails = passes;
  }
  if (!found) return std::nullopt;
  for (int k = 0; k < 60 && std::abs(passes - fails) > 1e-7 * present; ++k) {
    const double mid = (passes + fails) / 2;
    (clears_at(mid) ? passes : fails) = mid;
  }
  double advised = widen ? round_up_01(passes) : round_down_01(passes);
  for (int k = 0; k < 5 && !clears_at(advised); ++k) advised += widen ? 0.1 : -0.1;
  if (!clears_at(advised)) return std::nullopt;
  return advised;
}

constexpr double kInfiniteArm = 1e300;

bool same_width(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(a, b);
}
}  // namespace

std::vector<Finding> design_checks(const CheckInput& in, const SectionResult& r) {
  std::vector<Finding> out;
  auto add = [&](const char* sev, std::string where, std::string msg, std::string fix) {
    out.push_back({sev, std::move(where), std::move(msg), std::move(fix)});
  };
  const auto& g = in.graph;
  const double H = r.fold_half_length;
  auto is_free_edge = [&](const Wall& wall) {
    return g.nodes[wall.a].walls.size() == 1 || g.nodes[wall.b].walls.size() == 1;
  };
  // The walls each width rule flags, so that a fix changes all the walls alike at once (both
  // flanges of a hat, as its `flange` would): rule 2, 2b and 3.
  std::vector<int> narrow, wide, wide_flanges;
  for (int w = 0; w < int(g.walls.size()); ++w) {
    const auto& wall = g.walls[std::size_t(w)];
    if (is_free_edge(wall)) {
      if (wall.length > 2 * H) wide_flanges.push_back(w);
    } else {
      if (wall.length < H) narrow.push_back(w);
      if (wall.length > 5 * H) wide.push_back(w);
    }
  }
  auto alike = [&](const std::vector<int>& flagged, const std::vector<int>& walls) {
    std::vector<int> group;
    for (int f : flagged)
      for (int w : walls)
        if (same_width(g.walls[std::size_t(f)].length, g.walls[std::size_t(w)].length)) {
          group.push_back(f);
          break;
        }
    for (int w : walls)
      if (std::find(group.begin(), group.end(), w) == group.end()) group.push_back(w);
    std::sort(group.begin(), group.end());
    return group;
  };
  // Solved once per rule and set of walls (the seven 60 mm faces of a two-cell section share).
  std::map<std::pair<int, std::vector<int>>, std::optional<double>> solved;
  auto solved_width = [&](int rule, const std::vector<int>& walls, bool widen,
                          const std::function<bool(double, double)>& clears) {
    const auto key = std::make_pair(rule, walls);
    auto it = solved.find(key);
    if (it == solved.end()) it = solved.emplace(key, solve_width(in, walls, widen, clears)).first;
    return it->second;
  };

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
        if (deg < 45 - kAngleToleranceDeg) {
          add("error", sfe_where(er),
              fmt::format(FMT_COMPILE("central angle {:.1f} deg is too sharp: the "
                                      "lobes of the two walls touch as they fold"),
                          deg),
              "open the angle to at least 60 deg");
        } else if (deg < 60 - kAngleToleranceDeg) {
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
            // The walls to widen: this corner's arms shorter than the roll, with every wall as
            // wide as one of them at another such corner.
            std::vector<int> short_walls, rolled_walls;
            for (std::size_t a = 0; a < 2; ++a)
              if (er.arm_lengths[a] < roll) short_walls.push_back(el.walls[a]);
            for (std::size_t e2 = 0; e2 < in.decomposition.elements.size(); ++e2) {
              const auto& el2 = in.decomposition.elements[e2];
              if (el2.walls.size() != 2) continue;
              for (int p2 : el2.pairs) {
                const auto& q = in.decomposition.pairs[p2];
                if (folds_symmetric(q, in.wall_sign) || q.free_arm) continue;
                const double roll2 = H * std::tan(q.central_angle / 2);
                for (std::size_t a = 0; a < 2; ++a)
                  if (r.sfe[e2].arm_lengths[a] < roll2) rolled_walls.push_back(el2.walls[a]);
              }
            }
            const std::vector<int> widened = alike(rolled_walls, short_walls);
            const double half_angle = p.central_angle / 2;
            const auto width = solved_width(
                10 + pidx, widened, true, [&, half_angle](double wall_width, double H_changed) {
                  double shorter = kInfiniteArm;
                  for (std::size_t a = 0; a < 2; ++a)
                    shorter = std::min(shorter, std::find(widened.begin(), widened.end(),
                                                          el.walls[a]) != widened.end()
                                                    ? wall_width / 2
                                                    : er.arm_lengths[a]);
                  return H_changed * std::tan(half_angle) <= shorter;
                });
            const double advised = width.value_or(round_up_01(2 * roll));
            add("warning", sfe_where(er),
                fmt::format(
                    FMT_COMPILE(
                        "the asymmetric fold rolls H tan(phi0) = {:.1f} mm of wall round the "
                        "corner but the shorter arm is {:.1f} mm: neighbouring lobes interfere"),
                    roll, arm),
                // A smaller angle only where it stays clear of check 1's sharp corners (60 deg):
                // a 3 mm wall's corner "below 14 deg" would be an error there. The width is
                // the one that clears this check on the widened section (its H grows with it).
                max_deg >= 60
                    ? fmt::format(FMT_COMPILE("reduce the central angle below {:.0f} deg or widen "
                                              "the adjacent walls to at least {:.1f} mm"),
                                  std::floor(max_deg), advised)
                    : fmt::format(FMT_COMPILE("widen the adjacent walls to at least {:.1f} mm"),
                                  advised));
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
      const bool free_edge = is_free_edge(wall);
      const double t = wall.thickness;
      const std::vector<int> this_wall{int(w)};
      if (!free_edge) {
        if (wall.length < H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE(
                      "wall {:.1f} mm is narrower than the fold half-length H = {:.1f} mm: the "
                      "lobes of its two corners overlap (internal contact)"),
                  wall.length, H),
              fmt::format(
                  FMT_COMPILE("widen the wall to at least {:.1f} mm or merge the two corners"),
                  solved_width(2, alike(narrow, this_wall), true,
                               [](double width, double H_changed) { return width >= H_changed; })
                      .value_or(round_up_01(H))));
        if (wall.length > 5 * H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE("wall {:.1f} mm is wider than 5 H = {:.1f} mm: it may form an extra "
                              "lobe across its width and fold irregularly"),
                  wall.length, 5 * H),
              fmt::format(FMT_COMPILE("add a bead or a corner so that no face exceeds {:.1f} mm"),
                          solved_width(
                              3, alike(wide, this_wall), false,
                              [](double width, double H_changed) { return width <= 5 * H_changed; })
                              .value_or(round_down_01(5 * H))));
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
              fmt::format(FMT_COMPILE("narrow the flange to at most {:.1f} mm"),
                          solved_width(
                              4, alike(wide_flanges, this_wall), false,
                              [](double width, double H_changed) { return width <= 2 * H_changed; })
                              .value_or(round_down_01(2 * H))));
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
              fmt::format(FMT_COMPILE("reduce the pitch to at most H = {:.1f} mm"),
                          round_down_01(H)));
        else if (p > H)
          add("warning", wall_where(g, w),
              fmt::format(
                  FMT_COMPILE(
                      "spot-weld pitch {:.2f} mm exceeds the fold half-length H = {:.2f} mm: "
                      "some half-folds hold no weld"),
                  p, H),
              fmt::format(FMT_COMPILE("reduce the pitch to at most {:.1f} mm"), round_down_01(H)));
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
              std::floor(r.critical_length)));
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
                // Up: 1103 mm for the 1103.07 mm needed still bottomed out ("0.00 kJ left").
                std::ceil(longer));
          }());
    }
  }
  // 6. Trigger (design-checks.md rule 6).
  const double ratio = r.peak_force / r.static_mean_force;
  if (ratio > 2) {
    // Dent one set of the lobe pattern (in and out alternate: two opposite faces of a square
    // tube), as deep as half to one of its own thickness. Which set the wall list shows folding
    // inward is the solution's choice and follows the order the walls are listed in (a 100 x 50
    // tube's trigger moved from its 100 mm to its 50 mm faces with the walls listed backwards),
    // so the set is chosen on geometry alone: the one with the widest wall (dents there are the
    // shallower change to the mean force), of equal widths the one with the thickest wall (it
    // carries the larger share of the peak the trigger is to lower), and of equal thicknesses
    // too the one holding the wall whose middle is lowest (smallest z, then y).
    struct WallSet {
      std::vector<const WallResult*> walls;
      double width = 0, thickness = 0;
      double low_z = kInfiniteArm, low_y = kInfiniteArm;
    };
    WallSet folds_in, folds_out;
    for (const auto& w : r.walls) {
      WallSet* set = w.first_lobe == "in"    ? &folds_in
                     : w.first_lobe == "out" ? &folds_out
                                             : nullptr;
      if (!set) continue;
      set->walls.push_back(&w);
      set->width = std::max(set->width, w.length);
      set->thickness = std::max(set->thickness, w.thickness * w.plies);
      const double y = (w.y0 + w.y1) / 2, z = (w.z0 + w.z1) / 2;
      if (z < set->low_z - 1e-9 || (std::abs(z - set->low_z) <= 1e-9 && y < set->low_y)) {
        set->low_z = z;
        set->low_y = y;
      }
    }
    auto ties = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); };
    auto first_is_chosen = [&](const WallSet& a, const WallSet& b) {
      if (!ties(a.width, b.width)) return a.width > b.width;
      if (!ties(a.thickness, b.thickness)) return a.thickness > b.thickness;
      if (std::abs(a.low_z - b.low_z) > 1e-9) return a.low_z < b.low_z;
      return a.low_y <= b.low_y;
    };
    std::vector<const WallResult*> dented;
    // What the text says of the chosen set: the wall list's first-lobe column may show it
    // folding outward, and the dents then make it the inward set (either is a solution).
    std::string chosen_set = "the walls that fold inward in the first lobe";
    if (folds_in.walls.empty() || folds_out.walls.empty()) {
      // Every wall folds the same way: all of them, a groove round the cell.
      for (const auto& w : r.walls)
        if (!w.first_lobe.empty()) dented.push_back(&w);
      chosen_set = "every wall folds the same way in the first lobe";
    } else if (first_is_chosen(folds_in, folds_out)) {
      dented = folds_in.walls;
    } else {
      dented = folds_out.walls;
      const char* why = !ties(folds_in.width, folds_out.width) ? "with the widest wall"
                        : !ties(folds_in.thickness, folds_out.thickness)
                            ? "of equal widths, with the thickest wall"
                            : "of equal widths and thicknesses, with the lowest wall";
      chosen_set = fmt::format(
          "the set of the lobe pattern {}, shown folding outward in the wall list's first lobe: "
          "the dents make it fold inward and the other set outward",
          why);
    }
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
            : fmt::format(FMT_COMPILE("inward dents on {} {} ({}; numbers as in the wall list)"),
                          dented.size() == 1 ? "wall" : "walls", names, chosen_set);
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
