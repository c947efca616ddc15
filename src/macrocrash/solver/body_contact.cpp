// Semi-rigid bodies' contact (body_contact.hpp): the skin law, the assembly of bodies' boxes and
// spheres and of the members that can enter them, and the step's contact forces against walls
// and members. Mechanics and checks: docs/derivations.md §16.
#include "macrocrash/solver/body_contact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <vector>

#include "macrocrash/solver/barrier.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "macrocrash/solver/simulation_internal.hpp"

namespace macrocrash::solver {

double SkinContact::force(const Curve& crush, double stiffness, double penetration) {
  if (penetration >= deepest) {
    deepest = penetration;
    return std::max(0.0, crush.extrapolated(penetration));
  }
  return std::max(0.0, crush.extrapolated(deepest) - stiffness * (deepest - penetration));
}

std::vector<Vec3> box_corners(const Vec3& centre, const Mat3& axes, const Vec3& half) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(centre + axes * Vec3((i & 1 ? 1 : -1) * half[0], (i & 2 ? 1 : -1) * half[1],
                                           (i & 4 ? 1 : -1) * half[2]));
  return corners;
}

std::size_t Simulation::join_straight_members(std::size_t members) {
  // Members that continue one another in a straight line through a node (a cross member
  // modelled as two members meeting at the tunnel) are one line under a body's face, as the
  // elements of one member are: one contact, its force the crush curve at the line's deepest
  // point, shared by the points pressed. Each as its own contact with the whole curve, a face
  // pressing the line at the node was twice as stiff as on the same line as one member
  // (docs/derivations.md §16). Within 10 degrees of straight: the kick-downs and bends of a
  // vehicle's rails (30-40 degrees) stay apart, a floor rail's 6-degree rise does not.
  const double straight = std::cos(10.0 * std::numbers::pi / 180);
  std::vector<std::size_t> parent(members);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&parent](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  std::map<std::size_t, std::vector<std::size_t>> at_node;  // node -> segments ending there
  for (std::size_t g = 0; g < segments_.size(); ++g) {
    at_node[segments_[g].a].push_back(g);
    at_node[segments_[g].b].push_back(g);
  }
  // Away from the node along a segment, as the model is at the start.
  auto away = [this](const ContactSegment& seg, std::size_t node) {
    const Vec3 d = nodes_.x[seg.a == node ? seg.b : seg.a] - nodes_.x[node];
    const double n = d.norm();
    return n > 0 ? Vec3(d / n) : Vec3(Vec3::Zero());
  };
  for (const auto& [node, segs] : at_node)
    for (std::size_t i = 0; i < segs.size(); ++i)
      for (std::size_t j = i + 1; j < segs.size(); ++j) {
        const ContactSegment &p = segments_[segs[i]], &q = segments_[segs[j]];
        if (p.member == q.member) continue;
        if (away(p, node).dot(away(q, node)) <= -straight) parent[root(p.member)] = root(q.member);
      }
  std::map<std::size_t, std::size_t> index;  // root -> contact
  for (ContactSegment& seg : segments_)
    seg.member = index.emplace(root(seg.member), index.size()).first->second;
  return index.size();
}

namespace {

// Where a box that overhangs a finite wall's rectangle can press it besides its own corners in
// front of the rectangle: the points where its edges cross the sides of the rectangle's prism
// (the prism of the rectangle along the normal), and on each of the prism's four edge lines the
// box's point farthest behind the plane. The deepest point of the box within the prism is a
// vertex of their intersection, one of these or a corner (a linear function over a convex
// polytope). Into `out`, each point once and none that is a corner: a corner on the
// rectangle's edge, or an edge lying on a side plane, is found more than once (by round-off on
// one side only), and a point counted twice pulls the force towards itself. Empty for a box
// wholly in front of the rectangle or wholly beside it.
void box_points_on_rectangle_edges(const Vec3& centre, const Mat3& axes, const Vec3& half,
                                   const std::vector<Vec3>& corners, const model::Wall& wall,
                                   const Vec3& plane_point, std::vector<Vec3>& out) {
  out.clear();
  const Vec3 across = wall.up.cross(wall.normal), up = wall.up;
  const double hw = 0.5 * wall.width, hh = 0.5 * wall.height;
  auto in_prism = [&](const Vec3& x, double slack) {
    const Vec3 r = x - plane_point;
    return std::abs(r.dot(across)) <= hw + slack && std::abs(r.dot(up)) <= hh + slack;
  };
  // The box's twelve edges: corners differing in one index bit.
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;
      const Vec3 &p = corners[std::size_t(a)], &q = corners[std::size_t(b)];
      for (const auto& [dir, limit] : {std::pair{across, hw}, std::pair{up, hh}})
        for (const double side : {-limit, limit}) {
          const double dp = (p - plane_point).dot(dir) - side,
                       dq = (q - plane_point).dot(dir) - side;
          if ((dp < 0) == (dq < 0) || dp == dq) continue;
          const Vec3 x = p + dp / (dp - dq) * (q - p);
          if (in_prism(x, 1e-9 * (limit + 1))) out.push_back(x);
        }
    }
  // The prism's edge lines through the rectangle's corners: the part of each line inside the
  // box (slabs along the box's axes), its point farthest behind the plane.
  for (const double u : {-hw, hw})
    for (const double v : {-hh, hh}) {
      const Vec3 origin = plane_point + u * across + v * up;
      double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const Vec3 axis = axes.col(k);
        const double o = (origin - centre).dot(axis), d = -wall.normal.dot(axis);
        if (std::abs(d) < 1e-12) {
          inside = std::abs(o) <= half[k];
          continue;
        }
        double t0 = (-half[k] - o) / d, t1 = (half[k] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
      }
      if (inside && lo <= hi && std::isfinite(hi)) out.push_back(origin - hi * wall.normal);
    }
  const double same = 1e-6 * (1 + half.maxCoeff());
  std::erase_if(out, [&](const Vec3& x) {
    for (const Vec3& c : corners)
      if ((x - c).norm() <= same) return true;
    return false;
  });
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = out.size(); j-- > i + 1;)
      if ((out[i] - out[j]).norm() <= same) out.erase(out.begin() + long(j));
}

}  // namespace

void Simulation::assemble_body_contacts(const model::Model& m) {
  std::map<int, const model::ElementSpec*> spec_of;
  for (const auto& e : m.elements) spec_of[e.id] = &e;
  // Members that can enter a body: every beam and SuperBeam, one contact per model member.
  std::map<long, std::size_t> member_of;
  for (const auto& g : groups_) {
    if (const std::string type = g->type_name(); type != "beam" && type != "superbeam") continue;
    for (std::size_t e = 0; e < g->size(); ++e) {
      const model::ElementSpec& es = *spec_of.at(g->ids[e]);
      double radius = 0;
      const auto& outline = m.sections[std::size_t(es.section)].outline;
      for (const auto& [y, z] : outline) radius = std::max(radius, std::hypot(y, z));
      const long key = es.member >= 0 ? es.member : -1 - long(es.id);
      const auto [it, added] = member_of.emplace(key, member_of.size());
      const Interface& ia = g->interfaces[2 * e];
      FacePolygon hull = convex_hull({outline.begin(), outline.end()});
      if (hull.empty()) hull.assign(outline.begin(), outline.end());  // a flat outline
      const Interface& ib = g->interfaces[2 * e + 1];
      segments_.push_back({ia.node, ib.node, radius, it->second, std::move(hull),
                           std::array<Mat3, 2>{ia.frame, ib.frame}, g->ids[e]});
    }
  }
  const std::size_t contacts = join_straight_members(member_of.size());
  for (std::size_t r = 0; r < m.rigid_bodies.size(); ++r) {
    const model::RigidBody& rb = m.rigid_bodies[r];
    if (!rb.contact) continue;
    const model::BodyContact& c = *rb.contact;
    BodySkin skin;
    skin.body = r;
    skin.master = rigid_[r].master;
    const Mat3& P = nodes_.R[skin.master];  // body frame at t = 0
    skin.sphere = c.sphere;
    skin.centre = P.transpose() * (c.centre - nodes_.x[skin.master]);
    skin.axes = P.transpose() * c.axes;
    skin.half = c.half_sizes;
    skin.radius = c.radius;
    skin.crush = c.crush;
    skin.stiffness = c.stiffness;
    skin.walls.assign(walls_.size(), {});
    // A wall that lists its nodes meets the bodies that have one of them (a barrier's backing
    // block behind the struck side only).
    for (const Wall& w : walls_) {
      // A barrier's backing meets every body with a skin, as the barrier does (§15.5).
      bool meets = w.spec.nodes.empty() || w.backing;
      for (std::size_t node : rigid_[r].slaves) meets = meets || w.applies[node];
      skin.meets_wall.push_back(meets);
    }
    // A skin that starts inside a wall would be crushed at once and thrown out with energy
    // nothing supplied, as a node starting behind one would (§6): refused.
    {
      std::vector<Vec3> points;
      if (c.sphere)
        points.assign(1, c.centre);
      else
        points = box_corners(c.centre, c.axes, c.half_sizes);
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        if (!skin.meets_wall[w]) continue;
        const model::Wall& wall = walls_[w].spec;
        double deepest = 0;
        for (const Vec3& p : points)
          if (walls_[w].covers(p, 0))
            deepest =
                std::max(deepest, (wall.point - p).dot(wall.normal) + (c.sphere ? c.radius : 0.0));
        if (deepest > 1e-6)
          throw detail::error_at(
              c.source, fmt::format("rigid body '{}': its contact {} starts {:.4g} mm behind {}: "
                                    "a skin cannot start crushed; move it onto or in front of "
                                    "the wall",
                                    rb.name, c.sphere ? "sphere" : "box", deepest,
                                    wall.name.empty() ? std::string("the wall")
                                                      : "wall '" + wall.name + "'"));
      }
    }
    skin.members.assign(contacts, {});
    // A body's own members ride with it and never enter it.
    for (std::size_t g = 0; g < segments_.size(); ++g)
      if (rigid_of_[segments_[g].a] != int(r) && rigid_of_[segments_[g].b] != int(r))
        skin.segments.push_back(g);
    // Sample points half the box's smallest half size (the sphere's half radius) apart along
    // each segment as it is at the start, at most 64 pieces.
    const double spacing = 0.5 * (c.sphere ? c.radius : c.half_sizes.minCoeff());
    skin.sample_count.assign(segments_.size(), 0);
    skin.sample_offset.assign(segments_.size(), 0);
    std::size_t total = 0;
    for (const std::size_t g : skin.segments) {
      const double L = (nodes_.x[segments_[g].b] - nodes_.x[segments_[g].a]).norm();
      skin.sample_count[g] = std::clamp(int(std::ceil(L / spacing)), 1, 64);
      skin.sample_offset[g] = total;
      total += std::size_t(skin.sample_count[g]) + 1;
    }
    skin.samples.assign(total, {});
    skin.record.name = rb.name;
    skins_.push_back(std::move(skin));
  }
  skin_wall_force_.assign(walls_.size(), 0.0);
  // A member that starts inside a skin would be pushed out at once with energy nothing
  // supplied (a bar 30 mm into a box at rest threw the body sideways with 45 J): refused, as a
  // skin starting behind a wall is.
  for (BodySkin& s : skins_) {
    const auto [depth, g] = member_contact(s, skin_box(s), true);
    if (!(depth > 1e-6)) continue;
    const model::RigidBody& rb = m.rigid_bodies[s.body];
    const ContactSegment& seg = segments_[g];
    auto name = [&](std::size_t node) {
      return node < node_ids_.size() ? std::to_string(node_ids_[node]) : std::string("internal");
    };
    throw detail::error_at(
        rb.contact->source,
        fmt::format("rigid body '{}': element {} (nodes {}, {}) starts {:.4g} mm inside its "
                    "contact {}: a skin cannot start crushed; shrink or move the {} so that it "
                    "clears the member's section",
                    rb.name, seg.element, name(seg.a), name(seg.b), depth,
                    s.sphere ? "sphere" : "box", s.sphere ? "sphere" : "box"));
  }
  note_skin_neighbours();
}

Simulation::SkinBox Simulation::skin_box(const BodySkin& s) const {
  const std::size_t k = s.master;
  const Mat3& R = nodes_.R[k];
  SkinBox b;
  b.centre = nodes_.x[k] + R * s.centre;
  b.axes = R * s.axes;
  // The box's (sphere's) extent along the global axes: most members are nowhere near it.
  b.extent = s.sphere ? Vec3::Constant(s.radius) : Vec3(b.axes.cwiseAbs() * s.half);
  if (s.sphere)
    b.radius = s.radius;
  else
    b.half = s.half;
  b.surface_speed = nodes_.v[k].norm() +
                    nodes_.w[k].norm() * (s.centre.norm() + (s.sphere ? s.radius : s.half.norm()));
  return b;
}

SegmentReach Simulation::segment_reach(std::size_t g) const {
  const ContactSegment& seg = segments_[g];
  const Vec3& xa = nodes_.x[seg.a];
  const Vec3& xb = nodes_.x[seg.b];
  return {xa.cwiseMin(xb), xa.cwiseMax(xb), nodes_.v[seg.a].norm() + nodes_.v[seg.b].norm()};
}

bool Simulation::SkinBox::apart(const SegmentReach& seg, double margin) const {
  const Vec3 reach = extent + Vec3::Constant(margin);
  return ((seg.lo - centre).array() > reach.array()).any() ||
         ((centre - seg.hi).array() > reach.array()).any();
}

bool Simulation::SkinBox::apart(const Vec3& a, const Vec3& b, double margin) const {
  if (radius >= 0) {
    const Vec3 d = b - a;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((centre - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * d - centre).norm() > radius + margin;
  }
  const Vec3 qa = axes.transpose() * (a - centre), qb = axes.transpose() * (b - centre);
  const Vec3 reach = half + Vec3::Constant(margin);
  return (qa.cwiseMin(qb).array() > reach.array()).any() ||
         ((-qa.cwiseMax(qb)).array() > reach.array()).any();
}

double Simulation::skin_margin(const SkinBox& b, double segment_speed) const {
  return std::max(kSkinApproach, 4 * dt_ * (segment_speed + b.surface_speed));
}

bool Simulation::note_skin_neighbours() {
  bool lighter = false;
  for (BodySkin& s : skins_) {
    const SkinBox box = skin_box(s);
    for (const std::size_t g : s.segments) {
      const ContactSegment& seg = segments_[g];
      const SegmentReach reach = segment_reach(g);
      lighter =
          take_lighter_near(s, box, seg, seg.radius + skin_margin(box, reach.speed)) || lighter;
    }
  }
  return lighter;
}

bool Simulation::take_lighter_near(BodySkin& s, const SkinBox& box, const ContactSegment& seg,
                                   double margin) const {
  // The mass first: most segments near a skin carry no lighter node.
  const double mass = lightest_free_node(s, seg);
  if (!(mass < s.lightest_near) || box.apart(nodes_.x[seg.a], nodes_.x[seg.b], margin))
    return false;
  s.lightest_near = mass;
  return true;
}

double Simulation::lightest_free_node(const BodySkin& s, const ContactSegment& seg) const {
  double lightest = std::numeric_limits<double>::infinity();
  for (std::size_t node : {seg.a, seg.b}) {
    // A node held in all three translations cannot be moved by the skin: a wall to it. A node
    // of another rigid body moves with that body: its mass at the node is its centre's and its
    // turning's, 1 / (1/M + r^2/I) (another body's skin is not this one's).
    double mass = nodes_.mass[node];
    if (rigid_of_[node] >= 0) {
      const std::size_t k = rigid_[std::size_t(rigid_of_[node])].master;
      if (k == s.master) continue;
      const double I = detail::least_positive(nodes_.inertia[k]);
      const double r = (nodes_.x[node] - nodes_.x[k]).norm();
      mass = 1 / (1 / nodes_.mass[k] + (I > 0 ? r * r / I : 0.0));
    } else if ((fixed_[node] & 7) == 7) {
      continue;
    }
    if (mass > 0) lightest = std::min(lightest, mass);
  }
  return lightest;
}

void Simulation::push_contact(std::size_t node, const Vec3& point, const Vec3& force) {
  // On a rigid body's node the force acts on the body, at the point, through its master.
  const std::size_t owner =
      rigid_of_[node] >= 0 ? rigid_[std::size_t(rigid_of_[node])].master : node;
  const Vec3 moment = (point - nodes_.x[owner]).cross(force);
  nodes_.f[owner] += force;
  f_wall_[owner] += force;
  nodes_.m[owner] += moment;
  m_wall_[owner] += moment;
}

void Simulation::body_contact() {
  std::fill(skin_wall_force_.begin(), skin_wall_force_.end(), 0.0);
  if (skins_.empty()) return;
  // Each segment's bounding box and closing speed once per step, not once per skin: the broad
  // phase below tests every segment against every box, and most are far from all of them.
  segment_reach_.resize(segments_.size());
  double fastest_segment = 0;  // the largest sum of a segment's two node speeds
  for (std::size_t g = 0; g < segments_.size(); ++g) {
    segment_reach_[g] = segment_reach(g);
    fastest_segment = std::max(fastest_segment, segment_reach_[g].speed);
  }
  for (BodySkin& s : skins_) {
    const std::size_t k = s.master;
    const SkinBox box = skin_box(s);
    // The last drift moved every point of the box by at most dt times its surface speed and
    // every segment's bounding box by at most dt times its nodes' speeds (the velocities it
    // drifted with are today's; 1.25 covers a rotation's arc against its chord).
    constexpr double kTravelSafety = 1.25, kNearSlack = 20.0;  // -, mm
    if (s.near_slack >= 0)
      s.near_slack -= kTravelSafety * dt_prev_ * (box.surface_speed + fastest_segment);
    const double widest_margin = skin_margin(box, fastest_segment);
    if (s.near_slack < 0 || widest_margin > s.near_margin) {
      s.near_margin = 2 * widest_margin;
      s.near_slack = kNearSlack;
      s.near.clear();
      for (const std::size_t g : s.segments)
        if (!box.apart(segment_reach_[g], segments_[g].radius + s.near_margin + s.near_slack))
          s.near.push_back(g);
    }
    const Vec3& centre = box.centre;
    const Mat3& A = box.axes;
    // The box's corners, or the sphere's centre.
    std::vector<Vec3>& points = skin_points_;
    if (s.sphere)
      points.assign(1, centre);
    else
      points = box_corners(centre, A, s.half);
    // Walls: the penetration is the deepest point's (a corner, or the sphere's lowest point).
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const model::Wall& wall = walls_[w].spec;
      if (!s.meets_wall[w]) continue;
      const Vec3 plane = wall.point + time_ * wall.velocity;
      // A finite wall: only the box's points in front of its rectangle (the sphere's centre).
      // A point that comes in front of the rectangle already well behind its plane has gone
      // round its edge: it is beside the wall, as a node is (Wall::meets), until it is back in
      // front of the plane or off the rectangle. A point in front of the rectangle since the
      // last step stays in contact however deep (a crushed skin rebounding and coming back).
      SkinContact& contact = s.walls[w];
      const bool finite = wall.width > 0 && time_ > 0;
      const double travel = 1.0 + dt_ * box.surface_speed;
      unsigned covered = 0, in_front = 0;  // bit k: point k
      std::array<double, 8> penetration{};
      double deepest = -std::numeric_limits<double>::infinity();
      std::size_t deepest_point = 0;
      for (std::size_t k = 0; k < points.size(); ++k) {
        if (!walls_[w].covers(points[k], time_)) continue;
        const unsigned bit = 1u << k;
        in_front |= bit;
        penetration[k] = (plane - points[k]).dot(wall.normal) + (s.sphere ? s.radius : 0.0);
        if (finite && !(contact.in_front & bit) && penetration[k] > travel) contact.beside |= bit;
        if (penetration[k] <= 0) contact.beside &= ~bit;
        if (contact.beside & bit) continue;
        covered |= bit;
        if (penetration[k] > deepest) {
          deepest = penetration[k];
          deepest_point = k;
        }
      }
      contact.beside &= in_front;
      contact.in_front = in_front;
      // A box overhanging the rectangle's edge presses it where it lies over it, not only at
      // its corners in front: with those alone a box whose centre of mass was over the wall
      // tipped about its two corners there and its face went through the edge unopposed
      // (docs/derivations.md §16). Points on the edges count once the box presses at a corner,
      // has pressed there the step before, or arrives from the front (as a corner does).
      std::vector<Vec3>& edge_points = skin_edge_points_;
      edge_points.clear();
      if (finite && !s.sphere) {
        box_points_on_rectangle_edges(centre, A, s.half, points, wall, plane, edge_points);
        double deepest_edge = -std::numeric_limits<double>::infinity();
        for (const Vec3& x : edge_points)
          deepest_edge = std::max(deepest_edge, (plane - x).dot(wall.normal));
        const bool edges_count = !edge_points.empty() &&
                                 (covered != 0 || contact.edges_pressing || deepest_edge <= travel);
        if (!edges_count) edge_points.clear();
        contact.edges_pressing = edges_count && deepest_edge > 0;
        if (edges_count && deepest_edge > deepest) deepest = deepest_edge;
      } else {
        contact.edges_pressing = false;
      }
      if (!std::isfinite(deepest)) continue;  // off a finite wall's edge
      if (deepest <= 0 && s.walls[w].deepest == 0) continue;
      const double f = s.walls[w].force(s.crush, s.stiffness, deepest);
      s.record.max_crush = std::max(s.record.max_crush, deepest);
      if (f <= 0) continue;
      // Where it acts: the pressed points' middle weighted by their penetration, as a bed of
      // springs under the face would carry it. A face landing flat is pushed at its centre,
      // one tilting onto an edge moves the force towards that edge smoothly (at the deepest
      // points alone the force jumped from the face's centre to its edge at the first tilt,
      // and a box sliding with friction rocked and bounced on that switch).
      Vec3 at = Vec3::Zero();
      double weight = 0;
      for (std::size_t k = 0; k < points.size(); ++k)
        if ((covered >> k & 1u) && penetration[k] > 0) {
          at += penetration[k] * points[k];
          weight += penetration[k];
        }
      for (const Vec3& x : edge_points)
        if (const double pen = (plane - x).dot(wall.normal); pen > 0) {
          at += pen * x;
          weight += pen;
        }
      // (Round-off can leave a force with no point in: it acts at the deepest, as it is.)
      at = weight > 0 ? Vec3(at / weight) : covered ? points[deepest_point] : edge_points.front();
      if (s.sphere) at -= s.radius * wall.normal;
      push_contact(k, at, f * wall.normal);
      if (wall.friction > 0) skin_friction(k, at, wall, f);
      skin_wall_force_[w] += f;
      s.record.peak = std::max(s.record.peak, f);
    }
    member_contact(s, box, false);
  }
}

std::pair<double, std::size_t> Simulation::member_contact(BodySkin& s, const SkinBox& box,
                                                          bool dry) {
  const std::size_t k = s.master;
  const Vec3& centre = box.centre;
  const Mat3& A = box.axes;
  // Each member's deepest point inside the box (or sphere) sets its force, which its points
  // inside share; the body takes the opposite forces there.
  using Deepest = SamplePoint;
  std::vector<Deepest>& deepest = member_deepest_;
  deepest.assign(s.members.size(), Deepest{});
  inside_.clear();
  depth_sum_.assign(s.members.size(), 0.0);
  std::pair<double, std::size_t> start{0.0, 0};
  if (!dry) ++s.pass;
  for (const std::size_t g : dry ? s.segments : s.near) {
    const ContactSegment& seg = segments_[g];
    const SegmentReach reach = dry ? segment_reach(g) : segment_reach_[g];
    if (!dry) {
      // A lighter node coming near shortens the step before it can touch (skin_frequency): near
      // in the box's own axes, so that the step does not depend on how the model is turned (by
      // the bounding boxes along the global axes, a car turned 30 degrees about [1, 1, 1] took a
      // 2 % shorter step and lost its symmetry).
      const double margin = seg.radius + skin_margin(box, reach.speed);
      if (box.apart(reach, margin)) continue;
      if (take_lighter_near(s, box, seg, margin)) skin_neighbour_nearer_ = true;
    }
    if (box.apart(reach, seg.radius)) continue;
    const Vec3 xa = nodes_.x[seg.a], xb = nodes_.x[seg.b];
    const Vec3 d = xb - xa;
    const double L = d.norm();
    // Only the part of the segment within the box grown by the section's radius (the
    // sphere's bounding box) can hold a sample inside: the segment clipped to those slabs in
    // the box's axes. A sample outside them has a negative penetration and would count for
    // nothing, so the samples taken are the same as along the whole segment.
    const Vec3 qa = A.transpose() * (xa - centre), qd = A.transpose() * d;
    double t0 = 0, t1 = 1;
    for (int i = 0; i < 3 && t0 <= t1; ++i) {
      const double limit = (s.sphere ? s.radius : s.half[i]) + seg.radius;
      if (std::abs(qd[i]) < 1e-12 * (1 + L)) {
        if (std::abs(qa[i]) > limit) t1 = -1;
        continue;
      }
      double ta = (-limit - qa[i]) / qd[i], tb = (limit - qa[i]) / qd[i];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) continue;
    // The member is the prism of its section along the segment, with flat ends: along a
    // direction its section reaches as far as its outline does (ContactSegment::reach). A
    // sphere of the outline's radius swept along it put a cap of that radius on each end and
    // the radius all round: a sill ending 110 mm behind a wheel's box started 49 mm inside
    // it, and a hinge pillar 120 mm deep reached 78 mm towards the wheel instead of 60.
    const std::array<Vec3, 2> section = seg.section_axes(nodes_.R[seg.a], nodes_.R[seg.b]);
    // Towards the box's centre from a face with outward normal +A_i (first) and -A_i.
    std::array<Vec3, 2> box_reach{};
    // Where it presses towards -A_0, -A_1, -A_2, +A_0, ..., found for a face when a point is
    // past it (most segments near a box have none, and the search is the reach's cost again).
    Eigen::Matrix<double, 6, 1> box_most;
    std::array<Eigen::Matrix<double, 6, 1>, 2> box_along;
    std::array<Vec3, 6> box_press{};
    unsigned pressed_found = 0;  // bit k: box_press[k] found
    auto box_presses = [&](std::size_t k) -> const Vec3& {
      if (!(pressed_found >> k & 1u)) {
        box_press[k] = seg.presses(section, box_along[0](Eigen::Index(k)),
                                   box_along[1](Eigen::Index(k)), box_most(Eigen::Index(k)));
        pressed_found |= 1u << k;
      }
      return box_press[k];
    };
    if (!s.sphere) {
      Eigen::Matrix<double, 3, 6> directions;
      directions << -A, A;
      box_most = seg.reach<6>(section, directions, nullptr, &box_along);
      box_reach = {box_most.head<3>(), box_most.tail<3>()};
    }
    // How deep the point p of the centre line is, along which normal, and through which face
    // of a box; `held`, a point inside at the last pass (its face or direction kept).
    auto sample_depth = [&](const Vec3& p, const BodySkin::Sample* held, int end) {
      struct {
        double depth;
        Vec3 normal;
        int face;
        Vec3 lever;
      } hit{-std::numeric_limits<double>::infinity(), Vec3::Zero(), -1, Vec3::Zero()};
      if (s.sphere) {
        // Across (face 0): in the plane of the member's section at p, the sphere's slice there,
        // a disc of radius sqrt(R^2 - s^2) at distance s along the member from the centre,
        // overlaps the section by that radius plus the section's reach towards the sphere's
        // axis point, less their distance; out along that distance, square to the member.
        // (Radially out from the sphere's centre instead, the points beside the nearest one
        // were pushed along the member, and a bar went through a sphere.) A point held that
        // has gone past the sphere's axis keeps its direction.
        const Vec3 r = p - centre;
        const double along = L > 0 ? r.dot(d) / L : 0.0;
        const Vec3 across = L > 0 ? Vec3(r - along * d / L) : r;
        const double slice2 = s.radius * s.radius - along * along;
        const double dist = across.norm();
        if (slice2 > 0 && dist > 0) {
          const bool past_axis = held && held->face == 0 && across.dot(held->normal) <= 0;
          hit.normal = past_axis ? held->normal : Vec3(across / dist);
          std::array<Vec3, 1> presses;
          hit.depth = std::sqrt(slice2) + seg.reach<1>(section, -hit.normal, &presses)(0) -
                      (past_axis ? across.dot(hit.normal) : dist);
          hit.face = 0;
          hit.lever = presses[0];
        }
        // End on (face 1), at a segment's end: its flat section, a disc of the section's
        // reach, pressed by the sphere beyond it, out from the sphere's centre to the disc's
        // nearest point. A point coming in takes the lesser of the two penetrations (the side
        // it has just crossed). (Across alone, a sphere meeting a bar end-on had no direction
        // to push it and pushed it sideways or along itself, making energy.)
        if (end >= 0 && L > 0 && !(held && held->face == 0)) {
          const Vec3 out = (end == 1 ? 1.0 : -1.0) * d / L;
          const Vec3 to_centre = centre - p;
          const double beyond = to_centre.dot(out);
          if (beyond > 0) {
            const Vec3 lateral = to_centre - beyond * out;
            const double off = lateral.norm();
            std::array<Vec3, 1> rim{Vec3::Zero()};
            const double disc = off > 0 ? seg.reach<1>(section, lateral / off, &rim)(0) : 0.0;
            const Vec3 gap = -beyond * out - std::max(0.0, off - disc) *
                                                 (off > 0 ? Vec3(lateral / off) : Vec3::Zero());
            const double depth = s.radius - gap.norm();
            const bool keep = held && held->face == 1;
            const bool across_in = hit.face == 0 && hit.depth > 0;
            if (keep || (!across_in && depth > hit.depth) ||
                (across_in && depth > 0 && depth < hit.depth)) {
              hit.depth = depth;
              hit.normal = gap.norm() > 0 ? Vec3(gap / gap.norm()) : Vec3(-out);
              hit.face = 1;
              hit.lever = off > disc ? rim[0] : Vec3(lateral);  // the rim, or facing the centre
            }
          }
        }
        return hit;
      }
      const Vec3 q = A.transpose() * (p - centre);
      // How far the section at p is past face (i, side) into the box: the box's half size
      // plus the section's reach towards the box's centre, less the centre line's distance
      // out from the centre plane along the face's normal.
      auto past = [&](int i, std::size_t side) {
        return s.half[i] + box_reach[side][i] - (side == 0 ? q[i] : -q[i]);
      };
      auto side_of = [&](int i) { return std::size_t(q[i] >= 0 ? 0 : 1); };
      int axis = 0;
      if (held && held->face >= 0) {
        // A point already in is pushed back out through the face it came in by, however deep
        // it has gone, while it is within the box's other two extents. (Through the face
        // nearest it, a hinge pillar pushed 60 mm into a wheel's 200 mm wide box was nearer its
        // side face than its rear: it was pushed sideways from less deep, the skin unloaded,
        // and the wheel swallowed the pillar and the sill's end.)
        axis = held->face / 2;
        const auto side = std::size_t(held->face % 2);
        hit.depth = past(axis, side);
        for (int i = 0; i < 3; ++i)
          if (const double beside = past(i, side_of(i)); i != axis && beside <= 0)
            hit.depth = std::min(hit.depth, beside);  // out past a side: not inside
        hit.face = held->face;
      } else {
        // A point coming in: through the face it is least far past, the section's reach
        // included (the face it has just crossed); inside only if past all three. (Per point:
        // with one face per member, a box sliding along a bar that lies across its edge pushed
        // the points that came in through the side out through the front, and made energy.)
        double least = past(0, side_of(0));
        for (int i = 1; i < 3; ++i)
          if (const double v = past(i, side_of(i)); v < least) {
            least = v;
            axis = i;
          }
        hit.depth = least;
        hit.face = 2 * axis + int(side_of(axis));
      }
      hit.normal = (hit.face % 2 == 0 ? 1.0 : -1.0) * A.col(axis);
      if (hit.depth > 0) hit.lever = box_presses(std::size_t(hit.face % 2 == 0 ? axis : 3 + axis));
      return hit;
    };
    const int n = s.sample_count[g];
    const int first = std::max(0, int(std::ceil(t0 * n - 1e-9)));
    const int last = std::min(n, int(std::floor(t1 * n + 1e-9)));
    // A sphere pressing a segment's end on: the end's section takes it, and the points behind
    // the end do not come in across (inside the sphere sideways by as much as its slice, they
    // came in deep, from nothing: a sphere 1 mm off a bar's axis made 119 J).
    using Hit = decltype(sample_depth(Vec3(), nullptr, -1));
    // The deepest a point can come in within a step (twice the closing speed's bound).
    const double entry_limit = 2 * dt_prev_ * (box.surface_speed + reach.speed);
    std::array<Hit, 2> end_hit{};
    std::array<bool, 2> end_taken{false, false};
    bool end_on = false;
    auto sample_state = [&](int j) -> BodySkin::Sample& {
      return s.samples[s.sample_offset[g] + std::size_t(j)];
    };
    if (s.sphere)
      for (int e = 0; e < 2; ++e) {
        const int j = e == 0 ? 0 : n;
        if (j < first || j > last) continue;
        const BodySkin::Sample& state = sample_state(j);
        const bool was_in = !dry && state.pass == s.pass - 1;
        end_hit[std::size_t(e)] =
            sample_depth(xa + double(j) / n * d, was_in ? &state : nullptr, e);
        end_taken[std::size_t(e)] = true;
        end_on = end_on || (end_hit[std::size_t(e)].face == 1 && end_hit[std::size_t(e)].depth > 0);
      }
    for (int j = first; j <= last; ++j) {
      const double t = double(j) / n;
      const Vec3 p = xa + t * d;
      BodySkin::Sample& state = sample_state(j);
      const bool was_in = !dry && state.pass == s.pass - 1;
      Hit hit;
      if (j == 0 && end_taken[0]) {
        hit = end_hit[0];
      } else if (j == n && end_taken[1]) {
        hit = end_hit[1];
      } else {
        hit = sample_depth(p, was_in ? &state : nullptr, -1);
        if (end_on && !(was_in && state.face == 0)) hit.depth = -1;  // behind a pressed end
      }
      if (dry) {
        if (hit.depth > start.first) start = {hit.depth, g};
        continue;
      }
      // A point comes in no deeper than it and the skin can have closed in during the last
      // step; what it is found deeper than that is an offset it keeps while inside and that
      // never presses (LS-DYNA's "ignore initial penetration", applied to every point coming
      // in): a point that appears deep inside, past a box's edge where the broad phase had
      // left it out or behind a sphere's pressed end, would otherwise push with energy nothing
      // supplied.
      if (was_in) {
        hit.depth -= state.offset;
      } else if (hit.depth > entry_limit) {
        state.offset = hit.depth - entry_limit;
        hit.depth = entry_limit;
      } else {
        state.offset = 0;
      }
      if (hit.depth > 0) {
        state.pass = s.pass;
        state.face = hit.face;
        state.normal = hit.normal;
      }
      Deepest& best = deepest[seg.member];
      if (hit.depth > best.depth) best = {hit.depth, g, t, hit.normal, 0.0, hit.lever};
      // A sphere's contact with a member is a point, where the member comes deepest (its
      // patch, sqrt(2 R depth) long, is shorter than the samples' spacing): its whole force acts
      // there (below). A box's face loads the length it presses.
      if (hit.depth > 0 && !s.sphere) {
        // Each sample stands for its piece of the segment, half a piece at the segment's ends:
        // a node between two elements of a member is sampled by both, once in all, so the
        // share does not depend on how the member is divided.
        const double weight = hit.depth * (j == 0 || j == n ? 0.5 : 1.0) * L / n;
        inside_.push_back({hit.depth, g, t, hit.normal, weight, hit.lever});
        depth_sum_[seg.member] += weight;
      }
    }
    // A sphere is deepest where the centre line comes nearest its centre, which the samples
    // (half its radius apart) may straddle: that point sets the member's force too (the stop
    // of a sphere on a bar depended on where the bar's samples fell, by up to 3.5 %). Its
    // state is the nearest sample's.
    if (s.sphere && L > 0 && !end_on) {
      const double tc =
          std::clamp((centre - xa).dot(d) / (L * L), std::max(t0, 0.0), std::min(t1, 1.0));
      const int nearest = std::clamp(int(std::lround(tc * n)), 0, n);
      const BodySkin::Sample& near_state = sample_state(nearest);
      // (Its pass is this one's when the nearest sample was inside now; it was inside before.)
      const bool held = near_state.pass >= s.pass - 1 && near_state.pass >= 0;
      auto hit = sample_depth(xa + tc * d, !dry && held ? &near_state : nullptr, -1);
      if (dry) {
        if (hit.depth > start.first) start = {hit.depth, g};
        continue;
      }
      hit.depth = held ? hit.depth - near_state.offset : std::min(hit.depth, entry_limit);
      Deepest& best = deepest[seg.member];
      if (hit.depth > best.depth) best = {hit.depth, g, tc, hit.normal, 0.0, hit.lever};
    }
  }
  if (dry) return start;
  // The member's force, from its deepest point's penetration, is shared by its points inside
  // in proportion to their penetration: a face pressing a member along a length loads that
  // length, not one point of it.
  std::vector<double>& force = member_force_;
  force.assign(s.members.size(), 0.0);
  for (std::size_t mbr = 0; mbr < s.members.size(); ++mbr) {
    const Deepest& best = deepest[mbr];
    if (best.depth <= 0 && s.members[mbr].deepest == 0) continue;
    force[mbr] = s.members[mbr].force(s.crush, s.stiffness, std::max(best.depth, 0.0));
    s.record.max_crush = std::max(s.record.max_crush, best.depth);
    if (best.depth > 0) s.record.peak = std::max(s.record.peak, force[mbr]);
  }
  // The body takes the points' forces as one resultant about its centre.
  Vec3 on_body = Vec3::Zero(), moment_on_body = Vec3::Zero();
  // Force F at point q, at the section's point that presses: the nodes take it by the lever
  // rule along the segment, and its moment about the centre line likewise.
  auto press = [&](const SamplePoint& q, const Vec3& F) {
    const ContactSegment& seg = segments_[q.segment];
    const Vec3 p = (1 - q.t) * nodes_.x[seg.a] + q.t * nodes_.x[seg.b] + q.lever;
    push_contact(seg.a, nodes_.x[seg.a] + q.lever, (1 - q.t) * F);
    push_contact(seg.b, nodes_.x[seg.b] + q.lever, q.t * F);
    on_body -= F;
    moment_on_body -= (p - nodes_.x[k]).cross(F);
  };
  for (const SamplePoint& q : inside_) {
    const std::size_t mbr = segments_[q.segment].member;
    const double f = force[mbr] * q.weight / depth_sum_[mbr];
    if (f > 0) press(q, f * q.normal);
  }
  // A sphere's member, or a box's whose deepest point alone is inside (round-off): the force
  // acts at the deepest point.
  for (std::size_t mbr = 0; mbr < s.members.size(); ++mbr)
    if (force[mbr] > 0 && !(depth_sum_[mbr] > 0))
      press(deepest[mbr], force[mbr] * deepest[mbr].normal);
  nodes_.f[k] += on_body;
  f_wall_[k] += on_body;
  nodes_.m[k] += moment_on_body;
  m_wall_[k] += moment_on_body;
  return start;
}

void Simulation::skin_friction(std::size_t k, const Vec3& at, const model::Wall& wall,
                               double normal_force) {
  // Coulomb friction against the sliding of the body's point on the wall: mu times the skin's
  // force, at most what stops that sliding within the step on the point's effective mass
  // (1/M + |r x t|^2 / I; the least principal inertia, so never more), as a node's penalty
  // friction is. Booked as friction, force and moment.
  const Vec3 arm = at - nodes_.x[k];
  const Vec3 vr = nodes_.v[k] + (nodes_.R[k] * nodes_.w[k]).cross(arm) - wall.velocity;
  const Vec3 vt = vr - vr.dot(wall.normal) * wall.normal;
  const double slide = vt.norm();
  if (!(slide > 0)) return;
  const Vec3 along = vt / slide;
  double inverse_mass = 1 / nodes_.mass[k];
  if (const double I = detail::least_positive(nodes_.inertia[k]); I > 0)
    inverse_mass += arm.cross(along).squaredNorm() / I;
  const double dta = 0.5 * (dt_prev_ + dt_);
  const double ft = std::min(wall.friction * normal_force, slide / (inverse_mass * dta));
  const Vec3 F = -ft * along, moment = arm.cross(F);
  nodes_.f[k] += F;
  f_friction_[k] += F;
  nodes_.m[k] += moment;
  m_friction_[k] += moment;
}

double Simulation::skin_frequency() const {
  // A skin's stiffness on the body's centre through the arm of its farthest point, and on a
  // member's node (the whole force can land on one node).
  double w2 = 0;
  for (const BodySkin& s : skins_) {
    const double M = nodes_.mass[s.master];
    const double I = detail::least_positive(nodes_.inertia[s.master]);
    const double arm = s.centre.norm() + (s.sphere ? s.radius : s.half.norm());
    // A spring between the body's point and a node: the two inverse masses add (a rigid
    // wall is the node of infinite mass).
    double inverse_mass = 1 / M + (I > 0 ? arm * arm / I : 0.0);
    if (std::isfinite(s.lightest_near)) inverse_mass += 1 / s.lightest_near;
    w2 = std::max(w2, s.stiffness * inverse_mass);
  }
  return std::sqrt(w2);
}

}  // namespace macrocrash::solver
