// Superfolding Elements (SFE): the folding energy of a corner or wall junction as a function of
// the fold half-length H and rolling radius b, in the two kinematically admissible modes of our
// derived element (docs/derivations.md §2), and the decomposition of a wall graph into them.
#pragma once

#include <limits>
#include <vector>

#include "macrocrash/section/geometry.hpp"

namespace macrocrash::section {

// The energy of a mechanism that cannot form (a flat sector that would have to roll).
inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class FoldMode { asymmetric_inextensional, symmetric_extensional };
const char* fold_mode_name(FoldMode m);

// Energy coefficients of one corner pair per unit flow stress (docs/derivations.md §2):
//   asymmetric: E = a1 (N0/4) H b + a3 M0 H^2 / b        (toroidal + travelling hinges)
//   symmetric:  E = a4 (N0/4) H^2                        (corner-line extension)
// with the stationary hinge lines (2 pi M0 per unit wall length) counted per wall.
struct AngleCoefficients {
  double a1 = 0, a3 = 0, a4 = 0;
};
// half_angle = phi0, half the central angle between the two arms, in (0, pi/2].
AngleCoefficients angle_coefficients(double half_angle);

// Two angularly adjacent walls meeting at a node: a corner (node of two walls) or one of the
// sectors of a T- or cross-junction.
struct CornerPair {
  int node = -1;
  int wall_i = -1, wall_j = -1;
  double central_angle = 0;  // rad, angle between the arms on the side the pair spans
  // Orientation of the wedge-relative outward normal of each arm against the wall's own normal:
  // a wall folding by +w along its own normal moves by sign * w along the wedge normal.
  int sign_i = 1, sign_j = 1;
  double M0 = 0;  // mean fully plastic moment per unit length per unit sigma0 (t^2/4 per ply)
  double N0 = 0;  // mean membrane force per unit length per unit sigma0 (t per ply)
  double thickness = 0;  // mean ply thickness
  // An arm ending in a free edge can slide along itself, so the sector neither stretches nor
  // rolls material round the corner (docs/derivations.md §2.6): it costs only hinge lines.
  bool free_arm = false;
  AngleCoefficients coefficients;
};

// docs/derivations.md §2.5: with every wall folding in or out as one lobe (sign +-1), a sector
// folds symmetrically (extensionally) when both its walls move the same way against its wedge.
inline bool folds_symmetric(const CornerPair& p, const std::vector<int>& wall_sign) {
  return wall_sign[p.wall_i] * p.sign_i == wall_sign[p.wall_j] * p.sign_j;
}

// One Superfolding Element per node with two or more walls; its sectors are CornerPairs.
struct FoldingElement {
  int node = -1;
  std::vector<int> pairs;           // indices into FoldingDecomposition::pairs
  std::vector<int> walls;           // incident walls, in angular order
  std::vector<double> arm_lengths;  // part of each incident wall the element folds, mm
};

struct FoldingDecomposition {
  std::vector<FoldingElement> elements;
  std::vector<CornerPair> pairs;
};

FoldingDecomposition decompose(const WallGraph& graph);

}  // namespace macrocrash::section
