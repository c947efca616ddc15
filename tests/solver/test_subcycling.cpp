// Multi-rate stepping (control.subcycling, docs/derivations.md §6 "Multi-rate stepping"):
// elements whose own stable step allows it are updated every 2^k steps and act through the
// impulse of their whole interval. Checked against closed-form mechanics and against the same
// model stepped with every element every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"

namespace macrocrash {
namespace {

using solver::Simulation;

// A 10 x 10 mm steel cantilever, 1000 mm long, meshed as a 10 mm root element and 19 of
// 52.1 mm: the short element sets the step about five times below what the others need, so
// with subcycling most are updated every fourth step (its neighbour, which shares its node,
// every step). Released from the static deflection shape of a tip load, it vibrates mostly
// in its first mode.
struct SubcycledVibration {
  double period = 0, worst_balance = 0, worst_first_half = 0, worst_second_half = 0;
  long updates = 0, updates_every_step = 0;
  std::vector<long> levels;
};

SubcycledVibration vibrate_cantilever(const std::string& subcycling) {
  std::string text =
      "materials:\n  steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 2500 MPa}\n"
      "sections:\n  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, "
      "material: steel}\n"
      "nodes: {1: [0, 0, 0], 3: [10, 0, 0], 2: [1000, 0, 0]}\n"
      "members:\n"
      "  - {nodes: [1, 3], type: beam, section: bar, elements: 1, plastic: false}\n"
      "  - {nodes: [3, 2], type: beam, section: bar, elements: 19, plastic: false}\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "initial_velocity:\n";
  // The second member's internal nodes get ids 4..21 from its start; node 2 is the tip.
  const double L = 1000;
  auto shape = [&](double x) { return 0.01 * x * x * (3 * L - x) / (2 * L * L * L); };
  text += "  - {nodes: [3], velocity: [0, " + std::to_string(shape(10)) + ", 0]}\n";
  for (int k = 1; k <= 19; ++k) {
    const double x = 10 + (L - 10) * k / 19;
    const int id = k == 19 ? 2 : 3 + k;
    text += "  - {nodes: [" + std::to_string(id) + "], velocity: [0, " + std::to_string(shape(x)) +
            ", 0]}\n";
  }
  text += "control: {end_time: 400" + subcycling + "}\n";
  const auto m = testing::model_from(text, "subcycled_vibration");
  Simulation sim(m);
  const std::size_t tip = std::size_t(sim.node_index(2));
  std::vector<double> crossings;  // downward zero crossings of the tip deflection
  double previous = 0;
  SubcycledVibration r;
  while (sim.time() < 400) {
    sim.compute();
    const double u = sim.displacement(tip).y();
    if (previous > 0 && u <= 0) crossings.push_back(sim.time());
    previous = u;
    if (sim.steps() % 100 == 0) {
      const double error = sim.energies().balance_error;
      r.worst_balance = std::max(r.worst_balance, error);
      (sim.time() < 200 ? r.worst_first_half : r.worst_second_half) =
          std::max(sim.time() < 200 ? r.worst_first_half : r.worst_second_half, error);
    }

    sim.advance();
  }
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() >= 2)
    r.period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const Simulation::SubcyclingRecord sc = sim.subcycling();
  r.updates = sc.updates;
  r.updates_every_step = sc.updates_every_step;
  r.levels = sc.elements_at_level;
  return r;
}

TEST(Subcycling, CantileverKeepsItsEulerBernoulliPeriodWithMostUpdatesSkipped) {
  const SubcycledVibration every = vibrate_cantilever("");
  const SubcycledVibration sub = vibrate_cantilever(", subcycling: true");
  // Euler-Bernoulli: omega_1 = (beta L)^2 sqrt(EI / (rho A L^4)).
  const double EI = 210.0 * 1e4 / 12, rho_A = 7.85e-6 * 100, L = 1000;
  const double beta_L = 1.875104068711961;
  const double expected =
      2 * std::numbers::pi / (beta_L * beta_L * std::sqrt(EI / (rho_A * L * L * L * L)));
  std::printf(
      "measured: period %.4f ms (every step) and %.4f ms (subcycled) vs %.4f ms; "
      "balance %.2e / %.2e; updates %ld of %ld; levels",
      every.period, sub.period, expected, every.worst_balance, sub.worst_balance, sub.updates,
      sub.updates_every_step);
  for (long n : sub.levels) std::printf(" %ld", n);
  std::printf("\n");
  EXPECT_NEAR(sub.period / expected, 1.0, 0.02);
  EXPECT_NEAR(sub.period / every.period, 1.0, 0.002);
  EXPECT_LT(every.worst_balance, 1e-9);
  // The ledger's kinetic energy is the central-difference form 1/2 m v- . v+, which the
  // impulses of the slower elements bias by a share of the strain energy (derivations §6): the
  // error follows the vibration, up and down, and does not grow.
  EXPECT_LT(sub.worst_balance, 0.01);
  EXPECT_LT(sub.worst_second_half, 1.2 * sub.worst_first_half);
  // The root element and its neighbour, which shares its node, every step; the others every
  // second or fourth step, as their own stable steps allow.
  ASSERT_EQ(sub.levels.size(), 4u);
  EXPECT_EQ(sub.levels[0], 2);
  EXPECT_GE(sub.levels[2], 15);
  EXPECT_EQ(sub.levels[0] + sub.levels[1] + sub.levels[2] + sub.levels[3], 20);
  const double expected_share =
      (sub.levels[0] + sub.levels[1] / 2.0 + sub.levels[2] / 4.0 + sub.levels[3] / 8.0) / 20;
  EXPECT_NEAR(double(sub.updates) / double(sub.updates_every_step), expected_share, 0.002);
  EXPECT_EQ(every.updates_every_step, 0);  // off by default
}

// A 10 x 10 mm elastic steel bar along x, 19 elements of 52.1 mm from its root (most at level 2,
// the first among them: what holds the root sees its impulses) and a 10 mm element at the tip
// that sets the step, the tip pulled or pushed along the bar by 1 kN ramped over 2 ms and
// settled by mass damping. `root` is what holds node 1: its fixed dofs, and the walls.
std::string axial_bar(const std::string& root, const std::string& subcycling) {
  return "materials:\n  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 2500 MPa}\n"
         "sections:\n  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, "
         "material: steel}\n"
         "nodes: {1: [0, 0, 0], 3: [990, 0, 0], 2: [1000, 0, 0]}\n"
         "members:\n"
         "  - {nodes: [1, 3], type: beam, section: bar, elements: 19, plastic: false}\n"
         "  - {nodes: [3, 2], type: beam, section: bar, elements: 1, plastic: false}\n" +
         root +
         "loads: [{node: 2, force: [-1, 0, 0], curve: [[0, 0], [2, 1], [100, 1]]}]\n"
         "control: {end_time: 30, damping: 0.5" +
         subcycling + "}\n";
}

// What the outputs report under multi-rate stepping (docs/derivations.md §6, "What the
// outputs report"): a subcycled element's force reaches a support as one impulse per interval,
// so the reaction the kick sees is 0 on most steps and 2^k times the force on the step the
// impulse comes; the reaction and the wall force reported are the force over the interval.
// Settled, both carry the whole 1 kN load, on every step.
TEST(Subcycling, ASupportAndAWallReportTheSettledLoadOnEveryStep) {
  for (const bool on_wall : {false, true}) {
    SCOPED_TRACE(on_wall ? "wall" : "fixed");
    const std::string root = on_wall
                                 ? "fixed: [{nodes: [1], dofs: [y, z, rx, ry, rz]}]\n"
                                   "walls: [{name: stop, point: [0, 0, 0], normal: [1, 0, 0]}]\n"
                                 : "fixed: [{nodes: [1], dofs: all}]\n";
    Simulation sim(testing::model_from(axial_bar(root, ", subcycling: true"), "settled_bar"));
    ASSERT_GE(sim.subcycling().elements_at_level[2], 15);
    const std::size_t root_node = std::size_t(sim.node_index(1));
    double lowest = 1e9, highest = -1e9;
    while (sim.time() < 30) {
      sim.compute();
      if (sim.time() > 29.9) {  // the last ~60 steps: several intervals of every level
        const double force = on_wall ? sim.walls()[0].force : sim.reaction(root_node).x();
        lowest = std::min(lowest, force);
        highest = std::max(highest, force);
      }
      sim.advance();
    }
    std::printf("measured (%s): %.6f to %.6f kN\n", on_wall ? "wall" : "reaction", lowest, highest);
    EXPECT_NEAR(lowest, 1.0, 0.01);  // before: 0 on most steps and 4 kN on the others
    EXPECT_NEAR(highest, 1.0, 0.01);
  }
}

// Pushing a SuperBeam at 5 m/s through a prescribed node: the support's reaction gives the
// work as one impulse per interval, booked at its start, while the element's internal energy
// comes at its updates. The ledger closes at the steps at which every element has just been
// updated, and the run reported there keeps its balance (before: 19 % at 0.02 ms), with the
// energy of the run stepped every step.
TEST(Subcycling, APrescribedPushKeepsTheBalanceItPaysForThroughItsImpulses) {
  auto run = [](const std::string& subcycling, double& worst) {
    const std::string text =
        "materials:\n  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}\n"
        "sections:\n  tube: {shape: rectangle, width: 54 mm, height: 54 mm, thickness: 1.4 mm, "
        "material: steel}\n"
        "nodes: {1: [0, 0, 0], 2: [0, 0, 500], 3: [0, 0, 520]}\n"
        "members:\n"
        "  - {id: 1, type: superbeam, nodes: [1, 2], section: tube, orientation: [1, 0, 0], "
        "elements: 5, trigger: start}\n"
        "elements:\n"
        "  - {id: 2, type: beam, nodes: [2, 3], section: tube, orientation: [1, 0, 0]}\n"
        "fixed:\n  - {nodes: [3], dofs: all}\n  - {nodes: all, dofs: [x, y, rx, ry, rz]}\n"
        "prescribed: [{nodes: [1], velocity: [~, ~, 5 m/s]}]\n"
        "control: {end_time: 10 ms" +
        subcycling + "}\n";
    Simulation sim(testing::model_from(text, "prescribed_push"));
    worst = 0;
    while (sim.time() < 10) {
      sim.compute();
      worst = std::max(worst, sim.energies().balance_error);
      sim.advance();
    }
    return sim.energies();
  };
  double worst_every = 0, worst_sub = 0;
  const solver::Energies every = run("", worst_every);
  const solver::Energies sub = run(", subcycling: true", worst_sub);
  std::printf(
      "measured: internal %.2f J (every step) and %.2f J (subcycled); worst balance %.2e "
      "and %.2e, at the end %.2e\n",
      every.internal, sub.internal, worst_every, worst_sub, sub.balance_error);
  EXPECT_LT(worst_every, 1e-9);
  EXPECT_LT(worst_sub, 0.01);
  EXPECT_LT(sub.balance_error, 1e-3);
  // The push's work: 5 mm/ms over 10 ms against the tube's ~19 kN mean folding force.
  EXPECT_NEAR(sub.internal / every.internal, 1.0, 0.003);
  EXPECT_NEAR(sub.external_work, sub.internal + sub.kinetic, 1e-3 * sub.external_work);
}

}  // namespace
}  // namespace macrocrash
