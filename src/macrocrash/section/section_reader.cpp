// Section-file reader; see section_reader.hpp. Bounds reject absurd values (a 1 km wall) with
// a message instead of computing nonsense.
#include "macrocrash/section/section_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace macrocrash::section {
namespace {

using yaml_input::Reader;
namespace u = macrocrash::units;

constexpr double kMaxDimension = 10000;   // mm: a 10 m section is surely a unit mistake
constexpr double kMaxThickness = 100;     // mm
constexpr double kThinnestWall = 1e-3;    // mm
constexpr double kMaxStress = 5;          // GPa
constexpr double kMaxModulus = 1000;      // GPa
constexpr double kSoftestModulus = 1e-3;  // GPa (1 MPa: rubber)
constexpr double kMaxDensity = 25e-6;     // kg/mm^3 (25 g/cm^3)

using Keys = std::vector<std::string_view>;
Keys with(Keys base, const Keys& extra) {
  base.insert(base.end(), extra.begin(), extra.end());
  return base;
}

Point read_point(const Reader& in, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) in.fail(n, key, "expected a point [y, z]");
  return {in.quantity(n[0], key, u::kLength), in.quantity(n[1], key, u::kLength)};
}

}  // namespace

SectionSpec read_section_map(const Reader& in, const YAML::Node& s, const std::string& key,
                             std::initializer_list<std::string_view> extra) {
  if (!s.IsMap()) in.fail(s, key, "expected a map");
  const YAML::Node shape_node = in.require(s, key, "shape");
  const std::string shape = in.string(shape_node, key + ".shape");
  SectionSpec spec;
  if (s["name"]) spec.name = in.string(s["name"], key + ".name");
  const std::vector<std::string> shapes{"rectangle",  "circle",    "polygon", "hat",
                                        "double_hat", "multicell", "walls"};
  auto dim = [&](const char* k) {
    return in.positive(in.require(s, key, k), key + "." + k, u::kLength, kMaxDimension);
  };
  // A wall thinner than a micrometre is no sheet metal, and its folding has no solution
  // (1e-300 mm came out as "no compatible folding pattern" with no place in the file).
  auto thin_check = [&](const char* k, double t) {
    if (t > 0 && t < kThinnestWall)
      in.fail(
          s[k], key + "." + k,
          fmt::format("'{}' is implausibly thin (below {:g} mm)", s[k].Scalar(), kThinnestWall));
    return t;
  };
  auto thick = [&](const char* k) {
    return thin_check(k,
                      in.positive(in.require(s, key, k), key + "." + k, u::kLength, kMaxThickness));
  };
  auto opt_thick = [&](const char* k) {
    return thin_check(k, in.optional_positive(s, key, k, u::kLength, kMaxThickness).value_or(0.0));
  };
  const Keys common{"shape", "name", "length"};
  const Keys extras(extra);
  if (shape == "rectangle") {
    in.expect_map(s, key, with(with(common, {"width", "height", "thickness"}), extras));
    spec.shape = Shape::rectangle;
    spec.width = dim("width");
    spec.height = dim("height");
    spec.thickness = thick("thickness");
  } else if (shape == "circle") {
    in.expect_map(s, key, with(with(common, {"diameter", "thickness"}), extras));
    spec.shape = Shape::circle;
    spec.diameter = dim("diameter");
    spec.thickness = thick("thickness");
    if (spec.thickness >= spec.diameter / 2)
      in.fail(s["thickness"], key + ".thickness", "must be smaller than the radius");
  } else if (shape == "polygon") {
    in.expect_map(s, key, with(with(common, {"sides", "side", "thickness"}), extras));
    spec.shape = Shape::polygon;
    spec.sides = in.integer(in.require(s, key, "sides"), key + ".sides", 3, 64);
    spec.side = dim("side");
    spec.thickness = thick("thickness");
  } else if (shape == "hat" || shape == "double_hat") {
    const bool single = shape == "hat";
    in.expect_map(s, key,
                  with(with(common, {"width", "height", "flange", "thickness", "spotweld_pitch",
                                     "plate_thickness"}),
                       extras));
    if (!single && s["plate_thickness"])
      in.fail(s["plate_thickness"], key + ".plate_thickness", "a double hat has no plate");
    spec.shape = single ? Shape::hat : Shape::double_hat;
    spec.width = dim("width");
    spec.height = dim("height");
    spec.flange = dim("flange");
    spec.thickness = thick("thickness");
    spec.plate_thickness = single ? opt_thick("plate_thickness") : 0.0;
    spec.spotweld_pitch = dim("spotweld_pitch");
  } else if (shape == "multicell") {
    in.expect_map(
        s, key,
        with(with(common, {"width", "height", "cells", "thickness", "web_thickness"}), extras));
    spec.shape = Shape::multicell;
    spec.width = dim("width");
    spec.height = dim("height");
    const YAML::Node cells = in.require(s, key, "cells");
    if (!cells.IsSequence() || cells.size() != 2)
      in.fail(cells, key + ".cells", "expected [nx, ny]");
    spec.cells_x = in.integer(cells[0], key + ".cells", 1, 20);
    spec.cells_y = in.integer(cells[1], key + ".cells", 1, 20);
    spec.thickness = thick("thickness");
    spec.web_thickness = opt_thick("web_thickness");
  } else if (shape == "walls") {
    in.expect_map(s, key, with(with(common, {"walls", "spotwelds"}), extras));
    spec.shape = Shape::walls;
    const YAML::Node walls = in.require(s, key, "walls");
    std::vector<std::pair<YAML::Node, std::string>> thickness_nodes;  // per polyline
    if (!walls.IsSequence() || walls.size() == 0)
      in.fail(walls, key + ".walls", "expected a list of polylines");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const std::string k = key + ".walls[" + std::to_string(i) + "]";
      const YAML::Node w = walls[i];
      in.expect_map(w, k, {"points", "closed", "thickness"});
      Polyline pl;
      const YAML::Node pts = in.require(w, k, "points");
      if (!pts.IsSequence()) in.fail(pts, k + ".points", "expected a list of [y, z] points");
      for (const auto& p : pts) pl.points.push_back(read_point(in, p, k + ".points"));
      pl.closed = w["closed"] ? in.boolean(w["closed"], k + ".closed") : false;
      if (pl.points.size() < 2) in.fail(pts, k + ".points", "a polyline needs at least two points");
      if (pl.closed && pl.points.size() < 3)
        in.fail(pts, k + ".points", "a closed polyline needs at least three points");
      const std::size_t segs = pl.closed ? pl.points.size() : pl.points.size() - 1;
      const YAML::Node t = in.require(w, k, "thickness");
      if (t.IsSequence()) {
        if (t.size() != segs)
          in.fail(t, k + ".thickness",
                  "expected one thickness per segment (" + std::to_string(segs) + "), got " +
                      std::to_string(t.size()));
        for (const auto& ti : t)
          pl.thickness.push_back(in.positive(ti, k + ".thickness", u::kLength, kMaxThickness));
      } else {
        pl.thickness.assign(segs, in.positive(t, k + ".thickness", u::kLength, kMaxThickness));
      }
      for (const auto& p : pl.points)
        if (p.cwiseAbs().maxCoeff() > kMaxDimension)
          in.fail(pts, k + ".points", "a point lies more than 10 m from the origin");
      // As the other shapes' walls: no sheet thinner than a micrometre, and none thicker than
      // half the section's smallest extent (a 1e-4 mm walls section came out at 2e-6 kN, a 60 mm
      // wall on a 54 mm box was taken as thin-walled).
      for (const double tj : pl.thickness)
        if (tj < kThinnestWall)
          in.fail(t, k + ".thickness",
                  fmt::format("{:g} mm is implausibly thin (below {:g} mm)", tj, kThinnestWall));
      thickness_nodes.emplace_back(t, k + ".thickness");
      spec.polylines.push_back(std::move(pl));
    }
    {
      double lo_y = 1e300, hi_y = -1e300, lo_z = 1e300, hi_z = -1e300;
      for (const auto& pl : spec.polylines)
        for (const auto& q : pl.points) {
          lo_y = std::min(lo_y, q.x());
          hi_y = std::max(hi_y, q.x());
          lo_z = std::min(lo_z, q.y());
          hi_z = std::max(hi_z, q.y());
        }
      // A single flat wall (a strip) has no depth: its length is its extent.
      const double extent = std::max(hi_y - lo_y, hi_z - lo_z),
                   other = std::min(hi_y - lo_y, hi_z - lo_z);
      const double smallest = other > 0 ? other : extent;
      for (std::size_t i = 0; i < spec.polylines.size(); ++i)
        for (const double tj : spec.polylines[i].thickness)
          if (2 * tj > smallest)
            in.fail(thickness_nodes[i].first, thickness_nodes[i].second,
                    fmt::format("{:g} mm is not thin-walled: more than half the section's smallest "
                                "extent ({:g} mm)",
                                tj, smallest));
    }
    if (const YAML::Node sw = s["spotwelds"]) {
      if (!sw.IsSequence()) in.fail(sw, key + ".spotwelds", "expected a list");
      for (std::size_t i = 0; i < sw.size(); ++i) {
        const std::string k = key + ".spotwelds[" + std::to_string(i) + "]";
        in.expect_map(sw[i], k, {"points", "pitch"});
        const YAML::Node pts = in.require(sw[i], k, "points");
        if (!pts.IsSequence() || pts.size() != 2)
          in.fail(pts, k + ".points", "expected two points");
        SpotWeldLine line{
            read_point(in, pts[0], k + ".points"), read_point(in, pts[1], k + ".points"),
            in.positive(in.require(sw[i], k, "pitch"), k + ".pitch", u::kLength, kMaxDimension)};
        spec.spotwelds.push_back(line);
      }
    }
  } else {
    const std::string hint = yaml_input::closest(shape, shapes);
    in.fail(shape_node, key + ".shape",
            "unknown shape '" + shape + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                "; one of rectangle, circle, polygon, hat, double_hat, multicell, walls");
  }
  if (spec.thickness > 0) {
    const double smallest = spec.shape == Shape::circle    ? spec.diameter
                            : spec.shape == Shape::polygon ? spec.side
                                                           : std::min(spec.width, spec.height);
    if (spec.thickness * 2 > smallest)
      in.fail(s["thickness"], key + ".thickness",
              "is not thin-walled: more than half the smallest section dimension");
  }
  return spec;
}

material::Material read_material_map(const Reader& in, const YAML::Node& m, const std::string& key,
                                     std::initializer_list<std::string_view> extra) {
  in.expect_map(m, key,
                with({"E", "density", "yield", "ultimate", "hardening_exponent", "curve",
                      "flow_stress", "strain_rate", "name"},
                     Keys(extra)));
  material::Material mat;
  mat.E = in.positive(in.require(m, key, "E"), key + ".E", u::kStress, kMaxModulus);
  // Softer than rubber is no solid a beam stands for (E = 1e-300 GPa ran into a step of 0).
  if (mat.E < kSoftestModulus)
    in.fail(m["E"], key + ".E",
            fmt::format("'{}' is implausibly small (below {:g} GPa, softer than rubber)",
                        m["E"].Scalar(), kSoftestModulus));
  mat.density =
      in.positive(in.require(m, key, "density"), key + ".density", u::kDensity, kMaxDensity);
  mat.yield = in.positive(in.require(m, key, "yield"), key + ".yield", u::kStress, kMaxStress);
  // A yield strain above 1 is no metal, nor any solid: E or yield is in the wrong unit.
  if (mat.yield > mat.E)
    in.fail(m["yield"], key + ".yield",
            fmt::format("{:g} MPa is above E ({:g} MPa): a yield strain above 1 (is a unit wrong?)",
                        mat.yield * 1e3, mat.E * 1e3));
  mat.ultimate = in.optional_positive(m, key, "ultimate", u::kStress, kMaxStress);
  if (mat.ultimate && *mat.ultimate < mat.yield)
    in.fail(m["ultimate"], key + ".ultimate", "must not be below the yield stress");
  if (const YAML::Node n = m["hardening_exponent"]) {
    const double v = in.ratio(n, key + ".hardening_exponent");
    if (!(v > 0 && v < 1)) in.fail(n, key + ".hardening_exponent", "must lie between 0 and 1");
    // The Hollomon law is fitted at necking, to the ultimate strength: alone it was ignored.
    if (!mat.ultimate)
      in.fail(n, key + ".hardening_exponent",
              "needs 'ultimate' (the Hollomon law sigma = K eps^n is fitted to it at necking)");
    mat.hardening_exponent = v;
  }
  mat.flow_stress = in.optional_positive(m, key, "flow_stress", u::kStress, kMaxStress);
  if (const YAML::Node c = m["curve"]) {
    // Each gives the hardening on its own and the curve was taken over the others (over it,
    // flow_stress), silently: the material would not be the one the user reads in the file.
    for (const char* other : {"ultimate", "hardening_exponent"})
      if (m[other])
        in.fail(m[other], key + "." + other,
                fmt::format("'curve' and '{}' both give the hardening, and with a curve '{}' "
                            "is ignored: keep the curve, or drop it for 'ultimate' with "
                            "'hardening_exponent' (the Hollomon law)",
                            other, other));
    if (m["flow_stress"])
      in.fail(m["flow_stress"], key + ".flow_stress",
              "'flow_stress' and 'curve' conflict: the given flow stress replaces the one the "
              "curve gives, which is then ignored; keep 'flow_stress' to set it, or the curve to "
              "have it derived");
    if (!c.IsSequence() || c.size() == 0)
      in.fail(c, key + ".curve", "expected a list of [plastic strain, true stress]");
    for (const auto& p : c) {
      if (!p.IsSequence() || p.size() != 2)
        in.fail(p, key + ".curve", "expected [plastic strain, true stress]");
      const double eps = in.ratio(p[0], key + ".curve");
      const double sig = in.positive(p[1], key + ".curve", u::kStress, kMaxStress);
      if (eps < 0) in.fail(p[0], key + ".curve", "plastic strain must not be negative");
      if (!mat.curve.empty() && eps <= mat.curve.back().first)
        in.fail(p[0], key + ".curve", "plastic strains must increase");
      // At no plastic strain the curve is the yield stress: two different ones leave the
      // material undefined (which does the beam yield at, which does the fold flow at?).
      if (eps == 0 && std::abs(sig - mat.yield) > 0.05 * mat.yield)
        in.fail(p[1], key + ".curve",
                fmt::format("starts at {:g} MPa at no plastic strain, but yield is {:g} MPa",
                            sig * 1e3, mat.yield * 1e3));
      mat.curve.emplace_back(eps, sig);
    }
  }
  if (const YAML::Node r = m["strain_rate"]) {
    in.expect_map(r, key + ".strain_rate", {"D", "q"});
    material::CowperSymonds cs;
    cs.D = in.positive(in.require(r, key + ".strain_rate", "D"), key + ".strain_rate.D", u::kRate,
                       1e12);
    const YAML::Node qn = in.require(r, key + ".strain_rate", "q");
    (void)in.ratio(qn, key + ".strain_rate.q");  // no unit, angles included
    cs.q = in.positive(qn, key + ".strain_rate.q", u::kDimensionless, 100);
    // 1/q is a power of the strain rate: q = 1e-300 overflowed the rate factor to inf.
    if (cs.q < 0.1)
      in.fail(r["q"], key + ".strain_rate.q", "is implausibly small (below 0.1; metals: 1-12)");
    mat.strain_rate = cs;
  }
  return mat;
}

void check_section_geometry(const Reader& in, const YAML::Node& s, const std::string& key,
                            const SectionSpec& spec) {
  // Geometry that cannot fold is bad input too: report it at the polyline or weld it names.
  if (spec.shape == Shape::circle) return;
  try {
    (void)build_wall_graph(spec);
  } catch (const GeometryError& e) {
    YAML::Node at = s;
    const auto open = e.where.find('['), close = e.where.find(']');
    if (open != std::string::npos && close != std::string::npos) {
      const std::string list = e.where.substr(0, open);
      const int index = std::stoi(e.where.substr(open + 1, close - open - 1));
      if (s[list] && s[list].IsSequence() && index < int(s[list].size())) at = s[list][index];
    }
    in.fail(at, key + "." + e.where, e.message);
  }
}

SectionInput read_section_file(const std::string& path) {
  const YAML::Node root = yaml_input::load_file(path);
  const Reader in(path);
  in.expect_map(root, "", {"section", "material"});
  SectionInput out;
  const YAML::Node s = in.require(root, "", "section");
  if (s.Mark().line >= 0) {
    out.line = s.Mark().line + 1;
    out.column = s.Mark().column + 1;
  }
  out.spec = read_section_map(in, s, "section", {});
  check_section_geometry(in, s, "section", out.spec);
  if (s["length"]) out.length = in.positive(s["length"], "section.length", u::kLength, 1e6);
  out.material = read_material_map(in, in.require(root, "", "material"), "material", {});
  return out;
}

}  // namespace macrocrash::section
