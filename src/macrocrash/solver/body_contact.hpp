// Semi-rigid bodies (issue 11 §4, docs/derivations.md §16): a rigid body's contact box or sphere,
// moving with the body, whose skin crushes by a force-penetration curve against walls and
// against the beam and SuperBeam members that enter it (node-to-beam: an engine pushing into a
// cross member). Barriers meet the box through its footprint (barrier.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "macrocrash/core/curve.hpp"
#include "macrocrash/solver/node_store.hpp"

namespace macrocrash::solver {

// The skin's force against penetration: loading along the crush curve (its last slope kept
// beyond it), unloading and reloading elastic with `stiffness` from the deepest point reached.
struct SkinContact {
  double deepest = 0;  // deepest penetration so far, mm
  // A wall's, bit k for the box's corner k: in front of its rectangle last step; gone round its
  // edge (beside it, not on it).
  unsigned in_front = 0, beside = 0;
  // A box overhanging a finite wall's edge: its points on the rectangle's edges pressed it
  // last step (they may stay in however deep, as a corner in front may).
  bool edges_pressing = false;
  double force(const Curve& crush, double stiffness, double penetration);
};

struct BodySkinRecord {
  std::string name;
  double peak = 0;       // largest contact force, kN
  double max_crush = 0;  // deepest penetration, mm
};

struct BodySkin {
  std::size_t body = 0, master = 0;
  bool sphere = false;
  Vec3 centre = Vec3::Zero();    // from the master, in its frame
  Mat3 axes = Mat3::Identity();  // box axes in the master's frame
  Vec3 half = Vec3::Zero();
  double radius = 0;
  Curve crush;
  double stiffness = 0;
  std::vector<SkinContact> walls;  // per wall
  // Per wall: whether it meets this body (a wall that lists its nodes meets the bodies that
  // have one of them), fixed at assembly.
  std::vector<char> meets_wall;
  std::vector<SkinContact> members;   // per member that can enter it
  std::vector<std::size_t> segments;  // the segments that can enter it: not its body's own
  // Its sample points along each segment (fixed at assembly, from the segment's length: the
  // same material points every step), sample_offset[g] + j the j-th of segment g's
  // sample_count[g] + 1, and each one's state: a point inside at the last pass keeps the face
  // (a box) or the direction (a sphere) it is pushed out through (docs/derivations.md §16).
  std::vector<int> sample_count;
  std::vector<std::size_t> sample_offset;
  struct Sample {
    long pass = -1;  // the last pass (body_contact call) it was inside at
    int face = -1;   // a box's: 2 axis + 0 (outward normal +axis) or 1 (-axis)
    Vec3 normal = Vec3::Zero();
    double offset = 0;  // mm: how much deeper it came in than it could have moved (not pressed)
  };
  std::vector<Sample> samples;
  long pass = 0;
  // The lightest free node of a member that has come within kSkinApproach of the box (or
  // sphere): the skin's stiffness on it bounds the step (derivations §16, "Stable step").
  double lightest_near = std::numeric_limits<double>::infinity();
  // The segments near it (a Verlet list: Verlet, Phys. Rev. 159 (1967) 98): those within the
  // approach margin `near_margin` plus `near_slack` of its box when the list was made. Until
  // the box and the segments have together moved `near_slack`, or the approach margin has
  // outgrown `near_margin`, no other segment can reach the margin, and the broad phase looks
  // at these alone (the car's bodies tested every segment of the car every step).
  std::vector<std::size_t> near;
  double near_slack = -1, near_margin = 0;  // mm; a negative slack: make the list again
  BodySkinRecord record;
};

// How near a member must come to a skin's box for its nodes to count in the step: the step is
// shortened a whole margin before they can touch (10 mm is 300 steps of 30 us at 1 m/s), and
// never less than four steps of their approach (Simulation::skin_margin).
constexpr double kSkinApproach = 10.0;  // mm

// The eight corners of a box (its centre, axes as columns, half sizes along them).
std::vector<Vec3> box_corners(const Vec3& centre, const Mat3& axes, const Vec3& half);

// A straight piece of a beam or SuperBeam between two nodes, for node-to-beam contact: its
// section's radius (farthest outline point) and the member it belongs to (one contact each).
struct ContactSegment {
  std::size_t a = 0, b = 0;
  double radius = 0;
  std::size_t member = 0;
  // The section's outline hull (local y, z) and its axes in nodes a's and b's frames: how far
  // the section reaches along a direction (reach), which the radius only bounds.
  std::vector<std::array<double, 2>> hull;
  std::array<Mat3, 2> frame{Mat3::Identity(), Mat3::Identity()};
  int element = 0;  // the element's id (messages)
  // The section's axes (y, z, global) midway between its ends, triads Ra and Rb: the mean of
  // the two end sections' (nearly equal; either alone bent a symmetric member asymmetrically).
  std::array<Vec3, 2> section_axes(const Mat3& Ra, const Mat3& Rb) const {
    return {0.5 * (Ra * frame[0].col(1) + Rb * frame[1].col(1)),
            0.5 * (Ra * frame[0].col(2) + Rb * frame[1].col(2))};
  }
  // The section's reach from the centre line towards each of the directions `columns` (global,
  // one per column), its axes being `axes` (section_axes): the support function of its outline
  // hull in its plane (a component along the member reaches nothing: its ends are flat).
  // With `lever`, also where it presses, per direction: the hull's point that reaches
  // farthest (from the centre line, global), the force's point that pays for the reach's change
  // as the section turns (at the centre line a cube turning on a square bar made 24 J); points
  // within a hundredth of the section's radius of the farthest share it equally (a flat side
  // presses at its middle, not at one corner).
  // With `along`, also the directions' components along the section's axes, from which
  // `presses` gives a direction's pressing point later (only for the directions that press).
  template <int N>
  Eigen::Matrix<double, N, 1> reach(
      const std::array<Vec3, 2>& axes, const Eigen::Matrix<double, 3, N>& columns,
      std::array<Vec3, N>* lever = nullptr,
      std::array<Eigen::Matrix<double, N, 1>, 2>* along = nullptr) const {
    const Eigen::Matrix<double, N, 1> along_y = columns.transpose() * axes[0];
    const Eigen::Matrix<double, N, 1> along_z = columns.transpose() * axes[1];
    Eigen::Matrix<double, N, 1> most = Eigen::Matrix<double, N, 1>::Zero();
    for (const auto& [y, z] : hull) most = most.cwiseMax(y * along_y + z * along_z);
    if (lever)
      for (int k = 0; k < N; ++k)
        (*lever)[std::size_t(k)] = presses(axes, along_y(k), along_z(k), most(k));
    if (along) *along = {along_y, along_z};
    return most;
  }
  // Where the section presses towards a direction with components (along_y, along_z) in its
  // axes, which it reaches `most` far (reach).
  Vec3 presses(const std::array<Vec3, 2>& axes, double along_y, double along_z, double most) const {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    if (most > 0)
      for (const auto& [y, z] : hull)
        if (y * along_y + z * along_z >= most - 0.01 * radius) {
          sum += y * axes[0] + z * axes[1];
          ++count;
        }
    return count > 0 ? Vec3(sum / count) : Vec3::Zero();
  }
};

// A segment's bounding box and the sum of its two nodes' speeds, this step.
struct SegmentReach {
  Vec3 lo, hi;
  double speed = 0;
};

// A point of a member inside a body: how deep, where (segment, fraction along it) and the
// direction out of the body.
struct SamplePoint {
  double depth = 0;
  std::size_t segment = 0;
  double t = 0;
  Vec3 normal = Vec3::Zero();
  double weight = 0;  // its share of the member's force: depth times the length it stands for
  Vec3 lever = Vec3::Zero();  // from the centre line to the section's point that presses
};

}  // namespace macrocrash::solver
