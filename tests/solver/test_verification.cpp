// Verification of the explicit solver against closed-form mechanics (issue "Explicit solver"
// §5). Each test runs a model through the real reader and Simulation and asserts the result
// and the energy balance (< 0.5 %).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "macrocrash/core/rotation.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"

namespace macrocrash {
namespace {

using solver::Simulation;
using solver::Vec3;
using rotation_about_fn = Eigen::Matrix3d (*)(const Vec3&);
const rotation_about_fn rotation_about = &rotation::exp_map;
constexpr double pi = std::numbers::pi;

// Steel bar 10 x 10 mm, 1000 mm long: EI = 210 * 10^4/12 kN*mm^2.
constexpr double E = 210, b = 10, L = 1000;
constexpr double I = b * b * b * b / 12, EI = E * I;

std::string cantilever(const std::string& extra, int elements = 20,
                       const std::string& yield = "2500 MPa", const std::string& beam_keys = "") {
  return "materials:\n  steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: " + yield +
         "}\nsections:\n  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, "
         "material: steel}\nnodes: {1: [0, 0, 0], 2: [1000, 0, 0]}\nmembers:\n  - {nodes: [1, "
         "2], type: beam, section: bar, elements: " +
         std::to_string(elements) + beam_keys + "}\nfixed: [{nodes: [1], dofs: all}]\n" + extra;
}

// Runs to the end time; returns the largest energy balance error seen.
double run_to_end(Simulation& sim, double end_time) {
  double worst = 0;
  while (sim.time() < end_time - 0.5 * sim.dt()) {
    sim.compute();
    if (sim.steps() % 100 == 0) worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
  }
  sim.compute();
  return std::max(worst, sim.energies().balance_error);
}

TEST(Verification, HeavyMassDampingCreepsAndStopsWithoutFlippingTheVelocity) {
  // 1 kg on a 1 kN/mm spring (omega = 1 /ms) at 1 m/s, mass-proportional damping c = 10 /ms:
  // overdamped (c / 2 omega = 5), x(t) = v0 / s (e^(r1 t) - e^(r2 t)), r = -c/2 +- s/2,
  // s = sqrt(c^2 - 4 omega^2): it creeps forward to x_max = 0.0964 mm at 0.468 ms and back
  // to rest without crossing zero, the damper taking the whole 0.5 J. The spring's step
  // (1.8 ms) made c dt = 18: the semi-implicit damping factor (1 - c dt/2) / (1 + c dt/2) was
  // negative, and the mass jumped back and forth with its velocity's sign flipped every step.
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements:\n"
      "  - {id: 1, type: spring, nodes: [1, 2], stiffness: 1 kN/mm}\n"
      "  - {id: 2, type: mass, node: 2, mass: 1 kg}\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: [2], dofs: [y, z]}]\n"
      "initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]\n"
      "control: {end_time: 40 ms, damping: 10}\n",
      "heavy_damping");
  Simulation sim(m);
  const std::size_t tip = std::size_t(sim.node_index(2));
  const double c = 10, w = 1, root = std::sqrt(c * c - 4 * w * w);
  const double r1 = -c / 2 + root / 2, r2 = -c / 2 - root / 2;
  const double t_max = std::log(r2 / r1) / (r1 - r2);
  const double x_max = (std::exp(r1 * t_max) - std::exp(r2 * t_max)) / root;  // mm (v0 = 1)
  double largest = 0, lowest = 0;
  while (sim.time() < 40) {
    sim.step();
    largest = std::max(largest, sim.displacement(tip).x());
    lowest = std::min(lowest, sim.displacement(tip).x());
  }
  sim.compute();
  std::printf("measured: largest %.5f mm (hand %.5f), lowest %.2e mm, damping %.5f J\n", largest,
              x_max, lowest, sim.energies().damping);
  // The step is now 1 / c = 0.1 ms, a fifth of the creep's rise: the trapezoidal damping is
  // 10 % short of the peak there (the step's bound keeps the sign, not the accuracy).
  EXPECT_NEAR(largest / x_max, 1.0, 0.12);
  EXPECT_GE(lowest, -1e-6 * x_max);
  EXPECT_NEAR(sim.energies().damping, 0.5, 0.005);
}

TEST(Verification, CantileverTipForceMatchesPL3Over3EI) {
  const double P = 0.01;  // kN: deflection L/50, geometric stiffening below 0.05 %
  const auto m =
      testing::model_from(cantilever("loads: [{node: 2, force: [0, -0.01, 0], ramp: 100}]\n"
                                     "control: {end_time: 800, damping: 0.05}\n"),
                          "tip_force");
  Simulation sim(m);
  const double worst = run_to_end(sim, 800);
  const double expected = P * L * L * L / (3 * EI);
  const double tip = -sim.displacement(std::size_t(sim.node_index(2))).y();
  std::printf("measured: tip %.5f mm vs PL^3/3EI %.5f mm, balance %.2e\n", tip, expected, worst);
  EXPECT_NEAR(tip / expected, 1.0, 0.01) << "tip " << tip << " mm, expected " << expected;
  EXPECT_LT(worst, 0.005);
  // The support carries the load: reaction equals the applied force.
  EXPECT_NEAR(sim.reaction(std::size_t(sim.node_index(1))).y(), P, 1e-4);
}

// The classic large-rotation benchmark: an end moment M = 2 pi EI / L rolls the cantilever into
// a full circle (radius EI/M = L / 2 pi), so the tip comes back to the root; half the moment
// gives a half circle with the tip at (0, 2L/pi).
void roll_up(double fraction, const Vec3& expected_tip) {
  const double M = fraction * 2 * pi * EI / L;
  const auto m = testing::model_from(
      cantilever("loads: [{node: 2, moment: [0, 0, " + std::to_string(M) +
                     "], ramp: 300}]\ncontrol: {end_time: 1000, damping: 0.06}\n",
                 20, "2500 MPa", ", plastic: false"),
      "roll_up");
  Simulation sim(m);
  const double worst = run_to_end(sim, 1000);
  const std::size_t tip = std::size_t(sim.node_index(2));
  const Vec3 x = sim.nodes().x[tip];
  std::printf("measured: roll-up %.2f: tip %.4f mm from target, balance %.2e\n", fraction,
              (x - expected_tip).norm(), worst);
  EXPECT_LT((x - expected_tip).norm(), 0.01 * L) << x.transpose();
  EXPECT_LT(worst, 0.005);
}

TEST(Verification, EndMomentRollsCantileverIntoFullCircle) {
  roll_up(1.0, Vec3(0, 0, 0));
}
TEST(Verification, HalfTheMomentGivesHalfCircle) {
  roll_up(0.5, Vec3(0, 2 * L / pi, 0));
}

TEST(Verification, CantileverFirstPeriodMatchesEulerBernoulli) {
  // Initial velocity in the shape of the static deflection, x^2 (3L - x): mostly mode 1.
  const int n = 20;
  std::string iv = "initial_velocity:\n";
  // Member internal nodes get ids 3..21 from x = L/20 to 19L/20; node 2 is the tip.
  for (int k = 1; k <= n; ++k) {
    const double x = L * k / n;
    const double v = 0.01 * x * x * (3 * L - x) / (2 * L * L * L);
    const int id = k == n ? 2 : 2 + k;
    iv +=
        "  - {nodes: [" + std::to_string(id) + "], velocity: [0, " + std::to_string(v) + ", 0]}\n";
  }
  const auto m = testing::model_from(
      cantilever(iv + "control: {end_time: 600}\n", n, "2500 MPa", ", plastic: false"),
      "vibration");
  Simulation sim(m);
  const std::size_t tip = std::size_t(sim.node_index(2));
  std::vector<double> crossings;  // downward zero crossings of the tip deflection
  double previous = 0;
  double worst = 0;
  while (sim.time() < 600) {
    sim.compute();
    const double u = sim.displacement(tip).y();
    if (previous > 0 && u <= 0) crossings.push_back(sim.time());
    previous = u;
    if (sim.steps() % 100 == 0) worst = std::max(worst, sim.energies().balance_error);
    sim.advance();
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double rho_A = 7.85e-6 * b * b;
  const double beta_L = 1.875104068711961;  // first root of cos(bL) cosh(bL) = -1
  const double expected = 2 * pi / (beta_L * beta_L * std::sqrt(EI / (rho_A * L * L * L * L)));
  std::printf("measured: period %.3f ms vs %.3f ms, balance %.2e\n", period, expected, worst);
  EXPECT_NEAR(period / expected, 1.0, 0.02) << period << " ms vs " << expected << " ms";
  EXPECT_LT(worst, 0.005);
}

TEST(Verification, TorqueFreeBodyConservesEnergyAndMomentumAndFlips) {
  // Spin about the intermediate axis (I2 = 2) with a small perturbation: unstable, it flips.
  const auto m = testing::model_from(
      "materials: {steel: {E: 210, density: 7.85e-6, yield: 0.25}}\n"
      "sections: {bar: {shape: solid_circle, diameter: 10, material: steel}}\n"
      "nodes: {1: [0, 0, 0]}\n"
      "elements: [{type: mass, node: 1, mass: 1 kg, inertia: [1, 2, 3]}]\n"
      "initial_velocity: [{nodes: [1], angular: [0.001, 1, 0.001]}]\n"
      "control: {end_time: 100, max_dt: 0.01}\n",
      "rigid_body");
  Simulation sim(m);
  sim.compute();
  const double T0 = sim.energies().kinetic;
  const Vec3 L0 = sim.angular_momentum();
  double worst_T = 0, worst_L = 0;
  bool flipped = false;
  for (int s = 0; s < 10000; ++s) {
    sim.advance();
    sim.compute();
    worst_T = std::max(worst_T, std::abs(sim.energies().kinetic - T0) / T0);
    worst_L = std::max(worst_L, (sim.angular_momentum() - L0).norm() / L0.norm());
    if (sim.nodes().w[0].y() < -0.5) flipped = true;
  }
  std::printf("measured: rigid body energy %.2e, momentum %.2e\n", worst_T, worst_L);
  EXPECT_LT(worst_T, 1e-6);
  EXPECT_LT(worst_L, 1e-6);
  EXPECT_TRUE(flipped) << "rotation about the intermediate axis should flip";
}

TEST(Verification, MassOnSpringHitsWallWithPeakForceVSqrtMK) {
  const double M = 100, k = 100, v = 10;
  const auto m = testing::model_from(
      "materials: {steel: {E: 210, density: 7.85e-6, yield: 0.25}}\n"
      "sections: {bar: {shape: solid_circle, diameter: 10, material: steel}}\n"
      "nodes: {1: [0, 0, 0], 2: [10, 0, 0]}\n"
      "elements:\n  - {type: mass, node: 1, mass: 100 kg}\n"
      "  - {type: mass, node: 2, mass: 0.001 kg}\n"
      "  - {type: spring, nodes: [1, 2], stiffness: 100 kN/mm}\n"
      "initial_velocity: [{nodes: all, velocity: [10 m/s, 0, 0]}]\n"
      "walls: [{name: rigid, point: [11, 0, 0], normal: [-1, 0, 0], contact: kinematic}]\n"
      "control: {end_time: 10}\n",
      "spring_wall");
  Simulation sim(m);
  double peak_spring = 0;
  const double worst = [&] {
    double w = 0;
    while (sim.time() < 10) {
      sim.compute();
      peak_spring = std::max(peak_spring, std::abs(sim.groups()[0]->slot_forces[0]));
      w = std::max(w, sim.energies().balance_error);
      sim.advance();
    }
    return w;
  }();
  const double expected = v * std::sqrt(M * k);  // kN: m/s * sqrt(kg * kN/mm)
  std::printf("measured: spring peak %.2f kN vs %.2f, rebound %.5f m/s, balance %.2e\n",
              peak_spring, expected, -sim.velocity(0).x(), worst);
  EXPECT_NEAR(peak_spring / expected, 1.0, 0.01);
  EXPECT_NEAR(sim.walls()[0].peak / expected, 1.0, 0.01);
  EXPECT_NEAR(-sim.velocity(0).x() / v, 1.0, 0.01) << "rebound speed";
  EXPECT_NEAR(sim.walls()[0].impulse / (2 * M * v), 1.0, 0.01);  // N*s = kN*ms
  EXPECT_LT(worst, 0.005);
}

TEST(Verification, ElasticPerfectlyPlasticCantileverCollapsesAtMpOverL) {
  // sigma_y = 100 MPa: collapse at a tip deflection of ~48 mm, so the lever arm shortens by
  // ~0.1 % only. Mp = sigma_y b h^2 / 4.
  const double Mp = 0.1 * b * b * b / 4;
  const auto m = testing::model_from(
      cantilever("prescribed: [{nodes: [2], velocity: [~, -0.1 m/s, ~], curve: [[0, 0], [100, "
                 "1], [2000, 1]]}]\ncontrol: {end_time: 900, damping: 0.003}\n",
                 20, "100 MPa"),
      "plastic");
  Simulation sim(m);
  const double worst = run_to_end(sim, 900);
  const std::size_t tip = std::size_t(sim.node_index(2));
  const double P = -sim.reaction(tip).y();
  std::printf("measured: collapse load %.5f kN vs Mp/L %.5f kN, balance %.2e\n", P, Mp / L, worst);
  EXPECT_NEAR(P / (Mp / L), 1.0, 0.02) << "collapse load " << P << " kN";
  EXPECT_LT(worst, 0.005);
  EXPECT_GT(sim.energies().internal, 0);
}

// A short deep cantilever deflects by shear as much as by bending: the 60 x 100 x 2 mm tube of
// the front module's bumper, 200 mm long, with a tip force along z (its 100 mm webs carry it:
// A_s = 2 x 100 x 2 = 400 mm^2), has Timoshenko's tip deflection P L^3 / 3 EI + P L / G A_s,
// the shear term 45 % of the bending one. A Timoshenko element is exact for an end load, so one
// element and five give it alike.
TEST(Verification, ShortDeepCantileverAddsTheShearDeflection) {
  const double P = 1, Lc = 200, EIy = 210 * 933333.3, GAs = 210 / 2.6 * 400;
  const double expected = P * Lc * Lc * Lc / (3 * EIy) + P * Lc / GAs;
  for (int elements : {1, 5}) {
    const auto m = testing::model_from(
        "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}\n"
        "sections: {tube: {shape: rectangle, width: 60, height: 100, thickness: 2.0, material: "
        "steel}}\n"
        "nodes: {1: [0, 0, 0], 2: [200, 0, 0]}\n"
        "members: [{nodes: [1, 2], type: beam, section: tube, orientation: [0, 0, 1], plastic: "
        "false, elements: " +
            std::to_string(elements) +
            "}]\n"
            "fixed: [{nodes: [1], dofs: all}]\n"
            "loads: [{node: 2, force: [0, 0, -1], ramp: 5}]\n"
            "control: {end_time: 30, damping: 2}\n",
        "shear_cantilever");
    Simulation sim(m);
    run_to_end(sim, 30);
    const double tip = -sim.displacement(std::size_t(sim.node_index(2))).z();
    std::printf("measured: %d elements: tip %.6f mm vs Timoshenko %.6f mm (bending alone %.6f)\n",
                elements, tip, expected, P * Lc * Lc * Lc / (3 * EIy));
    EXPECT_NEAR(tip / expected, 1.0, 0.01) << elements << " elements";
  }
}

TEST(Verification, RigidRotationBuildsNoStrainEnergy) {
  // A bent beam turned rigidly by 90 degrees about each axis keeps exactly its strain energy,
  // and a straight one gets none.
  const auto m = testing::model_from(
      "materials: {steel: {E: 210, density: 7.85e-6, yield: 2.5}}\n"
      "sections: {bar: {shape: solid_rectangle, width: 10, height: 20, material: steel}}\n"
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements: [{type: beam, nodes: [1, 2], section: bar, orientation: [0, 0.3, 1]}]\n"
      "control: {end_time: 1}\n",
      "objectivity");
  for (int axis = 0; axis < 3; ++axis) {
    for (bool bent : {false, true}) {
      Simulation sim(m);
      auto& n = sim.nodes();
      if (bent) {  // end 2 displaced and twisted: a general deformed state
        n.x[1] += Vec3(0.3, 1.0, -0.5);
        n.R[1] = rotation_about(Vec3(0.01, 0.02, -0.015));
      }
      sim.compute();
      const double before = sim.energies().internal;
      const Eigen::Matrix3d Q = rotation_about(Vec3::Unit(axis) * (pi / 2));
      Simulation turned(m);
      auto& t = turned.nodes();
      for (std::size_t i = 0; i < 2; ++i) {
        t.x[i] = Q * n.x[i];
        t.R[i] = Q * n.R[i];
      }
      turned.compute();
      const double after = turned.energies().internal;
      std::printf("measured: objectivity axis %d bent %d: %.3e J -> %.3e J\n", axis, int(bent),
                  before, after);
      if (bent) {
        EXPECT_GT(before, 1e-3);
        EXPECT_NEAR(after, before, 1e-9 * before) << "axis " << axis;
      } else {
        EXPECT_LT(after, 1e-9) << "axis " << axis;
      }
    }
  }
}

}  // namespace
}  // namespace macrocrash
