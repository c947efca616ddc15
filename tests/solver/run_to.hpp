// Test helpers on a Simulation: step it to a time, keeping the worst energy balance error on the
// way; find its SuperBeam group.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "macrocrash/elements/superbeam.hpp"
#include "macrocrash/solver/simulation.hpp"

namespace macrocrash::testing {

// Steps to `end` ms, leaving the state computed at the last time; returns the worst balance error.
inline double run_to(solver::Simulation& sim, double end) {
  double worst = 0;
  while (sim.time() < end) {
    sim.compute();
    worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
  }
  sim.compute();
  return std::max(worst, sim.energies().balance_error);
}

// The model's SuperBeam group (a model without SuperBeams is a broken test).
inline const elements::SuperBeamGroup& superbeams(const solver::Simulation& sim) {
  for (const auto& g : sim.groups())
    if (auto* s = dynamic_cast<const elements::SuperBeamGroup*>(g.get())) return *s;
  throw std::runtime_error("no superbeams");
}

}  // namespace macrocrash::testing
