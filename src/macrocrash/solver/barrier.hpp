// Crushable (honeycomb) barrier (issue 11 §3, docs/derivations.md §15): a block of crushable
// cells behind a finite face, optionally with a bumper layer in front. The face is a grid of
// cells; each footprint pressing a cell has its own column there (bumper and block in series,
// with their permanent crush) over the fraction of the cell it covers, so an offset impact loads
// only the cells it covers, neighbours along a member share the cells on their common edge and
// unloading is elastic. A node's footprint is the shadow of its sections on the face (or a
// rectangle given in the model file), turning with the node; the column stresses times the
// covered areas push the node at its footprint's leading point. The columns' energy (stored and
// dissipated) enters the run's energy balance.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "macrocrash/model/model.hpp"
#include "macrocrash/solver/node_store.hpp"

namespace macrocrash::solver {

// A convex polygon in face coordinates (across, up), counter-clockwise, mm.
using FacePolygon = std::vector<std::array<double, 2>>;

// Convex hull of points in the plane (Andrew's monotone chain), counter-clockwise; empty when the
// points enclose no area.
FacePolygon convex_hull(std::vector<std::array<double, 2>> points);
double polygon_area(const FacePolygon& p);

// One layer's law in the units of the solver (GPa, mm): stress against its compression e is
// elastic, s = (e - set) / compliance, below the yield; the yield is the plateau until the
// permanent crush reaches densified_set, then rises by 1 / hardening_compliance per mm of
// further permanent crush (docs/derivations.md §15.1).
struct CrushLayer {
  double compliance = 0;            // depth / modulus, mm per GPa
  double plateau = 0;               // GPa
  double densified_set = 0;         // permanent crush at the densification strain, mm
  double hardening_compliance = 0;  // depth (1/E_D - 1/E), mm per GPa (0: solid once densified)

  static CrushLayer of(const model::BarrierLayer& l);
  double yield(double set) const;
  // Plastic work per unit area of the permanent crush going from `from` to `to` (>= from),
  // GPa * mm.
  double plastic_work(double from, double to) const;
};

// The stress of a column of layers in series (front first) compressed by `compression` mm, with
// the layers' permanent crush `sets` updated: the layer of lowest yield crushes first (the front
// one of two equal), the others stay elastic at the same stress (§15.2). No tension: a column
// compressed less than its permanent crush carries nothing.
double crush_column(const CrushLayer* layers, int count, double* sets, double compression);

struct BarrierRecord {
  std::string name;
  double force = 0;  // normal force this step, kN (positive: pressing on the barrier)
  double peak = 0, impulse = 0, first_contact = -1, last_contact = -1;
  double energy = 0;     // stored and dissipated by the cells, J (= kN mm)
  double max_crush = 0;  // deepest compression of a loaded cell, mm
  double unpaid = 0;     // crushing by sliding footprints that their motion could not pay, J
};

// What a node meets the barrier with, in global axes relative to the node at t = 0: solids
// (point sets whose shadows on the face are convex polygons: an element end's section outline
// at the node and at the element's middle, a body's contact box), the points whose depth is the
// node's (an element end's outline at the node, a box's corners), spheres (a body's contact
// sphere: centre and radius) and rectangles given in face coordinates. Solids, points and
// spheres turn with the node; the rectangles do not (the model gives them on the face).
struct FootprintSource {
  std::vector<std::vector<Vec3>> solids;
  std::vector<Vec3> reach_points;
  std::vector<std::pair<Vec3, double>> spheres;
  std::vector<FacePolygon> rectangles;
  bool empty() const { return solids.empty() && spheres.empty() && rectangles.empty(); }
};

class CrushableBarrier {
 public:
  explicit CrushableBarrier(const model::Barrier& spec);

  // A node that may strike the barrier with what its footprint is made of.
  void add_node(std::size_t node, const FootprintSource& source, const NodeStore& nodes);
  // Whether node's footprint (a node added) at x presses the face as apply() would (behind its
  // face, the bumper's where it has one, and not yet past the block's back), and over how much of
  // the face (mm^2) and how deep: a node beside the block whose shadow overlaps its edge is
  // pressed there.
  std::tuple<bool, double, double> footprint_on_face(std::size_t node, const Vec3& x) const;
  // The barrier's forces at the current positions added to nodes.f, the cells updated, and the
  // record's force, impulse (over dta) and energy. contact_mass bounds the ploughing force.
  void apply(NodeStore& nodes, const std::vector<double>& contact_mass, double time, double dta);

  // The largest contact stiffness any node can meet, kN/mm: the stiffest column's elastic
  // stiffness over the node's footprint (clipped to the face), for the stable step; and the
  // farthest its footprint's points stand from the node (mm), the lever of that stiffness on
  // the node's rotation.
  double stiffness(std::size_t candidate) const;
  double lever(std::size_t candidate) const { return nodes_[candidate].radius; }
  // Whether a footprint has grown, by turning, beyond the slack of the step chosen on the
  // areas of the last mark_areas() (docs/derivations.md §15.4).
  bool footprints_grew() const { return grew_; }
  void mark_areas();
  std::size_t candidates() const { return nodes_.size(); }
  std::size_t candidate_node(std::size_t k) const { return nodes_[k].node; }
  // Face coordinates and depth behind the face of a point (positive: inside the barrier).
  std::array<double, 3> face_coordinates(const Vec3& x) const;
  const model::Barrier& spec() const { return spec_; }
  const BarrierRecord& record() const { return record_; }

 private:
  struct Candidate {
    std::size_t node;
    // What the footprint is made of, in the node's frame (FootprintSource).
    std::vector<std::vector<Vec3>> solids;
    std::vector<Vec3> reach_points;
    std::vector<std::pair<Vec3, double>> spheres;
    std::vector<FacePolygon> rectangles;
    double radius = 0;  // farthest point of the solids and spheres from the node, mm
    // The footprint at the node's rotation `turned` (polygons in face coordinates relative to
    // the node), refreshed when the node has turned by more than kFootprintTurn since.
    Mat3 turned = Mat3::Identity();
    std::vector<FacePolygon> footprint;
    double area = 0;  // sum of the footprint's polygons, mm^2
    // area at the last mark_areas() (none before the candidate is added)
    double marked_area = std::numeric_limits<double>::infinity();
    double reach = 0;  // how far its leading point stands out from the node towards the face
    Vec3 lead = Vec3::Zero();  // its leading point(s) (their centroid) from the node, global
    double lead_weight = 0;    // the leading points' weight at t = 0 (follow_rotation)
    double last_depth = 0;     // depth of its face behind the barrier face at the last step
    // The ploughing force and moment (global) the node took at the last step, and where it was
    // then, for their work over the step since.
    Vec3 plough_force = Vec3::Zero(), plough_moment = Vec3::Zero(), x_last = Vec3::Zero();
    Mat3 R_last = Mat3::Identity();
  };
  // The pressed area (fraction of the cell) and its stored elastic energy (per cell area) that
  // the columns of the cell of by_cell_[begin] give up this step to the others there.
  void hand_over(std::size_t begin, double& area, double& energy) const;
  // Refreshes the reach and leading point of a candidate at its node's rotation R, and its
  // footprint polygons once the node has turned far enough from where they were taken while it
  // presses (`behind`: its node's depth behind the pressed face, the bumper's where it has one).
  void follow_rotation(Candidate& c, const Mat3& R, double behind);
  // A footprint polygon moved by (a, b) on the face into `shifted`, and the cells it can
  // cover: {i0, i1, j0, j1}; with `box`, its bounding box.
  using Box = std::array<double, 4>;  // a0, a1, b0, b1
  std::array<int, 4> shift_footprint(const FacePolygon& poly, double a, double b,
                                     FacePolygon& shifted, Box* box = nullptr) const;
  // The corner of cell (i, j) with the least face coordinates (a, b).
  std::array<double, 2> cell_corner(int i, int j) const {
    return {-0.5 * spec_.block.width + i * du_, -0.5 * spec_.block.height + j * dv_};
  }
  // Cell range [lo, hi] along one face axis that overlaps [a, b].
  std::array<int, 2> cell_range(double a, double b, int axis) const;
  // The fraction of cell (i, j) that a polygon (face coordinates) covers.
  double covered_fraction(const FacePolygon& p, int i, int j) const;
  // The area (mm^2) that polygon a and the convex polygon b both cover; the intersection is
  // left in clip_poly_.
  double intersection_area(const FacePolygon& a, const FacePolygon& b) const;

  model::Barrier spec_;
  Vec3 across_;
  std::array<CrushLayer, 2> layers_;  // bumper (if any), block
  double lead_smoothing_ = 0.05;      // mm: the scale of the leading point's soft maximum
  int nu_ = 0, nv_ = 0;
  double du_ = 0, dv_ = 0, cell_area_ = 0;
  std::vector<Candidate> nodes_;
  // Per cell: whether the bumper lies in front, and its columns: one per footprint that has
  // pressed it (footprints side by side share a cell's area, each over its own fraction), with
  // its permanent crushes (bumper, block), stress, the fraction of the cell crushed to those
  // sets and the fraction pressed at the last step.
  struct Column {
    int candidate = -1;
    std::array<double, 2> sets{0.0, 0.0};
    double stress = 0, crushed = 0, pressed = 0;
    long step = -1;  // the last step it was pressed
  };
  std::vector<char> bumpered_;
  std::vector<std::vector<Column>> columns_;
  // Scratch of apply(): each footprint's cover of each cell, grouped by cell.
  struct Contribution {
    std::size_t cell, candidate;
    double fraction, compression;
    double share = 0;  // the fraction of the cell it presses, the deeper ones served first
  };
  std::vector<Contribution> contributions_, by_cell_;
  std::vector<long> stamp_;
  std::vector<int> covered_, covering_;
  std::vector<double> node_force_, swept_, depth_;  // per candidate
  FacePolygon shifted_;
  std::vector<std::vector<FacePolygon>> step_polygons_;  // per candidate, on the face this step
  std::vector<std::vector<Box>> step_boxes_;             // their bounding boxes
  std::vector<Box> step_box_;                            // all of a candidate's
  // What two candidates both cover on the face this step, by the pair: each polygon pair's
  // intersection, its area (mm^2) and bounding box, and its fraction of cell (i, j).
  struct Overlap {
    double area;
    std::array<double, 2> lo, hi;
    double in_cell(int i, int j, const CrushableBarrier& b) const;
  };
  const std::vector<Overlap>& footprints_overlap(std::size_t r, std::size_t o);
  std::unordered_map<std::uint64_t, std::vector<Overlap>> pair_overlap_;
  mutable FacePolygon clip_poly_, clip_next_;  // covered_fraction's scratch
  std::vector<std::array<double, 2>> hull_points_;
  long step_ = 0;
  bool grew_ = false;
  BarrierRecord record_;
};

}  // namespace macrocrash::solver
