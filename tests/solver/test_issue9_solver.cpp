// Issue 9, solver items: offsets on members split into several elements (item 1), a member of
// several SuperBeams crushing as one (item 2), kinematic walls on nodes with fixed or
// prescribed translations (item 9), runs that start in contact (item 10), the stable step of
// what each node carries (item 11) and nodes behind a wall (item 12). Every number asserted is
// a hand calculation or a closed form worked out in the comment above it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "macrocrash/core/input_error.hpp"
#include "macrocrash/elements/superbeam.hpp"
#include "macrocrash/section/analysis.hpp"
#include "macrocrash/solver/simulation.hpp"
#include "model_text.hpp"
#include "run_to.hpp"

namespace macrocrash {
namespace {

using solver::Simulation;
using solver::Vec3;

const char* const kSteel =
    "materials: {steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}}\n";

// Steps the simulation to `end_time`, calling `each` at every step between compute() and
// advance() (when the state is complete at the current time), then computes the last state.
template <class F>
void run_to(Simulation& sim, double end_time, F&& each) {
  while (sim.time() < end_time - 1e-9) {
    sim.compute();
    each();
    sim.advance();
  }
  sim.compute();
  each();
}

// Runs `sim` to `end_time`: the largest energy balance error of any step.
double worst_balance(Simulation& sim, double end_time) {
  double worst = 0;
  run_to(sim, end_time, [&] { worst = std::max(worst, sim.energies().balance_error); });
  return worst;
}

// What an InputError constructing the simulation of `yaml` says ("" when none is thrown).
std::string input_error_of(const std::string& yaml, const std::string& name) {
  try {
    Simulation sim(testing::model_from(yaml, name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Offsets (items 1 and 11c): the 10 x 6 mm steel bar of off1/off10, 100 mm along x, its section
// line 20 mm above the nodes, fixed at node 1 and pulled along x at node 2 (on the node line) by
// 0.1 kN ramped over 5 ms, damped at 2 /ms to rest by 30 ms.

// `entry` is the member or element line that joins nodes 1 and 2.
std::string offset_bar(const std::string& entry) {
  return std::string(kSteel) +
         "sections: {bar: {shape: solid_rectangle, width: 10 mm, height: 6 mm, material: steel}}\n"
         "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n" +
         entry +
         "fixed: [{nodes: [1], dofs: all}]\n"
         "loads: [{node: 2, force: [0.1, 0, 0], ramp: 5 ms}]\n"
         "control: {end_time: 30 ms, damping: 2}\n";
}

struct TipResult {
  Vec3 tip = Vec3::Zero();  // displacement of node 2 at 30 ms, mm
  double worst = 0;         // largest energy balance error
};

TipResult offset_tip(const std::string& entry) {
  Simulation sim(testing::model_from(offset_bar(entry), "offset_bar"));
  TipResult out;
  out.worst = worst_balance(sim, 30);
  out.tip = sim.displacement(std::size_t(sim.node_index(2)));
  return out;
}

// By hand: P = 0.1 kN acts e = 20 mm below the section line, so the section carries N = P and
// a moment P (e - (w_L - w(x))) that curves it upwards (its lower fibres pulled harder); EI =
// 210 x 10 x 6^3 / 12 = 37,800 kN*mm^2, EA = 210 x 60 = 12,600 kN, L = 100 mm. To first order
// the section tip rises w_L = P e L^2 / 2EI = 0.26455 mm and turns by phi = P e L / EI =
// 5.291e-3 rad, and the node, rigidly 20 mm below the tip, moves P L / EA + e sin(phi) =
// 0.10661 mm along x. The tension P straightens the bar by ~1 % (P L^2 / EI = 0.0265), which the
// co-rotational elements follow, so the hand values keep it: EI w'' = P (e - w_L + w), w(0) =
// w'(0) = 0 gives w = c (cosh kx - 1), c = e / cosh kL, k = sqrt(P / EI), so w_L = e (1 - 1 /
// cosh kL) = 0.26167 and phi = e k tanh kL = 5.2448e-3; the section tip moves P L / EA minus the
// shortening of the bowed line, int w'^2 / 2 = c^2 k (sinh 2kL / 4 - kL / 2) / 2 = 4.569e-4. The
// node: dz = w_L + e (1 - cos phi) = 0.26194 mm, dx = P L / EA - 4.569e-4 + e sin phi = 0.10523 mm.
struct OffsetHand {
  double dx = 0, dz = 0;
};

OffsetHand offset_hand() {
  const double P = 0.1, e = 20, L = 100, EI = 210 * 10 * 216 / 12.0, EA = 210 * 60.0;
  const double k = std::sqrt(P / EI), kL = k * L;
  const double wL = e * (1 - 1 / std::cosh(kL)), phi = e * k * std::tanh(kL);
  const double c = e / std::cosh(kL);
  const double shortening = 0.5 * c * c * k * (std::sinh(2 * kL) / 4 - kL / 2);
  return {P * L / EA - shortening + e * std::sin(phi), wL + e * (1 - std::cos(phi))};
}

TEST(Issue9MemberMeshing, OffsetsGiveTheHandDeflectionHoweverTheMemberIsSplit) {
  // Item 1 (off10): a member with offsets meshed into 10 elements put its internal nodes on the
  // node line, so the chain was kinked at both ends. As one element or ten, node 2 must move as
  // the hand values above (1 %), and the two meshes agree with each other to 1 %.
  const OffsetHand hand = offset_hand();
  std::vector<TipResult> runs;
  for (int n : {1, 10}) {
    const TipResult r =
        offset_tip("members: [{nodes: [1, 2], type: beam, elements: " + std::to_string(n) +
                   ", section: bar, plastic: false, offsets: [[0, 0, 20], [0, 0, "
                   "20]]}]\n");
    std::printf("measured: %d element(s): tip dx %.5f (hand %.5f), dz %.5f (hand %.5f) mm\n", n,
                r.tip.x(), hand.dx, r.tip.z(), hand.dz);
    EXPECT_NEAR(r.tip.x() / hand.dx, 1.0, 0.01) << n << " elements";
    EXPECT_NEAR(r.tip.z() / hand.dz, 1.0, 0.01) << n << " elements";
    EXPECT_LT(std::abs(r.tip.y()), 1e-6) << n << " elements";
    EXPECT_LT(r.worst, 0.01) << n << " elements";
    runs.push_back(r);
  }
  EXPECT_NEAR(runs[1].tip.x() / runs[0].tip.x(), 1.0, 0.01);
  EXPECT_NEAR(runs[1].tip.z() / runs[0].tip.z(), 1.0, 0.01);
}

TEST(Issue9StableStep, OffsetBeamRunsStableToTheHandDeflection) {
  // Item 11c (off1): one beam element with 20 mm offsets. The step ignored the offsets, whose
  // lever makes the nodes' rotations far stiffer than the bare beam, and the run blew up. It
  // must run the 30 ms with its energy balanced and settle on the hand values of the offset
  // bar above (1 %).
  const OffsetHand hand = offset_hand();
  const TipResult r = offset_tip(
      "elements: [{id: 1, type: beam, nodes: [1, 2], section: bar, plastic: false, offsets: "
      "[[0, 0, 20], [0, 0, 20]]}]\n");
  std::printf("measured: off1 tip dx %.5f (hand %.5f), dz %.5f (hand %.5f) mm, balance %.2e\n",
              r.tip.x(), hand.dx, r.tip.z(), hand.dz, r.worst);
  EXPECT_LT(r.worst, 0.01);
  EXPECT_NEAR(r.tip.x() / hand.dx, 1.0, 0.01);
  EXPECT_NEAR(r.tip.z() / hand.dz, 1.0, 0.01);
}

// ---------------------------------------------------------------------------------------------
// A member of several SuperBeams (item 2): the 54 x 54 x 1.4 mm mild-steel tube, 300 mm along
// z, crushed at node 2 by -1 m/s for 200 ms, only the axial motion free.

using testing::superbeams;

std::string crushed_member(int elements, bool trigger) {
  return std::string(kSteel) +
         "sections: {tube: {shape: rectangle, width: 54 mm, height: 54 mm, thickness: 1.4 mm, "
         "material: steel}}\n"
         "nodes: {1: [0, 0, 0], 2: [0, 0, 300 mm]}\n"
         "members: [{id: 1, nodes: [1, 2], type: superbeam, elements: " +
         std::to_string(elements) + ", section: tube, orientation: [1, 0, 0]" +
         (trigger ? ", trigger: end" : "") +
         "}]\n"
         "fixed: [{nodes: [1], dofs: all}, {nodes: all, dofs: [x, y, rx, ry, rz]}]\n"
         "prescribed: [{nodes: [2], velocity: [~, ~, -1 m/s]}]\n"
         "control: {end_time: 200 ms}\n";
}

struct CrushCurve {
  std::vector<double> crush, energy;  // mm, J: summed plastic axial energy of the elements
  double force_at_190 = 0;            // kN, reaction at the fixed end at 190 mm crush
  double worst = 0;
  // Energy at crush d, interpolated between the steps.
  double at(double d) const {
    const auto it = std::lower_bound(crush.begin(), crush.end(), d);
    if (it == crush.begin()) return energy.front();
    if (it == crush.end()) return energy.back();
    const auto j = std::size_t(it - crush.begin());
    const double s = (d - crush[j - 1]) / (crush[j] - crush[j - 1]);
    return energy[j - 1] + s * (energy[j] - energy[j - 1]);
  }
};

CrushCurve crush_member(int elements, bool trigger) {
  Simulation sim(testing::model_from(crushed_member(elements, trigger), "member_crush"));
  const auto& g = superbeams(sim);
  const auto top = std::size_t(sim.node_index(2)), root = std::size_t(sim.node_index(1));
  CrushCurve out;
  run_to(sim, 200, [&] {
    const double crush = -sim.displacement(top).z();
    double e = 0;
    for (const auto& s : g.state) e += s.energy_axial;
    if (out.crush.empty() || crush > out.crush.back()) {
      out.crush.push_back(crush);
      out.energy.push_back(e);
    }
    if (out.force_at_190 == 0 && crush >= 190) out.force_at_190 = std::abs(sim.reaction(root).z());
    out.worst = std::max(out.worst, sim.energies().balance_error);
  });
  return out;
}

// Compares the plastic axial energy of `split` with that of `one` every mm from 5 to 195 mm of
// crush. Below 5 mm the elastic shortening dominates (the tube's EA / L = 210 x 294.6 / 300 =
// 206 kN/mm shortens some tenths of a mm up to the first-fold peak, differently shared among
// the elements) and the plastic energy is a small, steeply growing number, so its ratio says
// nothing of the fold sequence.
void expect_same_energy(const CrushCurve& one, const CrushCurve& split, const char* what) {
  double worst = 0, where = 0;
  for (int d = 5; d <= 195; ++d) {
    const double a = one.at(d), b = split.at(d);
    EXPECT_NEAR(b / a, 1.0, 0.02) << what << " at " << d << " mm: " << b << " J vs " << a << " J";
    if (std::abs(b / a - 1) > worst) {
      worst = std::abs(b / a - 1);
      where = d;
    }
  }
  std::printf("measured: %s: largest energy difference %.2f %% (at %.0f mm), %.0f J at 195 mm\n",
              what, 100 * worst, where, split.at(195));
}

TEST(Issue9MemberMeshing, MemberOfSuperBeamsCrushesLikeOneElement) {
  // Item 2 (sc1/sc3/sc4): each SuperBeam of a member ran its own fold sequence from the
  // first-fold peak and held its own whole folds; four elements of 75 mm locked up once their
  // few folds were compacted (1,591 kN at 190 mm against 12 kN). Split into 3 or 4, the member
  // must absorb the single element's energy (2 %) along the whole crush, and with 4 its force at
  // 190 mm stays below twice the single element's.
  const CrushCurve one = crush_member(1, false), three = crush_member(3, false),
                   four = crush_member(4, false);
  expect_same_energy(one, three, "3 elements");
  expect_same_energy(one, four, "4 elements");
  std::printf("measured: force at 190 mm: 1 element %.2f kN, 4 elements %.2f kN\n",
              one.force_at_190, four.force_at_190);
  EXPECT_GT(one.force_at_190, 0);
  EXPECT_LT(four.force_at_190, 2 * one.force_at_190);
  for (const CrushCurve* c : {&one, &three, &four}) EXPECT_LT(c->worst, 0.01);
}

// The section module's solution for the tube of crushed_member (54 x 1.4 mm, the 250 MPa steel
// of kSteel, perfectly plastic): the independent reference of the SuperBeam's crushing.
section::SectionResult tube_analysis() {
  section::SectionSpec spec;
  spec.shape = section::Shape::rectangle;
  spec.width = spec.height = 54;
  spec.thickness = 1.4;
  material::Material steel;
  steel.E = 210;
  steel.density = 7.85e-6;
  steel.yield = 0.25;
  return section::analyse(spec, steel, {});
}

TEST(CompactedSuperBeam, ForceFollowsTheSquashLoadOfTheFoldStack) {
  // docs/derivations.md §9.1: once its folds are compacted the element stiffens like solid
  // material, but the stack is not stronger than its material: a fold's A 2H packed into the
  // stack height s yields at sigma0 A 2H / s (464.7 kN here), and squashed on to a height h the
  // element's material yields at sigma0 A L / h, that load times h_c / h (h_c = L minus the
  // crushable length, the height at compaction). Without a bound the compacted rails of a
  // front module carried 3855 kN each (6.9 GPa in their walls) and threw the cell back at
  // 6.7 m/s; held at the compaction value, a heavy striker ran the element through to zero
  // length and its force was no longer finite. A 300 mm tube pushed at 1 m/s to 285 mm, far
  // past its useful stroke (9 folds, 237 mm): the force at 260 and 280 mm of travel against the
  // law at the element's plastic crush then, and never above it.
  const auto r = tube_analysis();
  const double squash = r.flow_stress * r.area * r.fold_length / r.stack_height_per_fold;
  std::string text = crushed_member(1, false);
  text.replace(text.find("end_time: 200 ms"), 16, "end_time: 285 ms");
  Simulation sim(testing::model_from(text, "compacted"));
  const auto& g = superbeams(sim);
  const double L = 300, compacted_height = L - g.props[0].crushable_length;
  auto law = [&](double crush) { return squash * std::max(1.0, compacted_height / (L - crush)); };
  const auto top = std::size_t(sim.node_index(2)), root = std::size_t(sim.node_index(1));
  std::vector<std::pair<double, double>> at;  // force, law, at 260 and 280 mm
  double worst = 0;
  run_to(sim, 285, [&] {
    const double f = std::abs(sim.reaction(root).z()), travel = -sim.displacement(top).z();
    worst = std::max(worst, f / law(g.state[0].crush));
    if (at.size() < 2 && travel >= (at.empty() ? 260 : 280))
      at.emplace_back(f, law(g.state[0].crush));
  });
  ASSERT_EQ(at.size(), 2u);
  std::printf(
      "measured: compacted force %.1f / %.1f kN against the law's %.1f / %.1f kN "
      "(sigma0 A 2H / s = %.1f kN), largest ratio %.4f\n",
      at[0].first, at[1].first, at[0].second, at[1].second, squash, worst);
  for (const auto& [f, expected] : at) EXPECT_NEAR(f / expected, 1.0, 0.02);
  EXPECT_GT(at[1].first, 2 * squash);  // it rises: the stack does not run through
  EXPECT_LT(worst, 1.05);
}

TEST(CompactedSuperBeam, AStrikerWithTenTimesWhatTheFoldsAbsorbStopsOnTheStack) {
  // 500 kg at 15 m/s (56.3 kJ) on a 300 mm tube of 50 x 50 x 1.5 mm whose folds absorb about
  // 5 kJ: the stack, squashed, stops it short of the tube's length. With the stack's load held
  // at its compaction value the element was run through to zero length and the run stopped
  // at 21.7 ms with a force that was not finite. Hand check of where it stops: what the folds
  // leave, E - W, goes into the squash law's work S h_c ln(h_c / h) and the elastic energy
  // F^2 / 2k at the stop, F = S h_c / h, k = EA / L (solved for h by bisection). That elastic
  // energy is given back: the element's stiffness is the tube's, not the far stiffer solid
  // stack's, so the rebound (10 % of E here) is more than a real stack gives back.
  const std::string text =
      std::string(kSteel) +
      "sections: {tube: {shape: rectangle, width: 50 mm, height: 50 mm, "
      "thickness: 1.5 mm, material: steel}}\n"
      "nodes: {1: [0, 0, 0], 2: [300, 0, 0]}\n"
      "elements:\n"
      "  - {id: 1, type: superbeam, nodes: [1, 2], section: tube, "
      "orientation: [0, 0, 1]}\n"
      "  - {id: 2, type: mass, node: 2, mass: 500 kg}\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: [2], dofs: [y, z, rx, ry, rz]}]\n"
      "initial_velocity: [{nodes: [2], velocity: [-15 m/s, 0, 0]}]\n"
      "control: {end_time: 30 ms}\n";
  Simulation sim(testing::model_from(text, "striker_on_stack"));
  const auto& g = superbeams(sim);
  const auto tip = std::size_t(sim.node_index(2));
  double deepest = 0, at_compaction = -1, worst = 0;
  run_to(sim, 30, [&] {
    deepest = std::max(deepest, g.state[0].crush);
    if (at_compaction < 0 && g.state[0].crush >= g.props[0].crushable_length)
      at_compaction = g.state[0].energy_axial;
    worst = std::max(worst, sim.energies().balance_error);
  });
  const double E = 0.5 * 500 * 15 * 15;  // kg (m/s)^2 = J = kN mm
  const double S = g.props[0].stack_squash_load, hc = 300 - g.props[0].crushable_length;
  const double k = g.props[0].EA / 300;
  auto elastic = [&](double h) { return std::pow(S * hc / h, 2) / (2 * k); };
  auto taken = [&](double h) { return S * hc * std::log(hc / h) + elastic(h); };
  double lo = 1e-3, hi = hc;  // taken() falls as h grows
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (taken(mid) > E - at_compaction ? lo : hi) = mid;
  }
  const double h = 0.5 * (lo + hi);
  const double rebound = 0.5 * 500 * std::pow(sim.velocity(tip).x(), 2);
  std::printf(
      "measured: deepest plastic crush %.2f mm (hand: %.2f mm), work to compaction %.0f J, "
      "balance %.2e, rebound %.3f m/s (%.0f J; hand F^2/2k %.0f J)\n",
      deepest, 300 - h, at_compaction, worst, sim.velocity(tip).x(), rebound, elastic(h));
  EXPECT_NEAR(deepest, 300 - h, 0.05 * h);
  EXPECT_LT(worst, 0.01);
  // At most that elastic energy comes back (the tube, pulled by the striker leaving it, then
  // yields in tension and keeps some).
  EXPECT_LT(rebound, 1.01 * elastic(h));
  EXPECT_GT(rebound, 0.5 * elastic(h));
}

TEST(TriggeredSuperBeam, EveryFoldDissipatesTheSectionsMeanForceTimesItsCrush) {
  // docs/derivations.md §3.1, §9.1: a trigger shapes the first lobe like a later one, with the
  // same energy P_m delta_e. Read at the member's crush, the untriggered cells' first-fold curve
  // falls below the triggered one past the start angle; were it to govern, the first fold would
  // dissipate 384 J instead of 492 J (the bug the tapered work found). The section module's
  // P_m delta_e for the 250 MPa steel (perfectly plastic: sigma0 = 250 MPa) against the plastic
  // axial energy of one and of three SuperBeams at the end of each of the first three folds.
  const auto r = tube_analysis();
  const double de = r.effective_crush_per_lobe, fold = r.static_mean_force * de;
  for (int elements : {1, 3}) {
    const CrushCurve c = crush_member(elements, true);
    for (int k = 1; k <= 3; ++k)
      EXPECT_NEAR(c.at(k * de) / (k * fold), 1.0, 0.02)
          << elements << " elements, after fold " << k << ": " << c.at(k * de) << " J";
    std::printf("measured: triggered, %d elements: %.1f / %.1f / %.1f J against %.1f J per fold\n",
                elements, c.at(de), c.at(2 * de) - c.at(de), c.at(3 * de) - c.at(2 * de), fold);
  }
}

TEST(Issue9MemberMeshing, TriggeredMemberOfSuperBeamsCrushesLikeOneTriggeredElement) {
  // Item 2 (sct/sct3): `trigger: end` was copied to every element of the member, so each began
  // folding at its own end. Only the last element (at node 2, the member's end) may carry it,
  // and the member of 3 absorbs the triggered single element's energy (2 %).
  const auto m = testing::model_from(crushed_member(3, true), "member_trigger");
  ASSERT_EQ(m.elements.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(m.elements[k].trigger, k == 2 ? model::Trigger::end : model::Trigger::none)
        << "element " << k << " of the member";
  EXPECT_EQ(m.elements[2].nodes[1], 2);  // the last element ends at the member's end node
  expect_same_energy(crush_member(1, true), crush_member(3, true), "3 elements, triggered");
}

// ---------------------------------------------------------------------------------------------
// Kinematic walls on nodes with fixed or prescribed translations (item 9): such a node was left
// out of kinematic contact altogether and went through the wall.

TEST(Issue9KinematicWall, StopsANodeWhoseOtherTranslationsAreFixed) {
  // 1 kg on a 0.1 kN/mm spring from the fixed node 1, moving +x at 1 m/s, y and z fixed; the
  // wall 1 mm ahead at x = 101. Free, it would swing v0 / omega = 3.16 mm (omega^2 = k / m =
  // 0.1 /ms^2). It reaches the wall at v^2 = v0^2 - k g^2 / m = 0.9 (g = 1 mm), so the wall
  // takes 1/2 m v^2 = 0.45 J and the node swings between 99 and 101 mm with the 0.05 J left.
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements: [{type: spring, nodes: [1, 2], stiffness: 0.1 kN/mm},\n"
      "           {type: mass, node: 2, mass: 1 kg}]\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: [1, 2], dofs: [y, z]}]\n"
      "initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]\n"
      "walls: [{name: stop, point: [101, 0, 0], normal: [-1, 0, 0]}]\n"
      "control: {end_time: 30, max_dt: 0.001}\n",
      "wall_fixed_yz");
  Simulation sim(m);
  const auto node = std::size_t(sim.node_index(2));
  double worst = 0, beyond = 0;
  run_to(sim, 30, [&] {
    worst = std::max(worst, sim.energies().balance_error);
    beyond = std::max(beyond, sim.nodes().x[node].x() - 101);
  });
  std::printf("measured: wall energy %.5f J (hand 0.45), deepest %.2e mm, balance %.2e\n",
              sim.energies().wall, beyond, worst);
  EXPECT_LE(beyond, 1e-9);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(sim.energies().wall, 0.45, 0.01 * 0.45);
  EXPECT_GT(sim.walls()[0].peak, 0);
}

TEST(Issue9KinematicWall, TiltedWallStopsTheFreeDirectionOfANodeFixedInX) {
  // 1 kg at z = 10, fixed in x, falling at 1 m/s onto the wall through the origin with normal
  // (1, 0, 1) / sqrt(2). Only z is free, so the wall stops the node at z = 0 (gap z / sqrt 2):
  // it takes the whole 1/2 m v0^2 = 0.5 J, and its normal impulse J n_z = m v0 is J = sqrt(2)
  // kN*ms, the x support taking the x part J n_x = 1 kN*ms.
  const auto m = testing::model_from(
      "nodes: {1: [0, 0, 10]}\n"
      "elements: [{type: mass, node: 1, mass: 1 kg}]\n"
      "fixed: [{nodes: [1], dofs: [x]}]\n"
      "initial_velocity: [{nodes: [1], velocity: [0, 0, -1 m/s]}]\n"
      "walls: [{name: ramp, point: [0, 0, 0], normal: [1, 0, 1]}]\n"
      "control: {end_time: 20, max_dt: 0.003}\n",
      "wall_tilted");
  Simulation sim(m);
  const Vec3 n = Vec3(1, 0, 1).normalized();
  double worst = 0, deepest = 0;
  run_to(sim, 20, [&] {
    worst = std::max(worst, sim.energies().balance_error);
    deepest = std::min(deepest, sim.nodes().x[0].dot(n));
  });
  std::printf("measured: tilted wall energy %.6f J, impulse %.6f kN*ms, deepest %.2e mm\n",
              sim.energies().wall, sim.walls()[0].impulse, deepest);
  EXPECT_GE(deepest, -1e-9);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(sim.displacement(0).x(), 0, 1e-12);
  EXPECT_NEAR(sim.nodes().x[0].z(), 0, 1e-9);
  EXPECT_NEAR(sim.energies().wall, 0.5, 1e-6 * 0.5);
  EXPECT_NEAR(sim.walls()[0].impulse, std::sqrt(2.0), 1e-6 * std::sqrt(2.0));
}

TEST(Issue9KinematicWall, NodeWithAllTranslationsPrescribedIntoAWallIsRefused) {
  // A node driven at -1 m/s in z with x and y held too cannot be moved off the wall by any
  // contact force: the wall and the prescription contradict each other.
  const std::string what = input_error_of(
      "nodes: {1: [0, 0, 10]}\n"
      "elements: [{type: mass, node: 1, mass: 1 kg}]\n"
      "prescribed: [{nodes: [1], velocity: [0, 0, -1 m/s]}]\n"
      "walls: [{name: barrier, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
      "control: {end_time: 20, max_dt: 0.01}\n",
      "wall_prescribed");
  EXPECT_NE(what.find("node 1 cannot move along the normal of wall 'barrier'"), std::string::npos)
      << what;
}

// ---------------------------------------------------------------------------------------------
// Start in contact (item 10): the impulse that stops a node starting on a kinematic wall at
// t = 0 was left out of the ledger, so the balance showed 100 % and the run was aborted.

// Runs `yaml` to `end_time`: at every step the energy balance holds (1 %) and no node is below
// the floor z = 0 (1e-9 mm); at the end the floor has taken `hand` J (1e-6 relative).
solver::Energies expect_start_in_contact(const std::string& yaml, const char* name, double end_time,
                                         double hand) {
  Simulation sim(testing::model_from(yaml, name));
  double worst = 0, lowest = 0;
  run_to(sim, end_time, [&] {
    worst = std::max(worst, sim.energies().balance_error);
    for (std::size_t i = 0; i < sim.user_node_count(); ++i)
      lowest = std::min(lowest, sim.nodes().x[i].z());
  });
  const solver::Energies e = sim.energies();
  std::printf("measured: %s: wall %.9f J (hand %.9f), balance %.2e, lowest %.2e mm\n", name, e.wall,
              hand, worst, lowest);
  EXPECT_LT(worst, 0.01) << name;
  EXPECT_NEAR(e.wall, hand, 1e-6 * hand) << name;
  EXPECT_GE(lowest, -1e-9) << name;
  return e;
}

TEST(Issue9StartInContact, MassOnAFloorTakesTheImpactEnergy) {
  // t0contact: 1 kg at z = 0 on the floor, moving into it at 10 m/s. The floor stops it at once
  // and takes 1/2 m v^2 = 1/2 x 1 x 10^2 = 50 J.
  expect_start_in_contact(
      "nodes: {1: [0, 0, 0]}\n"
      "elements: [{id: 1, type: mass, node: 1, mass: 1 kg}]\n"
      "initial_velocity: [{nodes: [1], velocity: [0, 0, -10 m/s]}]\n"
      "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
      "control: {end_time: 1 ms, max_dt: 0.001 ms}\n",
      "t0contact", 1, 50);
}

TEST(Issue9StartInContact, BeamOnAFloorTakesItsKineticEnergy) {
  // fzn: a 10 x 6 x 100 mm steel beam lying on the (unnamed) floor, moving into it at 1 m/s:
  // both nodes stop at once, so the floor takes 1/2 (rho A L) v^2 = 1/2 x 7.85e-6 x 60 x 100 x
  // 1 = 0.02355 J.
  expect_start_in_contact(
      std::string(kSteel) +
          "sections: {bar: {shape: solid_rectangle, width: 10 mm, height: 6 mm, material: "
          "steel}}\nnodes: {1: [0, 0, 0], 2: [100, 0, 0]}\ncontrol: {end_time: 1 ms}\n"
          "elements: [{type: beam, nodes: [1, 2], section: bar}]\n"
          "walls: [{point: [0, 0, 0], normal: [0, 0, 1], }]\n"
          "initial_velocity: [{nodes: all, velocity: [0, 0, -1]}]\n",
      "fzn", 1, 0.5 * 7.85e-6 * 60 * 100);
}

TEST(Issue9StartInContact, RigidPlateOnAFloorTakesTheImpactEnergy) {
  // flat0: a 10 kg rigid plate on four corners resting on the floor (and a fifth node 50 mm
  // above), moving into it at 5 m/s under gravity. All four corners stop at once: the floor
  // takes 1/2 x 10 x 5^2 = 125 J at t = 0, and the plate then rests on it. The ledger books the
  // first half step as if the plate had arrived at its initial velocity (moving v0 dt / 2
  // before t = 0), so gravity does m g v0 dt / 4 = 10 x 9.81e-3 x 5 x 0.01 / 4 = 0.00123 J
  // there (dt = 0.01 ms, a thousandth of the end time: no element sets a step), which the floor
  // takes as well.
  const double gravity_work = 10 * 9.81e-3 * 5 * 0.01 / 4;
  const solver::Energies e = expect_start_in_contact(
      "nodes: {1: [-50, -50, 0], 2: [50, -50, 0], 3: [50, 50, 0], 4: [-50, 50, 0], 5: [0, 0, "
      "50]}\n"
      "rigid_bodies: [{name: block, nodes: [1, 2, 3, 4, 5], mass: 10 kg, inertia: [20000, "
      "20000, 20000]}]\n"
      "initial_velocity: [{nodes: [1, 2, 3, 4, 5], velocity: [0, 0, -5]}]\n"
      "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1], contact: kinematic}]\n"
      "gravity: [0, 0, -9.81 m/s^2]\n"
      "control: {end_time: 10 ms, max_dt: 0.1 ms}\n",
      "flat0", 10, 125 + gravity_work);
  EXPECT_NEAR(e.external_work, gravity_work, 1e-6 * 125);
}

// ---------------------------------------------------------------------------------------------
// Stable step (item 11): the step was the smallest of each element's own, with the masses it
// saw alone; a node carrying several elements, a spring on rigid-body nodes and a damper were
// not bounded by what they really are.

TEST(Issue9StableStep, BeamAndStiffSpringOnOneNode) {
  // bs600: a 10 x 10 x 100 mm bar 1-2 and a 600 kN/mm spring 2-3, nodes 1 and 3 fixed, node 2
  // given 0.1 m/s along x. Node 2 carries half the bar's mass, m2 = 7.85e-6 x 100 x 100 / 2 =
  // 0.03925 kg, between EA / L = 210 x 100 / 100 = 210 kN/mm and k = 600 kN/mm: omega^2 =
  // 810 / 0.03925 = 20637 /ms^2, so the step may be at most 0.9 x 2 / omega = 0.01253 ms.
  // With the step dt the central differences give x_n = A sin(n W dt), sin(W dt / 2) = omega dt
  // / 2, from x_0 = 0, x_1 = v0 dt: A = (v0 / omega) / sqrt(1 - (omega dt / 2)^2), bounded.
  Simulation sim(testing::model_from(
      std::string(kSteel) +
          "sections: {bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: "
          "steel}}\nnodes: {1: [0, 0, 0], 2: [100, 0, 0], 3: [200, 0, 0]}\n"
          "elements:\n"
          "  - {id: 1, type: beam, nodes: [1, 2], section: bar, plastic: false}\n"
          "  - {id: 2, type: spring, nodes: [2, 3], stiffness: 600 kN/mm}\n"
          "fixed: [{nodes: [1, 3], dofs: all}]\n"
          "initial_velocity: [{nodes: [2], velocity: [0.1, 0, 0]}]\n"
          "control: {end_time: 5 ms}\n",
      "bs600"));
  const double omega = std::sqrt((210 + 600) / (0.5 * 7.85e-6 * 100 * 100));
  const double limit = 0.9 * 2 / omega;
  const auto node = std::size_t(sim.node_index(2));
  double largest = 0;
  const double worst = [&] {
    double w = 0;
    run_to(sim, 5, [&] {
      w = std::max(w, sim.energies().balance_error);
      largest = std::max(largest, sim.displacement(node).norm());
    });
    return w;
  }();
  const double amplitude = 0.1 / omega / std::sqrt(1 - std::pow(omega * sim.dt() / 2, 2));
  std::printf("measured: bs600 dt %.6f ms (limit %.6f), largest %.4e mm (A %.4e), balance %.2e\n",
              sim.dt(), limit, largest, amplitude, worst);
  EXPECT_LE(sim.dt(), limit * (1 + 1e-9));
  EXPECT_LE(largest, amplitude * (1 + 1e-6));
  EXPECT_LT(worst, 1e-6);
}

TEST(Issue9StableStep, SpringOnARigidBodyWithMasslessNodes) {
  // rbs: a 1 kg rigid body (inertia 1000 kg*mm^2 about each axis) on massless nodes 1 (0, 0, 0)
  // and 2 (0, 100, 0), its centre at (0, 50, 0); a 1000 kN/mm spring along x from fixed node 3
  // to node 1. The spring acts at the arm r = 50 mm across it, on the body's x translation and z
  // rotation: omega^2 = k (1 / M + r^2 / I) = 1000 (1 + 2.5) = 3500 /ms^2, so the step may be at
  // most 0.9 x 2 / omega = 0.030426 ms (the nodes' zero mass gave no bound at all).
  Simulation sim(testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [0, 100, 0], 3: [-100, 0, 0]}\n"
      "rigid_bodies: [{name: block, nodes: [1, 2], mass: 1 kg, inertia: [1000, 1000, 1000]}]\n"
      "elements:\n  - {id: 1, type: spring, nodes: [3, 1], stiffness: 1000 kN/mm}\n"
      "fixed: [{nodes: [3], dofs: all}]\n"
      "initial_velocity: [{nodes: [1, 2], velocity: [1, 0, 0]}]\n"
      "control: {end_time: 100 ms}\n",
      "rbs"));
  const double omega = std::sqrt(1000 * (1 / 1.0 + 50.0 * 50.0 / 1000)), limit = 0.9 * 2 / omega;
  EXPECT_LE(sim.dt(), limit * (1 + 1e-9));
  // Stable: the spring never stretches beyond what the 0.5 J the body was given allows,
  // sqrt(2 E / k) = 0.0316 mm, times the central differences' amplitude factor 1 / sqrt(1 -
  // (omega dt / 2)^2) (2.294 at the limit): 0.0725 mm. An unstable run grows without bound.
  // (The energy balance is printed, not asserted: as the body swings through ~80 degrees about
  // node 1 its error grows with the square of the step and of the speed.)
  const auto n1 = std::size_t(sim.node_index(1)), n3 = std::size_t(sim.node_index(3));
  double stretch = 0, worst = 0;
  run_to(sim, 100, [&] {
    stretch = std::max(stretch, std::abs((sim.nodes().x[n1] - sim.nodes().x[n3]).norm() - 100));
    worst = std::max(worst, sim.energies().balance_error);
  });
  const double bound = std::sqrt(2 * 0.5 / 1000) / std::sqrt(1 - std::pow(omega * sim.dt() / 2, 2));
  std::printf("measured: rbs dt %.6f ms (limit %.6f), stretch %.4f mm (bound %.4f), balance %.2e\n",
              sim.dt(), limit, stretch, bound, worst);
  EXPECT_LT(stretch, bound);
}

TEST(Issue9StableStep, DamperBoundsTheStep) {
  // damp: 1 kg on a 0.01 kN/mm spring with a 1 kN*ms/mm damper, given 1 m/s. The damper alone
  // allows at most dt = 2 m / c = 2 ms (the spring's 2 / sqrt(k / m) = 20 ms did not see it).
  // Heavily overdamped (zeta = c / 2 sqrt(k m) = 5): x = v0 (e^(r1 t) - e^(r2 t)) / (r1 - r2),
  // r = (-c/m -+ sqrt((c/m)^2 - 4 k/m)) / 2, largest 0.9636 mm, 0.3717 mm at 100 ms; the
  // second-order damper follows it within 2 % at the step its stability allows (the lagged one
  // reached 0.196 mm), and the ledger holds (the damper's work is in the spring's energy).
  Simulation sim(testing::model_from(
      "nodes: {1: [0, 0, 0], 2: [100, 0, 0]}\n"
      "elements:\n"
      "  - {id: 1, type: spring, nodes: [1, 2], stiffness: 0.01 kN/mm, damping: 1 kN*ms/mm}\n"
      "  - {id: 2, type: mass, node: 2, mass: 1 kg}\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "initial_velocity: [{nodes: [2], velocity: [1, 0, 0]}]\n"
      "control: {end_time: 100 ms}\n",
      "damp"));
  const auto node = std::size_t(sim.node_index(2));
  double largest = 0, worst = 0;
  run_to(sim, 100, [&] {
    largest = std::max(largest, sim.displacement(node).norm());
    worst = std::max(worst, sim.energies().balance_error);
  });
  const double b = 1.0, w2 = 0.01;  // c / m (1/ms), k / m (1/ms^2)
  const double r1 = (-b + std::sqrt(b * b - 4 * w2)) / 2, r2 = (-b - std::sqrt(b * b - 4 * w2)) / 2;
  const double t_max = std::log(r2 / r1) / (r1 - r2);
  const double exact_max = (std::exp(r1 * t_max) - std::exp(r2 * t_max)) / (r1 - r2);
  const double exact_end = (std::exp(r1 * 100) - std::exp(r2 * 100)) / (r1 - r2);
  std::printf(
      "measured: damp dt %.6f ms (limit 1), largest %.4f mm vs %.4f, at 100 ms %.4f vs "
      "%.4f, balance %.1e\n",
      sim.dt(), largest, exact_max, sim.displacement(node).x(), exact_end, worst);
  EXPECT_LE(sim.dt(), 1.0);  // 1 / b, the extrapolated damper's limit
  EXPECT_NEAR(largest / exact_max, 1.0, 0.02);
  EXPECT_NEAR(sim.displacement(node).x() / exact_end, 1.0, 0.02);
  EXPECT_LT(worst, 1e-6);
}

// ---------------------------------------------------------------------------------------------

TEST(Issue9KinematicWall, NodeStartingBehindAWallIsRefused) {
  // Item 12 (pen): node 1 at z = -5 under the floor z = 0 was thrown out of it with energy that
  // nothing supplied. It is an input error naming the node and how far behind it is.
  const std::string what = input_error_of(
      "nodes: {1: [0, 0, -5]}\n"
      "elements: [{id: 1, type: mass, node: 1, mass: 1 kg}]\n"
      "walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
      "control: {end_time: 10 ms, max_dt: 0.1 ms}\n",
      "pen");
  EXPECT_NE(what.find("node 1 starts 5 mm behind wall 'floor'"), std::string::npos) << what;
}

// Two prescribed entries may drive one node in different components, each on its own curve:
// the tip of a 400 mm tube cantilever turned about y at 0.004 rad/ms from the start, and pushed
// along x only from 50 ms. At 40 ms it has turned 0.16 rad and not moved along x. A review
// found the second entry's curve applied to both: the tip did not turn at all. The same
// component given twice is refused.
TEST(Issue9Prescribed, TwoEntriesDriveOneNodeEachOnItsOwnCurve) {
  const std::string base =
      std::string(kSteel) +
      "sections: {tube: {shape: rectangle, width: 60 mm, height: 40 mm, thickness: 1.5 mm, "
      "material: steel}}\n"
      "nodes: {1: [0, 0, 0], 2: [400, 0, 0]}\n"
      "members: [{nodes: [1, 2], type: superbeam, section: tube, orientation: [0, 0, 1]}]\n"
      "fixed: [{nodes: [1], dofs: all}]\n"
      "control: {end_time: 40 ms}\n";
  const std::string two =
      "prescribed:\n"
      "  - {nodes: [2], angular: [0, 0.004, 0]}\n"
      "  - {nodes: [2], velocity: [0.1, ~, ~], curve: [[0, 0], [50, 0], [51, 1], [100, 1]]}\n";
  Simulation sim(testing::model_from(base + two, "two entries"));
  run_to(sim, 40, [] {});
  const std::size_t tip = std::size_t(sim.node_index(2));
  std::printf("measured: tip turned %.6f rad about y (hand %.6f), moved %.3g mm along x\n",
              sim.rotation(tip).y(), 0.004 * sim.time(), sim.displacement(tip).x());
  EXPECT_NEAR(sim.rotation(tip).y(), 0.004 * sim.time(), 1e-9);
  EXPECT_NEAR(sim.displacement(tip).x(), 0.0, 1e-12);
  const std::string twice =
      "prescribed:\n"
      "  - {nodes: [2], angular: [0, 0.004, 0]}\n"
      "  - {nodes: [2], angular: [~, 0.002, ~]}\n";
  const std::string what = input_error_of(base + twice, "twice");
  EXPECT_NE(what.find("node 2's ry is prescribed by an earlier entry too"), std::string::npos)
      << what;
}

}  // namespace
}  // namespace macrocrash
