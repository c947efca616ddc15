// What the Iterator's files share (simulation.cpp, assembly.cpp, constraints.cpp, contact.cpp):
// the chunk sizes of the parallel loops, the contact penalty, and input errors at a source.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/model/model.hpp"

namespace macrocrash::solver::detail {

constexpr std::size_t kNodeChunk = 1024;
constexpr std::size_t kElementChunk = 256;
// Penalty stiffness of node-wall contact as a fraction of m/dt^2: omega*dt = 0.5, well inside
// the central-difference limit of 2 even on top of the element frequencies.
constexpr double kPenaltyFactor = 0.25;

inline InputError error_at(const model::Source& s, const std::string& message) {
  return InputError{s.file, s.line, s.column, s.key, message};
}

inline std::size_t chunks(std::size_t n, std::size_t size) {
  return (n + size - 1) / size;
}

// The least positive principal inertia (0 if none): a body free to turn about some axes only
// is turned about those by a contact's moments.
inline double least_positive(const Eigen::Vector3d& J) {
  double least = 0;
  for (int d = 0; d < 3; ++d)
    if (J[d] > 0 && (least == 0 || J[d] < least)) least = J[d];
  return least;
}

}  // namespace macrocrash::solver::detail
