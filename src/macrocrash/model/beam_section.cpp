// Beam section properties; see beam_section.hpp. Sources: Roark's Formulas for Stress and Strain
// (7th ed., Table 10.7 case 4) for the torsion constant of a solid rectangle; Bredt–Batho for
// closed thin-walled cells, one or many (J = 4 A^2 / \oint ds/t for one cell, fully plastic
// torque 2 A t tau_y; docs/derivations.md §11); Neal, "The Plastic Methods of Structural
// Analysis" for plastic moduli and the sand-heap torque of a rectangle
// (T_p = tau_y h^2 (3b - h) / 6, h <= b).
#include "macrocrash/model/beam_section.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace macrocrash::model {
namespace {

constexpr double pi = std::numbers::pi;

struct Segment {
  double ya, za, yb, zb, length, thickness;  // thickness of all plies together
};

std::vector<Segment> segments_of(const section::WallGraph& g) {
  std::vector<Segment> s;
  for (const auto& w : g.walls) {
    const auto& a = g.nodes[w.a].p;
    const auto& b = g.nodes[w.b].p;
    s.push_back({a.x(), a.y(), b.x(), b.y(), w.length, w.thickness * w.plies});
  }
  return s;
}

// Material area of the segments on the side coord > c (coord: 0 for y, 1 for z).
double area_above(const std::vector<Segment>& segs, int coord, double c) {
  double a = 0;
  for (const auto& s : segs) {
    const double p = coord ? s.za : s.ya, q = coord ? s.zb : s.yb;
    const double lo = std::min(p, q), hi = std::max(p, q);
    double fraction;
    if (c <= lo)
      fraction = 1;
    else if (c >= hi)
      fraction = 0;
    else
      fraction = (hi - c) / (hi - lo);
    a += fraction * s.length * s.thickness;
  }
  return a;
}

// Plastic section modulus about the line coord = const that halves the area: sum t * |d| ds.
double plastic_modulus(const std::vector<Segment>& segs, int coord, double total_area) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : segs) {
    lo = std::min({lo, coord ? s.za : s.ya, coord ? s.zb : s.yb});
    hi = std::max({hi, coord ? s.za : s.ya, coord ? s.zb : s.yb});
  }
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (area_above(segs, coord, mid) > 0.5 * total_area ? lo : hi) = mid;
  }
  const double c = 0.5 * (lo + hi);
  double Z = 0;
  for (const auto& s : segs) {
    const double da = (coord ? s.za : s.ya) - c, db = (coord ? s.zb : s.yb) - c;
    double mean_abs;
    if (da * db >= 0)
      mean_abs = 0.5 * std::abs(da + db);
    else  // the segment crosses the axis: two triangles
      mean_abs = (da * da + db * db) / (2 * (std::abs(da) + std::abs(db)));
    Z += s.thickness * s.length * mean_abs;
  }
  return Z;
}

struct Torsion {
  double J = 0, Zt = 0;
};

// St Venant torsion of a thin-walled section over the cells of its wall graph, whichever
// polylines the walls came from (docs/derivations.md §11). Closed part, Bredt–Batho: a constant
// shear flow q_i circulates counter-clockwise round each cell i, a wall between cells l (on its
// left) and r carries q_l - q_r, and compatibility of the warping round each cell at the twist
// rate theta' is sum over its walls of (q_i - q_other) \int ds/t = 2 A_i G theta'; with
// G theta' = 1 the flows solve F q = 2A and J = T / (G theta') = sum 2 A_i q_i. Walls with no
// cell on either side, or the same cell on both, are open strips: b t^3 / 3 per ply. Plastic:
// the wall between l and r yields at |q_l - q_r| = tau_y t; the largest torque sum 2 A_i q_i
// under these limits (q = 0 outside) has every q_i at its own bound, the shortest path from
// outside to cell i with the walls' thicknesses as lengths, because shortest-path values
// satisfy every wall's limit together; open strips add the sand-heap b t^2 / 2 per ply.
Torsion thin_walled_torsion(const section::WallGraph& g) {
  Torsion out;
  const auto n_cells = Eigen::Index(g.cells.size());
  Eigen::MatrixXd flexibility = Eigen::MatrixXd::Zero(n_cells, n_cells);  // \int ds/t terms
  Eigen::VectorXd twice_area(n_cells);
  for (Eigen::Index i = 0; i < n_cells; ++i) twice_area(i) = 2 * g.cells[std::size_t(i)].area;
  const int outside = int(n_cells);  // the outside as a node of the cells' adjacency
  struct Link {
    int from, to;
    double thickness;  // shear capacity of the wall per unit tau_y
  };
  std::vector<Link> links;
  for (const auto& w : g.walls) {
    if (w.left_cell < 0 && w.right_cell < 0) {
      for (const auto& piece : w.pieces)
        for (double t : piece.plies) {
          out.J += piece.length * t * t * t / 3;
          out.Zt += piece.length * t * t / 2;
        }
      continue;
    }
    // Plies side by side carry the shear flow together; pieces follow one another.
    double ds_over_t = 0, thinnest = std::numeric_limits<double>::infinity();
    for (const auto& piece : w.pieces) {
      double t = 0;
      for (double ply : piece.plies) t += ply;
      ds_over_t += piece.length / t;
      thinnest = std::min(thinnest, t);
    }
    const int l = w.left_cell, r = w.right_cell;
    if (l >= 0) flexibility(l, l) += ds_over_t;
    if (r >= 0) flexibility(r, r) += ds_over_t;
    if (l >= 0 && r >= 0) {
      flexibility(l, r) -= ds_over_t;
      flexibility(r, l) -= ds_over_t;
    }
    links.push_back({l < 0 ? outside : l, r < 0 ? outside : r, thinnest});
  }
  if (n_cells == 0) return out;
  const Eigen::VectorXd shear_flow = flexibility.ldlt().solve(twice_area);
  out.J += twice_area.dot(shear_flow);
  // Shortest paths from outside (Bellman-Ford: a handful of cells and walls).
  std::vector<double> distance(std::size_t(n_cells) + 1, std::numeric_limits<double>::infinity());
  distance[std::size_t(outside)] = 0;
  for (bool relaxed = true; relaxed;) {
    relaxed = false;
    for (const auto& link : links)
      for (const auto& [a, b] : {std::pair{link.from, link.to}, std::pair{link.to, link.from}})
        if (distance[std::size_t(a)] + link.thickness < distance[std::size_t(b)]) {
          distance[std::size_t(b)] = distance[std::size_t(a)] + link.thickness;
          relaxed = true;
        }
  }
  // Every cell has walls, and every wall leads to another cell or outside: all finite.
  for (Eigen::Index i = 0; i < n_cells; ++i) out.Zt += twice_area(i) * distance[std::size_t(i)];
  return out;
}

// A circle of radius r as 32 points on it (the wall contact reads the lowest of them: within
// r (1 - cos(pi/32)) = 0.5 % of r).
std::vector<std::array<double, 2>> circle_outline(double r) {
  std::vector<std::array<double, 2>> out;
  for (int k = 0; k < 32; ++k)
    out.push_back({r * std::cos(2 * pi * k / 32), r * std::sin(2 * pi * k / 32)});
  return out;
}

}  // namespace

BeamSection solid_rectangle_section(double width, double height) {
  BeamSection s;
  s.shape = "solid_rectangle";
  s.area = width * height;
  s.Iy = width * height * height * height / 12;
  s.Iz = height * width * width * width / 12;
  const double a = std::max(width, height), b = std::min(width, height);
  s.J = a * b * b * b * (1.0 / 3 - 0.21 * (b / a) * (1 - std::pow(b / a, 4) / 12));
  s.Zy = width * height * height / 4;
  s.Zz = height * width * width / 4;
  s.Zt = b * b * (3 * a - b) / 6;
  for (double y : {-width / 2, width / 2})
    for (double z : {-height / 2, height / 2}) s.outline.push_back({y, z});
  return s;
}

BeamSection solid_circle_section(double diameter) {
  BeamSection s;
  s.shape = "solid_circle";
  const double d = diameter;
  s.area = pi * d * d / 4;
  s.Iy = s.Iz = pi * std::pow(d, 4) / 64;
  s.J = pi * std::pow(d, 4) / 32;
  s.Zy = s.Zz = d * d * d / 6;
  s.Zt = pi * d * d * d / 12;
  s.outline = circle_outline(d / 2);
  return s;
}

BeamSection thin_walled_section(const section::SectionSpec& spec) {
  using section::Shape;
  BeamSection s;
  s.shape = section::shape_name(spec.shape);
  s.thin_walled = spec;
  if (spec.shape == Shape::circle) {
    const double R = spec.diameter / 2, t = spec.thickness;
    s.area = 2 * pi * R * t;
    s.Iy = s.Iz = pi * R * R * R * t;
    s.J = 2 * pi * R * R * R * t;
    s.Zy = s.Zz = 4 * R * R * t;
    s.Zt = 2 * pi * R * R * t;
    // A thin tube's shear area is half its area (the projection below, integrated round it).
    s.shear_area_y = s.shear_area_z = 0.5 * s.area;
    s.outline = circle_outline(R + t / 2);
    return s;
  }
  const section::WallGraph g = section::build_wall_graph(spec);
  const std::vector<Segment> segs = segments_of(g);
  double A = 0, Sy = 0, Sz = 0;
  for (const auto& w : segs) {
    const double a = w.length * w.thickness;
    A += a;
    Sy += a * 0.5 * (w.ya + w.yb);
    Sz += a * 0.5 * (w.za + w.zb);
  }
  const double yc = Sy / A, zc = Sz / A;
  for (const auto& w : segs) {
    const double a = w.length * w.thickness;
    const double za = w.za - zc, zb = w.zb - zc, ya = w.ya - yc, yb = w.yb - yc;
    s.Iy += a * (za * za + za * zb + zb * zb) / 3;
    s.Iz += a * (ya * ya + ya * yb + yb * yb) / 3;
    s.Iyz += a * (2 * ya * za + ya * zb + yb * za + 2 * yb * zb) / 6;
    // A wall carries the shear along its own direction: its area times the square of the
    // direction's component (a box's webs for the shear across its flanges; docs/derivations.md
    // §8, "Shear flexibility").
    const double dy = w.yb - w.ya, dz = w.zb - w.za, l2 = dy * dy + dz * dz;
    s.shear_area_y += a * dy * dy / l2;
    s.shear_area_z += a * dz * dz / l2;
  }
  s.area = A;
  // The walls' ends with half their thickness around them (a box per end).
  for (const auto& w : segs)
    for (const auto& [y, z] : {std::pair{w.ya, w.za}, std::pair{w.yb, w.zb}})
      for (double dy : {-0.5, 0.5})
        for (double dz : {-0.5, 0.5})
          s.outline.push_back({y - yc + dy * w.thickness, z - zc + dz * w.thickness});
  s.Zy = plastic_modulus(segs, 1, A);
  s.Zz = plastic_modulus(segs, 0, A);
  const Torsion torsion = thin_walled_torsion(g);
  s.J = torsion.J;
  s.Zt = torsion.Zt;
  return s;
}

BeamSection principal_thin_walled_section(const section::SectionSpec& spec) {
  BeamSection s = thin_walled_section(spec);
  // Sections drawn symmetric about y or z have Iyz at round-off; a square has every axis
  // principal, so only a product of inertia that matters against Iy + Iz turns the section.
  if (spec.shape != section::Shape::walls || std::abs(s.Iyz) <= 1e-6 * (s.Iy + s.Iz)) return s;
  // Coordinates on axes turned by phi: y' = y cos + z sin, z' = -y sin + z cos, whose product of
  // inertia (Iy - Iz) sin(2 phi) / 2 + Iyz cos(2 phi) vanishes at tan(2 phi) = 2 Iyz / (Iz - Iy).
  const double phi = 0.5 * std::atan2(2 * s.Iyz, s.Iz - s.Iy);
  const double c = std::cos(phi), sn = std::sin(phi);
  auto turn = [&](const section::Point& p) {
    return section::Point(p.x() * c + p.y() * sn, -p.x() * sn + p.y() * c);
  };
  section::SectionSpec turned = spec;
  for (auto& line : turned.polylines)
    for (auto& p : line.points) p = turn(p);
  for (auto& weld : turned.spotwelds) {
    weld.a = turn(weld.a);
    weld.b = turn(weld.b);
  }
  BeamSection principal = thin_walled_section(turned);
  principal.principal_angle = phi;
  return principal;
}

}  // namespace macrocrash::model
