// Crushable barrier: the column law, the cell grid and its contact with the nodes' footprints
// (barrier.hpp), and the Iterator's assembly of barriers from the model (footprints from the
// sections' outlines). Mechanics and checks: docs/derivations.md §15.
#include "macrocrash/solver/barrier.hpp"

#include "macrocrash/core/rotation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>

#include "macrocrash/solver/simulation.hpp"
#include "macrocrash/solver/simulation_internal.hpp"

namespace macrocrash::solver {

using Point2 = std::array<double, 2>;

namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Inside or on the edge of a counter-clockwise convex polygon (a cell centre on the common edge
// of two footprints is pressed by the deeper one).
bool inside(const FacePolygon& p, const Point2& q) {
  for (std::size_t j = 0; j < p.size(); ++j)
    if (cross(p[j], p[(j + 1) % p.size()], q) < -1e-9) return false;
  return true;
}

}  // namespace

FacePolygon convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  FacePolygon hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  if (hull.size() < 3 || polygon_area(hull) < 1e-9) return {};
  return hull;
}

double polygon_area(const FacePolygon& p) {
  double a = 0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Point2& s = p[j];
    const Point2& t = p[(j + 1) % p.size()];
    a += s[0] * t[1] - t[0] * s[1];
  }
  return 0.5 * a;
}

CrushLayer CrushLayer::of(const model::BarrierLayer& l) {
  CrushLayer c;
  c.compliance = l.depth / l.modulus;
  c.plateau = l.plateau_stress;
  // The loading curve reaches the densification strain with the plateau's elastic strain in it.
  c.densified_set = l.depth * (l.densification_strain - l.plateau_stress / l.modulus);
  c.hardening_compliance = l.depth * (1 / l.densification_modulus - 1 / l.modulus);
  return c;
}

double CrushLayer::yield(double set) const {
  if (set < densified_set) return plateau;
  if (hardening_compliance <= 0) return std::numeric_limits<double>::infinity();
  return plateau + (set - densified_set) / hardening_compliance;
}

double CrushLayer::plastic_work(double from, double to) const {
  double w = plateau * (to - from);
  if (hardening_compliance > 0) {
    const double a = std::max(0.0, from - densified_set), b = std::max(0.0, to - densified_set);
    w += (b * b - a * a) / (2 * hardening_compliance);
  }
  return w;
}

double crush_column(const CrushLayer* layers, int count, double* sets, double compression) {
  // Compression at stress p: sum of set_i + p * compliance_i, with the sets of layers whose yield
  // p exceeds moved to where their yield is p. Walk up the layers in order of yield: each stage
  // is linear in p (base + slope * p) until the next layer yields (§15.2).
  double base = 0, slope = 0;
  for (int i = 0; i < count; ++i) {
    base += sets[i];
    slope += layers[i].compliance;
  }
  if (compression <= base) return 0.0;
  std::array<int, 4> order{0, 1, 2, 3};
  std::array<bool, 4> hardening{};
  // Insertion sort (stable: the front layer first among equal yields; no allocation).
  std::array<double, 4> yields{};
  for (int i = 0; i < count; ++i) yields[std::size_t(i)] = layers[i].yield(sets[i]);
  for (int i = 1; i < count; ++i)
    for (int j = i; j > 0 && yields[std::size_t(order[std::size_t(j)])] <
                                 yields[std::size_t(order[std::size_t(j - 1)])];
         --j)
      std::swap(order[std::size_t(j)], order[std::size_t(j - 1)]);
  auto finish = [&](double p) {
    for (int i = 0; i < count; ++i)
      if (hardening[std::size_t(i)]) {
        const CrushLayer& l = layers[i];
        sets[i] = std::max(sets[i], l.densified_set + (p - l.plateau) * l.hardening_compliance);
      }
    return p;
  };
  for (int r = 0; r < count; ++r) {
    const int k = order[std::size_t(r)];
    const CrushLayer& l = layers[k];
    const double y = l.yield(sets[k]);
    const double p = (compression - base) / slope;
    if (p <= y) return finish(p);
    const double at_yield = base + slope * y;
    if (sets[k] < l.densified_set) {  // on the plateau: crushes at y until densified
      const double room = l.densified_set - sets[k];
      if (compression <= at_yield + room) {
        sets[k] += compression - at_yield;
        return finish(y);
      }
    }
    // Densified: its compression is densified_set + (p - plateau) h + p compliance from here.
    base += l.densified_set - l.plateau * l.hardening_compliance - sets[k];
    slope += l.hardening_compliance;
    hardening[std::size_t(k)] = true;
  }
  return finish((compression - base) / slope);
}

CrushableBarrier::CrushableBarrier(const model::Barrier& spec) : spec_(spec) {
  across_ = spec.up.cross(spec.normal).normalized();
  layers_[1] = CrushLayer::of(spec.block);
  // The block's elastic compression at its plateau (docs/derivations.md §15.3).
  lead_smoothing_ = std::max(0.05, layers_[1].plateau * layers_[1].compliance);
  if (spec.bumper) layers_[0] = CrushLayer::of(*spec.bumper);
  const model::BarrierLayer& b = spec.block;
  nu_ = std::max(1, int(std::ceil(b.width / spec.cell_size - 1e-9)));
  nv_ = std::max(1, int(std::ceil(b.height / spec.cell_size - 1e-9)));
  du_ = b.width / nu_;
  dv_ = b.height / nv_;
  cell_area_ = du_ * dv_;
  const std::size_t cells = std::size_t(nu_) * std::size_t(nv_);
  bumpered_.assign(cells, 0);
  if (spec.bumper) {
    const model::BarrierLayer& p = *spec.bumper;
    for (int j = 0; j < nv_; ++j)
      for (int i = 0; i < nu_; ++i) {
        const double u = -0.5 * b.width + (i + 0.5) * du_, v = -0.5 * b.height + (j + 0.5) * dv_;
        if (std::abs(u - p.offset[0]) <= 0.5 * p.width &&
            std::abs(v - p.offset[1]) <= 0.5 * p.height)
          bumpered_[std::size_t(j) * std::size_t(nu_) + std::size_t(i)] = 1;
      }
  }
  columns_.assign(cells, {});
  stamp_.assign(cells, -1);
  record_.name = spec.name;
}

std::array<double, 3> CrushableBarrier::face_coordinates(const Vec3& x) const {
  const Vec3 d = x - spec_.point;
  return {d.dot(across_), d.dot(spec_.up), -d.dot(spec_.normal)};
}

std::array<int, 2> CrushableBarrier::cell_range(double a, double b, int axis) const {
  const int n = axis == 0 ? nu_ : nv_;
  const double size = axis == 0 ? du_ : dv_;
  const double half = 0.5 * (axis == 0 ? spec_.block.width : spec_.block.height);
  // In doubles first: a coordinate far off the face (or not finite) must not overflow an int.
  const double first = std::floor((a + half) / size + 1e-9);
  const double last = std::ceil((b + half) / size - 1e-9) - 1;
  if (!(first <= last) || last < 0 || first > n - 1) return {0, -1};
  return {int(std::max(0.0, first)), int(std::min(double(n - 1), last))};
}

double CrushableBarrier::covered_fraction(const FacePolygon& p, int i, int j) const {
  const auto [a0, b0] = cell_corner(i, j);
  const double a1 = a0 + du_, b1 = b0 + dv_;
  if (p.size() == 4) {
    // An axis-aligned rectangle (most footprints: members along the face's axes, end-on boxes,
    // given rectangles): the overlap of the intervals.
    bool aligned = true;
    for (std::size_t k = 0; k < 4 && aligned; ++k) {
      const Point2& s0 = p[k];
      const Point2& s1 = p[(k + 1) % 4];
      aligned = s0[0] == s1[0] || s0[1] == s1[1];
    }
    if (aligned) {
      const double lo_a = std::min({p[0][0], p[1][0], p[2][0], p[3][0]});
      const double hi_a = std::max({p[0][0], p[1][0], p[2][0], p[3][0]});
      const double lo_b = std::min({p[0][1], p[1][1], p[2][1], p[3][1]});
      const double hi_b = std::max({p[0][1], p[1][1], p[2][1], p[3][1]});
      const double wa = std::min(a1, hi_a) - std::max(a0, lo_a);
      const double wb = std::min(b1, hi_b) - std::max(b0, lo_b);
      return wa > 0 && wb > 0 ? std::min(1.0, wa * wb / cell_area_) : 0.0;
    }
  }
  if (inside(p, {a0, b0}) && inside(p, {a1, b0}) && inside(p, {a1, b1}) && inside(p, {a0, b1}))
    return 1.0;
  // Sutherland-Hodgman: the polygon clipped by the cell's four sides (in scratch buffers: a
  // turned footprint is clipped at every cell on its edge, every step).
  FacePolygon& poly = clip_poly_;
  FacePolygon& next = clip_next_;
  poly = p;
  auto clip = [&](int axis, double bound, bool keep_below) {
    next.clear();
    auto in = [&](const Point2& q) { return keep_below ? q[axis] <= bound : q[axis] >= bound; };
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Point2& s0 = poly[k];
      const Point2& s1 = poly[(k + 1) % poly.size()];
      if (in(s0)) next.push_back(s0);
      if (in(s0) != in(s1)) {
        const double t = (bound - s0[axis]) / (s1[axis] - s0[axis]);
        next.push_back({s0[0] + t * (s1[0] - s0[0]), s0[1] + t * (s1[1] - s0[1])});
      }
    }
    poly.swap(next);
  };
  clip(0, a0, false);
  clip(0, a1, true);
  clip(1, b0, false);
  clip(1, b1, true);
  return poly.size() < 3 ? 0.0 : std::clamp(polygon_area(poly) / cell_area_, 0.0, 1.0);
}

double CrushableBarrier::intersection_area(const FacePolygon& a, const FacePolygon& b) const {
  // a clipped by each edge of b, a convex counter-clockwise polygon (Sutherland-Hodgman), into
  // clip_poly_; its area, mm^2.
  FacePolygon& poly = clip_poly_;
  FacePolygon& next = clip_next_;
  poly = a;
  for (std::size_t k = 0; k < b.size() && poly.size() >= 3; ++k) {
    const Point2& e0 = b[k];
    const Point2& e1 = b[(k + 1) % b.size()];
    next.clear();
    for (std::size_t m = 0; m < poly.size(); ++m) {
      const Point2& s0 = poly[m];
      const Point2& s1 = poly[(m + 1) % poly.size()];
      const double d0 = cross(e0, e1, s0), d1 = cross(e0, e1, s1);
      if (d0 >= 0) next.push_back(s0);
      if ((d0 >= 0) != (d1 >= 0)) {
        const double t = d0 / (d0 - d1);
        next.push_back({s0[0] + t * (s1[0] - s0[0]), s0[1] + t * (s1[1] - s0[1])});
      }
    }
    poly.swap(next);
  }
  return poly.size() < 3 ? 0.0 : std::max(0.0, polygon_area(poly));
}

double CrushableBarrier::Overlap::in_cell(int i, int j, const CrushableBarrier& b) const {
  // The overlap's area spread evenly over its bounding box: exact for two rectangles along the
  // face's axes (most footprints), within the box's share otherwise (turned footprints, whose
  // exact clipping cell by cell cost more than the rest of the barrier).
  const auto [a0, b0] = b.cell_corner(i, j);
  const double wa = std::min(a0 + b.du_, hi[0]) - std::max(a0, lo[0]);
  const double wb = std::min(b0 + b.dv_, hi[1]) - std::max(b0, lo[1]);
  if (!(wa > 0 && wb > 0)) return 0.0;
  const double box = (hi[0] - lo[0]) * (hi[1] - lo[1]);
  return std::min(1.0, area * (wa * wb) / (box * b.cell_area_));
}

const std::vector<CrushableBarrier::Overlap>& CrushableBarrier::footprints_overlap(std::size_t r,
                                                                                   std::size_t o) {
  // Once a step per pair, as polygons (each two convex polygons' intersection): most footprints
  // sharing a cell are neighbours along a member, which meet at an edge and overlap nowhere.
  const std::uint64_t key = std::uint64_t(std::min(r, o)) << 32 | std::uint64_t(std::max(r, o));
  if (const auto at = pair_overlap_.find(key); at != pair_overlap_.end()) return at->second;
  std::vector<Overlap> both;
  auto apart = [](const Box& x, const Box& y) {
    return std::min(x[1], y[1]) - std::max(x[0], y[0]) <= 1e-9 ||
           std::min(x[3], y[3]) - std::max(x[2], y[2]) <= 1e-9;
  };
  if (apart(step_box_[r], step_box_[o])) return pair_overlap_.emplace(key, both).first->second;
  for (std::size_t ia = 0; ia < step_polygons_[r].size(); ++ia)
    for (std::size_t ib = 0; ib < step_polygons_[o].size(); ++ib) {
      if (apart(step_boxes_[r][ia], step_boxes_[o][ib])) continue;
      const FacePolygon& pa = step_polygons_[r][ia];
      const FacePolygon& pb = step_polygons_[o][ib];
      if (const double area = intersection_area(pa, pb); area > 1e-9) {
        Overlap v{area, {1e300, 1e300}, {-1e300, -1e300}};
        for (const Point2& q : clip_poly_)
          for (std::size_t d = 0; d < 2; ++d) {
            v.lo[d] = std::min(v.lo[d], q[d]);
            v.hi[d] = std::max(v.hi[d], q[d]);
          }
        both.push_back(v);
      }
    }
  return pair_overlap_.emplace(key, std::move(both)).first->second;
}

void CrushableBarrier::add_node(std::size_t node, const FootprintSource& source,
                                const NodeStore& nodes) {
  Candidate c;
  c.node = node;
  // Kept in the node's frame, so that they turn with it.
  const Mat3& R0 = nodes.R[node];
  for (const auto& solid : source.solids) {
    std::vector<Vec3> local;
    for (const Vec3& p : solid) {
      local.push_back(R0.transpose() * p);
      c.radius = std::max(c.radius, p.norm());
    }
    c.solids.push_back(std::move(local));
  }
  for (const Vec3& p : source.reach_points) c.reach_points.push_back(R0.transpose() * p);
  for (const auto& [centre, r] : source.spheres) {
    c.spheres.emplace_back(R0.transpose() * centre, r);
    c.radius = std::max(c.radius, centre.norm() + r);
  }
  c.rectangles = source.rectangles;
  c.turned = R0;
  c.x_last = nodes.x[node];
  c.R_last = nodes.R[node];
  follow_rotation(c, R0, -std::numeric_limits<double>::infinity());
  // A shadow without area now (a flat outline exactly end-on) may gain one as it turns.
  if (!(c.area > 0) && c.solids.empty()) return;
  c.marked_area = c.area;
  c.last_depth = face_coordinates(nodes.x[node])[2] + c.reach;
  nodes_.push_back(std::move(c));
  node_force_.push_back(0);
  swept_.push_back(0);
}

std::array<int, 4> CrushableBarrier::shift_footprint(const FacePolygon& poly, double a, double b,
                                                     FacePolygon& shifted, Box* box) const {
  shifted = poly;
  double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0;
  for (Point2& q : shifted) {
    q = {q[0] + a, q[1] + b};
    a0 = std::min(a0, q[0]);
    a1 = std::max(a1, q[0]);
    b0 = std::min(b0, q[1]);
    b1 = std::max(b1, q[1]);
  }
  if (box) *box = {a0, a1, b0, b1};
  const auto [i0, i1] = cell_range(a0, a1, 0);
  const auto [j0, j1] = cell_range(b0, b1, 1);
  return {i0, i1, j0, j1};
}

std::tuple<bool, double, double> CrushableBarrier::footprint_on_face(std::size_t node,
                                                                     const Vec3& x) const {
  for (const Candidate& c : nodes_) {
    if (c.node != node) continue;
    const auto [a, b, behind] = face_coordinates(x);
    const double front = spec_.bumper ? spec_.bumper->depth : 0.0, depth = behind + c.reach;
    // Over the cells it would compress, the bumper's in front of the face where it stands, as
    // apply() has them.
    double area = 0, deepest = 0;
    FacePolygon shifted;
    if (std::min(behind, depth) <= spec_.block.depth + 1.0)
      for (const FacePolygon& poly : c.footprint) {
        const auto [i0, i1, j0, j1] = shift_footprint(poly, a, b, shifted);
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) {
            const std::size_t cell = std::size_t(j) * std::size_t(nu_) + std::size_t(i);
            const double compression = depth + (bumpered_[cell] ? front : 0.0);
            if (compression <= 1e-6) continue;
            const double f = covered_fraction(shifted, i, j);
            if (f <= 0) continue;
            area += f * cell_area_;
            deepest = std::max(deepest, compression);
          }
      }
    return {area > 1e-6, area, deepest};
  }
  return {false, 0.0, 0.0};
}

// A pressing node turns its footprint by at most this angle (rad) before its polygons are taken
// afresh: their points then stand at most 1e-5 of their distance from the node off where they
// are. The reach and the leading point follow the rotation every step.
constexpr double kFootprintTurn = 1e-5;

void CrushableBarrier::follow_rotation(Candidate& c, const Mat3& R, double behind) {
  // The leading point: a soft maximum of how far the points stand out towards the face, over
  // the block's elastic compression at its plateau (lead_smoothing_): a section turned by less
  // than that across its width still presses the honeycomb nearly evenly, the pressure
  // following the elastic compression's spread, and one turned by more presses mainly at its
  // leading corner. The lead moves continuously from the middle to the corner (a kink there,
  // pressing one corner or the other, broke the energy balance, and a scale much below the
  // elastic compression gave the node a turning stiffness far above the honeycomb's). The reach
  // is the soft maximum, shifted to be the largest outstand at t = 0 (and then within
  // lead_smoothing_ ln(N / W0) of it, N the points, W0 their weight at t = 0); the lead its
  // gradient, the points' centroid weighted by exp(out / lead_smoothing_), so that the lead's
  // motion is the reach's.
  const double eps = lead_smoothing_;  // mm
  const Vec3 n_local = R.transpose() * spec_.normal;
  double top = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : c.reach_points) top = std::max(top, -p.dot(n_local));
  for (const auto& [centre, r] : c.spheres) top = std::max(top, -centre.dot(n_local) + r);
  c.reach = 0;  // only given rectangles: they press at the node
  c.lead.setZero();
  if (std::isfinite(top)) {
    double weights = 0;
    Vec3 lead = Vec3::Zero();
    auto offer = [&](const Vec3& p_local) {
      const double below = -p_local.dot(n_local) - top;
      if (below < -40 * eps) return;  // a weight below 4e-18
      const double w = std::exp(below / eps);
      weights += w;
      lead += w * p_local;
    };
    for (const Vec3& p : c.reach_points) offer(p);
    for (const auto& [centre, r] : c.spheres) offer(centre - r * n_local);
    if (!(c.lead_weight > 0)) c.lead_weight = weights;  // t = 0
    c.reach = top + eps * std::log(weights / c.lead_weight);
    c.lead = R * (lead / weights);
  }
  const bool pressing = behind + c.reach > 0;
  // The polygons: refreshed once the node has turned by kFootprintTurn since they were taken,
  // while it presses (the fresh area a turn sweeps is then paid by that step's motion); a node
  // not pressing takes them when it next presses.
  if (!c.footprint.empty()) {
    if (!pressing) return;
    const double cos_turn = 0.5 * ((c.turned.transpose() * R).trace() - 1);
    if (cos_turn > std::cos(kFootprintTurn)) return;
  }
  c.turned = R;
  c.footprint.clear();
  const Vec3 across_local = R.transpose() * across_, up_local = R.transpose() * spec_.up;
  for (const auto& solid : c.solids) {
    hull_points_.clear();
    for (const Vec3& p : solid) hull_points_.push_back({p.dot(across_local), p.dot(up_local)});
    if (FacePolygon hull = convex_hull(hull_points_); !hull.empty())
      c.footprint.push_back(std::move(hull));
  }
  for (const auto& [centre, r] : c.spheres) {
    const double a = centre.dot(across_local), b = centre.dot(up_local);
    FacePolygon circle;
    for (int j = 0; j < 32; ++j) {
      const double phi = 2 * std::numbers::pi * j / 32;
      circle.push_back({a + r * std::cos(phi), b + r * std::sin(phi)});
    }
    c.footprint.push_back(std::move(circle));
  }
  for (const FacePolygon& p : c.rectangles) c.footprint.push_back(p);
  c.area = 0;
  for (const FacePolygon& p : c.footprint) c.area += polygon_area(p);
  if (c.area > c.marked_area / (0.95 * 0.95)) grew_ = true;
}

void CrushableBarrier::mark_areas() {
  for (Candidate& c : nodes_) c.marked_area = c.area;
  grew_ = false;
}

double CrushableBarrier::stiffness(std::size_t k) const {
  double compliance = layers_[1].compliance;
  if (spec_.bumper)
    compliance = std::min(compliance, layers_[0].compliance + layers_[1].compliance);
  const double face = spec_.block.width * spec_.block.height;
  return std::min(nodes_[k].area, face) / compliance;
}

void CrushableBarrier::hand_over(std::size_t begin, double& area, double& energy) const {
  // What each column pressing the cell at the last step gives up of its area this step (its
  // contribution's share, deepest first):
  // another, deeper now, takes that over, loaded as it is. Without this, two footprints whose
  // depths cross back and forth (a body's box and a rail's end deep in the block) each charged
  // the elastic energy under the cell afresh at every change of hands, 27 J a cell, and the
  // structure could not pay it (unbooked ploughing). Within a cell the pool does not know where
  // the area given up lies: a footprint entering fresh area while another leaves elsewhere in
  // the same cell takes the leaver's stored energy for it (at most a cell's worth).
  const std::size_t cell = by_cell_[begin].cell;
  const bool bumpered = bumpered_[cell];
  double compliance = layers_[1].compliance;
  if (bumpered) compliance += layers_[0].compliance;
  area = energy = 0;
  for (const Column& c : columns_[cell]) {
    if (!(c.pressed > 0)) continue;
    double now = 0;
    for (std::size_t e = begin; e < by_cell_.size() && by_cell_[e].cell == cell; ++e)
      if (by_cell_[e].candidate == std::size_t(c.candidate)) now = by_cell_[e].share;
    if (const double gone = c.pressed - now; gone > 0) {
      area += gone;
      energy += gone * 0.5 * compliance * c.stress * c.stress;
    }
  }
}

void CrushableBarrier::apply(NodeStore& nodes, const std::vector<double>& contact_mass, double time,
                             double dta) {
  ++step_;
  covering_.clear();
  const double front = spec_.bumper ? spec_.bumper->depth : 0.0;
  // Every footprint over a cell presses the fraction of it that it covers, as its own column:
  // footprints side by side (along a member) share the cells on their common edge. Where
  // footprints overlap (a crash box end-on behind a bumper beam), the deeper takes its fraction
  // first and the others what is left of the cell.
  std::vector<double>& depth = depth_;
  depth.resize(nodes_.size());
  step_polygons_.resize(nodes_.size());
  step_boxes_.resize(nodes_.size());
  step_box_.resize(nodes_.size());
  pair_overlap_.clear();
  FacePolygon& shifted = shifted_;
  contributions_.clear();
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    Candidate& c = nodes_[k];
    const auto [a, b, behind] = face_coordinates(nodes.x[c.node]);
    node_force_[k] = 0;
    swept_[k] = 0;
    // Far from the face (by more than the footprint's radius) its turning does not matter yet.
    if (behind + c.radius + front > 0) follow_rotation(c, nodes.R[c.node], behind + front);
    depth[k] = behind + c.reach;
    if (depth[k] + front <= 0) continue;
    // A node past the block's back (and its leading point, for sections that trail it) has
    // gone by beside the block (the backing stops what comes through it): its shadow over the
    // face's edge cells is not over honeycomb any more.
    if (std::min(behind, depth[k]) > spec_.block.depth + 1.0) continue;
    step_polygons_[k].clear();
    step_boxes_[k].clear();
    step_box_[k] = {1e300, -1e300, 1e300, -1e300};
    for (const FacePolygon& poly : c.footprint) {
      Box box;
      const auto [i0, i1, j0, j1] = shift_footprint(poly, a, b, shifted, &box);
      step_polygons_[k].push_back(shifted);
      step_boxes_[k].push_back(box);
      step_box_[k] = {std::min(step_box_[k][0], box[0]), std::max(step_box_[k][1], box[1]),
                      std::min(step_box_[k][2], box[2]), std::max(step_box_[k][3], box[3])};
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t cell = std::size_t(j) * std::size_t(nu_) + std::size_t(i);
          const double compression = depth[k] + (bumpered_[cell] ? front : 0.0);
          if (compression <= 0) continue;
          const double f = covered_fraction(shifted, i, j);
          if (f < 1e-12) continue;
          if (stamp_[cell] != step_) {
            stamp_[cell] = step_;
            covering_.push_back(int(cell));
          }
          contributions_.push_back({cell, k, f, compression});
        }
    }
  }
  // Grouped by cell and candidate; a node's own polygons over one cell (a bumper beam's and a
  // crash box's at their joint) press it as one, over their fractions together.
  by_cell_ = contributions_;
  std::sort(by_cell_.begin(), by_cell_.end(), [](const Contribution& x, const Contribution& y) {
    return x.cell != y.cell ? x.cell < y.cell : x.candidate < y.candidate;
  });
  std::size_t merged = 0;
  for (std::size_t e = 0; e < by_cell_.size(); ++e) {
    if (merged > 0 && by_cell_[merged - 1].cell == by_cell_[e].cell &&
        by_cell_[merged - 1].candidate == by_cell_[e].candidate) {
      by_cell_[merged - 1].fraction =
          std::min(1.0, by_cell_[merged - 1].fraction + by_cell_[e].fraction);
      continue;
    }
    by_cell_[merged++] = by_cell_[e];
  }
  by_cell_.resize(merged);
  // Overlapping footprints share a cell deepest first; footprints within 1 mm of each other
  // count as equally deep and go in a fixed order, so that round-off between neighbours at the
  // same depth does not move the cell's area from one to the other step by step.
  constexpr double kSameDepth = 1.0;  // mm
  for (std::size_t begin = 0; begin < by_cell_.size();) {
    std::size_t end = begin + 1;
    while (end < by_cell_.size() && by_cell_[end].cell == by_cell_[begin].cell) ++end;
    for (std::size_t r = begin; r + 1 < end; ++r) {
      std::size_t best = r;
      for (std::size_t e = r + 1; e < end; ++e)
        if (by_cell_[e].compression > by_cell_[best].compression + kSameDepth ||
            (by_cell_[e].compression > by_cell_[best].compression - kSameDepth &&
             by_cell_[e].candidate < by_cell_[best].candidate))
          best = e;
      std::swap(by_cell_[r], by_cell_[best]);
    }
    // What two footprints both cover of the cell (their polygons' intersection in it) is pressed
    // once: by the deeper, shared evenly by two within kSameDepth of each other and blending
    // between the two over it. Counted as disjoint, a tube's second node end on behind its
    // first took the partly covered cells' uncovered rest, fresh honeycomb outside both
    // footprints (three times the outline's force with 50 mm cells), and two coincident masses
    // passed the cell between them step by step.
    const std::size_t cell = by_cell_[begin].cell;
    const int ci = int(cell % std::size_t(nu_)), cj = int(cell / std::size_t(nu_));
    double used = 0;
    for (std::size_t r = begin; r < end; ++r) {
      double f = by_cell_[r].fraction;
      if (end - begin > 1)
        for (std::size_t o = begin; o < end && f > 0; ++o) {
          if (o == r) continue;
          double overlap = 0;
          for (const Overlap& both :
               footprints_overlap(by_cell_[r].candidate, by_cell_[o].candidate))
            overlap += both.in_cell(ci, cj, *this);
          if (overlap <= 0) continue;
          // This footprint's part of the overlap: all of it when it is deeper by kSameDepth.
          const double lead = std::clamp(
              (by_cell_[r].compression - by_cell_[o].compression) / kSameDepth, -1.0, 1.0);
          f -= std::min(overlap, 1.0) * (0.5 - 0.5 * lead);
        }
      f = std::min(f, 1 - used);
      by_cell_[r].share = f > 1e-12 ? f : 0.0;
      used += by_cell_[r].share;
    }
    begin = end;
  }
  // The columns (§15.3): a column's energy is its crushed fraction times the plastic work to its
  // sets, plus the pressed fraction's elastic energy. What of its change the node's normal work
  // does not explain is its footprint moving across the face onto fresh area: the node pays it
  // through a ploughing force against its motion across the face.
  double handed_area = 0, handed_energy = 0;
  for (std::size_t e = 0; e < by_cell_.size(); ++e) {
    const Contribution& q = by_cell_[e];
    if (e == 0 || by_cell_[e - 1].cell != q.cell) hand_over(e, handed_area, handed_energy);
    const double f = q.share;
    if (f <= 0) continue;
    const auto k = q.candidate;
    std::vector<Column>& cols = columns_[q.cell];
    auto col = std::find_if(cols.begin(), cols.end(),
                            [&](const Column& c) { return c.candidate == int(k); });
    if (col == cols.end()) {
      // A footprint arriving where others have crushed the cell (a rail's end behind the
      // bumper beam, once the crash box has folded) meets the honeycomb they crushed: its column
      // starts from the deepest of theirs, over what it covers.
      Column fresh{int(k), {0.0, 0.0}, 0, 0, 0, -1};
      for (const Column& c : cols)
        for (int l = 0; l < 2; ++l)
          fresh.sets[std::size_t(l)] = std::max(fresh.sets[std::size_t(l)], c.sets[std::size_t(l)]);
      if (!cols.empty()) fresh.crushed = f;
      cols.push_back(fresh);
      col = cols.end() - 1;
    }
    const bool bumpered = bumpered_[q.cell];
    const CrushLayer* layers = bumpered ? &layers_[0] : &layers_[1];
    const int count = bumpered ? 2 : 1;
    double* sets = bumpered ? col->sets.data() : &col->sets[1];
    double compliance = 0, work_before = 0, work_after = 0;
    for (int l = 0; l < count; ++l) {
      compliance += layers[l].compliance;
      work_before += layers[l].plastic_work(0, sets[l]);
    }
    const double p_old = col->stress;
    const double p = crush_column(layers, count, sets, q.compression);
    for (int l = 0; l < count; ++l) work_after += layers[l].plastic_work(0, sets[l]);
    // The crushed fraction deepens as a whole: a footprint edge that moves back and forth across
    // the cell (a member vibrating) must not crush the same sliver afresh each time; what it
    // over-charges is bounded by the cell's area.
    const double crushed = std::max(col->crushed, f);
    const double f_old = std::min(f, col->pressed);
    double change = crushed * work_after - col->crushed * work_before;
    if (crushed > col->crushed && cols.size() > 1) {
      // Area this column takes over from the others in the cell (their footprints overlap and
      // change order) was crushed by them: only what lies beyond their crush is fresh.
      double floor = 0;
      for (const Column& other : cols) {
        if (&other == &*col) continue;
        double w = 0;
        for (int l = 0; l < count; ++l)
          w += layers[l].plastic_work(0, bumpered ? other.sets[std::size_t(l)] : other.sets[1]);
        floor = std::max(floor, w);
      }
      change -= (crushed - col->crushed) * std::min(floor, work_after);
    }
    change += 0.5 * compliance * (f * p * p - f_old * p_old * p_old);
    // Pressed area it takes over from the others in the cell comes with the elastic energy
    // stored under it, which stays in the barrier's (hand_over): only what its own stress adds
    // to that is stored afresh.
    if (const double gain = f - f_old; gain > 0 && handed_area > 1e-12) {
      const double taken = std::min(gain, handed_area);
      const double per_area = handed_energy / handed_area;
      change -= taken * std::min(per_area, 0.5 * compliance * p * p);
      handed_energy -= taken * per_area;
      handed_area -= taken;
    }
    change *= cell_area_;
    record_.energy += change;
    // Normal work: trapezoidal in the stress over the compression the node moved through.
    const double was = nodes_[k].last_depth + (bumpered ? front : 0.0);
    swept_[k] += change - 0.5 * (f * p + f_old * p_old) * cell_area_ * (q.compression - was);
    node_force_[k] += p * f * cell_area_;
    col->stress = p;
    col->crushed = crushed;
    col->pressed = f;
    col->step = step_;
    if (p > 0) record_.max_crush = std::max(record_.max_crush, q.compression);
  }
  // Columns no footprint presses now spring back unloaded; their stored energy stays in the
  // barrier's (it is not given back to the structure).
  for (const std::vector<int>* cells : {&covered_, &covering_})
    for (int ci : *cells)
      for (Column& c : columns_[std::size_t(ci)])
        if (c.step != step_) {
          c.stress = 0;
          c.pressed = 0;
        }
  covered_.swap(covering_);
  double total = 0;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    Candidate& c = nodes_[k];
    c.last_depth = depth[k];
    if (node_force_[k] > 0) {
      // At the leading point, whose depth the columns' compression follows: its moment about
      // the node is what the node's turning does against them.
      const Vec3 F = node_force_[k] * spec_.normal;
      nodes.f[c.node] += F;
      nodes.m[c.node] += c.lead.cross(F);
      total += node_force_[k];
    }
    // Ploughing: the work of crushing the area newly covered, as a force against the node's
    // motion across the face and a moment against its turning (which sweeps the footprint over
    // fresh area too), in proportion to the speeds of the footprint's points they give (the
    // turning's at the footprint's radius); never more than stops either motion within the
    // step. The barrier books the work these forces do as the time integration does (the
    // trapezoidal rule over each step's motion, as the nodes' ledgers: §6), not the swept energy
    // they were sized on, so that it holds exactly the energy the structure gave it; the swept
    // energy that work falls short of (a node that would have stuck, or the stop within a step
    // that the bound makes) is the unbooked ploughing (§15.3).
    Vec3 plough_force = Vec3::Zero(), plough_moment = Vec3::Zero();
    if (swept_[k] > 0) {
      const Vec3& v = nodes.v[c.node];
      const Vec3 vt = v - v.dot(spec_.normal) * spec_.normal;
      const Vec3 w = nodes.R[c.node] * nodes.w[c.node];
      const double inertia = detail::least_positive(nodes.inertia[c.node]);
      const double r2 = inertia > 0 ? c.radius * c.radius : 0.0;
      const double s2 = vt.squaredNorm(), t2 = r2 * w.squaredNorm();
      if ((s2 + t2) * dta > 1e-12) {
        const double coefficient = swept_[k] / ((s2 + t2) * dta);  // kN per mm/ms
        const double ct = std::min(coefficient, contact_mass[c.node] / dta);
        const double cr = r2 > 0 ? std::min(coefficient, inertia / (r2 * dta)) : 0.0;
        plough_force = -ct * vt;
        plough_moment = -cr * r2 * w;
        nodes.f[c.node] += plough_force;
        nodes.m[c.node] += plough_moment;
      }
      record_.energy -= swept_[k];
      record_.unpaid += swept_[k];
    }
    // The ploughing forces' work over the step just taken (from the last apply to this one):
    // half of the last step's and half of this one's.
    if (!c.plough_force.isZero(0) || !c.plough_moment.isZero(0) || !plough_force.isZero(0) ||
        !plough_moment.isZero(0)) {
      const Vec3 dx = nodes.x[c.node] - c.x_last;
      const Vec3 dtheta = c.R_last * rotation::log_map(c.R_last.transpose() * nodes.R[c.node]);
      const double work = -0.5 * ((c.plough_force + plough_force).dot(dx) +
                                  (c.plough_moment + plough_moment).dot(dtheta));
      record_.energy += work;
      record_.unpaid -= work;
    }
    c.plough_force = plough_force;
    c.plough_moment = plough_moment;
    c.x_last = nodes.x[c.node];
    c.R_last = nodes.R[c.node];
  }
  record_.force = total;
  record_.peak = std::max(record_.peak, total);
  record_.impulse += total * dta;
  if (total > 0) {
    if (record_.first_contact < 0) record_.first_contact = time;
    record_.last_contact = time;
  }
}

// The Iterator's barriers: every node that may strike one (the barrier's `nodes`, or all user
// nodes) with its reach and footprint from the outlines of the sections of its beams and
// SuperBeams (each element end contributes the hull of its outline at the node and at the
// element's middle, projected on the face: the tributary half-length times the outline's width
// for a member along the face, the enclosed outline for one meeting it end-on) and the
// rectangles the model gives.
void Simulation::assemble_barriers(const model::Model& m, std::size_t n_user) {
  using detail::error_at;
  std::map<int, const model::ElementSpec*> spec_of;
  for (const auto& e : m.elements) spec_of[e.id] = &e;
  for (const model::Barrier& spec : m.barriers) {
    CrushableBarrier barrier(spec);
    std::vector<FootprintSource> footprint(n_user);
    for (const auto& g : groups_) {
      if (const std::string type = g->type_name(); type != "beam" && type != "superbeam") continue;
      for (std::size_t e = 0; e < g->size(); ++e) {
        const model::ElementSpec& es = *spec_of.at(g->ids[e]);
        for (int end = 0; end < 2; ++end) {
          const Interface& at = g->interfaces[2 * e + std::size_t(end)];
          const Interface& other = g->interfaces[2 * e + std::size_t(1 - end)];
          if (at.node >= n_user) continue;
          // A tapered element's end takes the outline of the end section nearer it.
          const bool far_end = es.section_end >= 0 && es.taper[std::size_t(end)] > 0.5;
          const auto& outline =
              m.sections[std::size_t(far_end ? es.section_end : es.section)].outline;
          if (outline.empty()) continue;
          const Vec3 x0 = nodes_.x[at.node];
          const Vec3 section = x0 + at.offset;  // node frames are global at t = 0
          const Vec3 half = 0.5 * (nodes_.x[other.node] + other.offset - section);
          // The outline's convex hull: a prism's shadow is the hull of its ends' hull vertices
          // (a flat outline, which has none, as it is).
          const FacePolygon hull = convex_hull({outline.begin(), outline.end()});
          std::vector<Vec3> solid;
          for (const auto& [y, z] :
               hull.empty() ? FacePolygon(outline.begin(), outline.end()) : hull) {
            const Vec3 p = section + y * at.frame.col(1) + z * at.frame.col(2) - x0;
            footprint[at.node].reach_points.push_back(p);
            solid.push_back(p);
            solid.push_back(p + half);
          }
          footprint[at.node].solids.push_back(std::move(solid));
        }
      }
    }
    for (const model::BarrierFootprint& f : spec.footprints)
      for (int id : f.nodes) {
        const double a = 0.5 * f.width, b = 0.5 * f.height;
        footprint[std::size_t(node_index(id))].rectangles.push_back(
            {{-a, -b}, {a, -b}, {a, b}, {-a, b}});
      }
    std::vector<char> applies(n_user, spec.nodes.empty() ? 1 : 0);
    for (int id : spec.nodes) applies[std::size_t(node_index(id))] = 1;
    const double front = spec.bumper ? spec.bumper->depth : 0.0;
    // Whether a point reaching `reach` beyond it along -normal is already inside the block's
    // volume, and how deep: what is would be thrown out with energy nothing gave.
    // The bumper stands in front of the face only over its own rectangle (a node beside it, in
    // front of the face but closer to it than the bumper is deep, was refused as inside it).
    auto inside = [&](const Vec3& x, double reach) {
      const auto [a, b, behind] = barrier.face_coordinates(x);
      const bool under_bumper = spec.bumper &&
                                std::abs(a - spec.bumper->offset[0]) < 0.5 * spec.bumper->width &&
                                std::abs(b - spec.bumper->offset[1]) < 0.5 * spec.bumper->height;
      const double depth = behind + reach + (under_bumper ? front : 0.0);
      return std::pair{depth > 1e-6 && std::abs(a) < 0.5 * spec.block.width &&
                           std::abs(b) < 0.5 * spec.block.height && behind < spec.block.depth,
                       depth};
    };
    for (std::size_t i = 0; i < n_user; ++i) {
      if (!applies[i] || !active_[i] || footprint[i].empty()) continue;
      double reach =
          footprint[i].reach_points.empty() ? 0.0 : -std::numeric_limits<double>::infinity();
      for (const Vec3& p : footprint[i].reach_points) reach = std::max(reach, -p.dot(spec.normal));
      if (const auto [hit, depth] = inside(nodes_.x[i], reach); hit)
        throw error_at(
            spec.source,
            fmt::format("node {} starts {:.4g} mm inside barrier '{}'{}: move it onto "
                        "or in front of the barrier's face",
                        node_ids_[i], depth, spec.name, spec.bumper ? " (its bumper's face)" : ""));
      barrier.add_node(i, footprint[i], nodes_);
      // Beside the block with its shadow over the face's edge, as deep as a node pressing it
      // (not yet past the block's back): pressed at once from nothing (a 10 kg mass 30.5 mm
      // deep beside a 30 mm block, half its footprint over the face, took 113 kN at the first
      // step and stopped the run).
      if (const auto [presses, area, depth] = barrier.footprint_on_face(i, nodes_.x[i]); presses)
        throw error_at(spec.source,
                       fmt::format("node {} starts beside barrier '{}' {:.4g} mm behind its face "
                                   "with {:.4g} mm^2 of its footprint over the face: move it "
                                   "onto or in front of the barrier's face",
                                   node_ids_[i], spec.name, depth, area));
    }
    // Bodies with a contact box or sphere meet the barrier with its shadow, at their centre.
    for (std::size_t r = 0; r < m.rigid_bodies.size(); ++r) {
      const auto& c = m.rigid_bodies[r].contact;
      if (!c) continue;
      const std::size_t k = rigid_[r].master;
      FootprintSource body;
      // As a node's: a box or sphere already inside the block's volume is refused, judged at
      // its corners (the sphere's nearest point) and, for a box that spans the face, at its
      // centre with the reach of its corners from it.
      std::pair<bool, double> found{false, 0.0};
      if (c->sphere) {
        body.spheres.emplace_back(c->centre - nodes_.x[k], c->radius);
        found = inside(c->centre, c->radius);
      } else {
        std::vector<Vec3> corners;
        double from_centre = -std::numeric_limits<double>::infinity();
        for (const Vec3& p : box_corners(c->centre, c->axes, c->half_sizes)) {
          corners.push_back(p - nodes_.x[k]);
          from_centre = std::max(from_centre, -(p - c->centre).dot(spec.normal));
          if (const auto at = inside(p, 0.0); at.first && at.second > found.second) found = at;
        }
        if (!found.first) found = inside(c->centre, from_centre);
        body.reach_points = corners;
        body.solids.push_back(std::move(corners));
      }
      if (found.first)
        throw error_at(
            c->source,
            fmt::format("rigid body '{}': its contact {} starts {:.4g} mm inside "
                        "barrier '{}'{}: move it onto or in front of the barrier's face",
                        m.rigid_bodies[r].name, c->sphere ? "sphere" : "box", found.second,
                        spec.name, spec.bumper ? " (its bumper's face)" : ""));
      barrier.add_node(k, body, nodes_);
    }
    barriers_.push_back(std::move(barrier));
  }
}

double Simulation::barrier_frequency() const {
  // The barriers' stiffness on a node is along their normals: at most the sum of them; acting
  // at a footprint's leading point it also turns the node, at most with the stiffness times the
  // footprint's radius squared over the node's least rotary inertia. A spring at a lever on a
  // node that translates and turns: its inverse mass there is 1/m + r^2/I, the two add.
  std::vector<double> stiffness(nodes_.size(), 0.0), turning(nodes_.size(), 0.0);
  for (const CrushableBarrier& b : barriers_)
    for (std::size_t k = 0; k < b.candidates(); ++k) {
      stiffness[b.candidate_node(k)] += b.stiffness(k);
      turning[b.candidate_node(k)] += b.stiffness(k) * b.lever(k) * b.lever(k);
    }
  double w2 = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    double node_w2 = 0;
    if (stiffness[i] > 0 && contact_mass_[i] > 0) node_w2 += stiffness[i] / contact_mass_[i];
    if (const double inertia = detail::least_positive(nodes_.inertia[i]);
        turning[i] > 0 && inertia > 0)
      node_w2 += turning[i] / inertia;
    w2 = std::max(w2, node_w2);
  }
  return std::sqrt(w2);
}

}  // namespace macrocrash::solver
