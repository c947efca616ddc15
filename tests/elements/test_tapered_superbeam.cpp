// Tapered SuperBeam (issue 11 item 2, docs/derivations.md §9.5): a member whose section changes
// linearly along it folds lobe after lobe with the local section. Each test runs a model through
// the reader and the Simulation and compares with the section module called here fold by fold on
// sections interpolated by hand, or with the prismatic member.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../section/test_sections.hpp"
#include "../solver/model_text.hpp"
#include "../solver/run_to.hpp"
#include "macrocrash/core/input_error.hpp"
#include "macrocrash/elements/superbeam.hpp"
#include "macrocrash/section/analysis.hpp"
#include "macrocrash/solver/simulation.hpp"

namespace macrocrash {
namespace {

using elements::SuperBeamGroup;
using solver::Simulation;

using testing::superbeams;

// The crash box of the issue: 50 x 50 x 1.2 mm at the crushed end (node 2) widening to
// 70 x 70 x 1.6 mm at the fixed end (node 1), 250 mm long.
constexpr double kLength = 250;
constexpr double kNarrow[3] = {50, 50, 1.2}, kWide[3] = {70, 70, 1.6};

const char* const kSections =
    "materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}\n"
    "sections:\n"
    "  wide: {shape: rectangle, width: 70, height: 70, thickness: 1.6, material: steel}\n"
    "  narrow: {shape: rectangle, width: 50, height: 50, thickness: 1.2, material: steel}\n"
    "  tube: {shape: rectangle, width: 54, height: 54, thickness: 1.4, material: steel}\n"
    "  same_tube: {shape: rectangle, width: 54, height: 54, thickness: 1.4, material: steel}\n"
    "  round: {shape: circle, diameter: 60, thickness: 1.4, material: steel}\n";

material::Material steel() {
  material::Material m;
  m.E = 210;
  m.nu = 0.3;
  m.density = 7.85e-6;
  m.yield = 0.25;
  return m;
}

// A member along x from node 1 (fixed) to node 2, crushed at node 2 at 1 m/s (reached in 2 ms),
// only the axial motion free. `sections` is "section: A" or "section: A, section_end: B".
std::string crush_model(const std::string& sections, int elements, double length,
                        const std::string& extra, double end_time) {
  return std::string(kSections) + "nodes: {1: [0, 0, 0], 2: [" + std::to_string(length) +
         ", 0, 0]}\nmembers: [{type: superbeam, nodes: [1, 2], " + sections +
         ", elements: " + std::to_string(elements) + extra +
         "}]\nfixed: [{nodes: [1], dofs: all}, {nodes: all, dofs: [y, z, rx, ry, rz]}]\n"
         "prescribed: [{nodes: [2], velocity: [-1 m/s, ~, ~], curve: [[0, 0], [2, 1], [1000, "
         "1]]}]\ncontrol: {end_time: " +
         std::to_string(end_time) + "}\n";
}

// The member's plastic energy (J) against its crush (mm), one point per step.
struct CrushRecord {
  std::vector<double> crush, energy;
  double worst_balance = 0;
  // Energy at a crush, linear between the steps.
  double energy_at(double s) const {
    const auto it = std::lower_bound(crush.begin(), crush.end(), s);
    if (it == crush.begin()) return energy.front();
    if (it == crush.end()) return energy.back();
    const std::size_t k = std::size_t(it - crush.begin());
    const double w = (s - crush[k - 1]) / std::max(crush[k] - crush[k - 1], 1e-300);
    return energy[k - 1] + w * (energy[k] - energy[k - 1]);
  }
};

CrushRecord run(const std::string& yaml, double end_time) {
  Simulation sim(testing::model_from(yaml, "tapered"));
  CrushRecord out;
  while (sim.time() < end_time) {
    sim.compute();
    const auto& g = superbeams(sim);
    double crush = 0, energy = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      crush += g.state[i].crush;
      energy += g.state[i].energy_axial + g.state[i].energy_bending + g.state[i].energy_torsion;
    }
    // Keep the record monotone in crush (elastic wobbles do not add crush).
    if (out.crush.empty() || crush > out.crush.back()) {
      out.crush.push_back(crush);
      out.energy.push_back(energy);
    }
    if (sim.steps() % 50 == 0)
      out.worst_balance = std::max(out.worst_balance, sim.energies().balance_error);
    sim.advance();
  }
  return out;
}

// The reference, built here without the element code: folds from the narrow end (node 2, the
// lower first-fold peak), each centred where its own half-length puts it (c = d + H(c), iterated
// to convergence), with the section module's fold length, delta_e and mean force of the section
// interpolated by hand at c.
struct ReferenceFold {
  double start_crush, delta_e, mean_force;
};
std::vector<ReferenceFold> reference_folds(bool from_narrow_end = true) {
  auto local = [from_narrow_end](double d) {  // d from the end where the folds start
    const double u = from_narrow_end ? d / kLength : 1 - d / kLength;
    return testing::rectangle(kNarrow[0] + (kWide[0] - kNarrow[0]) * u,
                              kNarrow[1] + (kWide[1] - kNarrow[1]) * u,
                              kNarrow[2] + (kWide[2] - kNarrow[2]) * u);
  };
  std::vector<ReferenceFold> folds;
  double d = 0, crush = 0;
  while (true) {
    double c = d + section::analyse(local(d), steel(), {}).fold_half_length;
    section::SectionResult r;
    for (int it = 0; it < 50; ++it) {
      r = section::analyse(local(c), steel(), {});
      c = d + r.fold_half_length;
    }
    if (d + r.fold_length > kLength) break;
    folds.push_back({crush, r.effective_crush_per_lobe, r.mean_force});
    crush += r.effective_crush_per_lobe;
    d += r.fold_length;
  }
  return folds;
}

const std::string kTapered = "section: wide, section_end: narrow";

TEST(TaperedSuperBeam, EnergyIsTheIntegralOfTheLocalMeanForce) {
  const std::vector<ReferenceFold> folds = reference_folds();
  ASSERT_GE(folds.size(), 6u);
  const CrushRecord rec = run(crush_model(kTapered, 1, kLength, "", 200), 200);
  std::printf("measured: %zu folds, crush %.1f mm\n", folds.size(), rec.crush.back());
  // At the end of each fold the integral of the local mean force is the sum of P_m,i delta_e,i.
  double expected = 0;
  int checked = 0;
  for (std::size_t k = 0; k + 1 < folds.size(); ++k) {
    expected += folds[k].mean_force * folds[k].delta_e;
    const double s = folds[k + 1].start_crush;
    if (s > rec.crush.back()) break;
    const double measured = rec.energy_at(s);
    std::printf("measured: crush %.2f mm: energy %.1f J, integral of local P_m %.1f J (%+.2f %%)\n",
                s, measured, expected, 100 * (measured / expected - 1));
    EXPECT_NEAR(measured / expected, 1.0, 0.02) << "at " << s << " mm";
    ++checked;
  }
  EXPECT_GE(checked, 5);
  EXPECT_LT(rec.worst_balance, 0.005);
}

TEST(TaperedSuperBeam, ForceRisesFoldAfterFold) {
  const std::vector<ReferenceFold> folds = reference_folds();
  const CrushRecord rec = run(crush_model(kTapered, 1, kLength, "", 200), 200);
  double last = 0;
  int rising = 0;
  for (std::size_t k = 0; k + 1 < folds.size() && folds[k + 1].start_crush <= rec.crush.back();
       ++k) {
    const double mean =
        (rec.energy_at(folds[k + 1].start_crush) - rec.energy_at(folds[k].start_crush)) /
        folds[k].delta_e;
    std::printf("measured: fold %zu mean force %.2f kN (local P_m %.2f kN)\n", k, mean,
                folds[k].mean_force);
    // Each fold's mean within 1 % of its local P_m, and above the fold before it.
    EXPECT_NEAR(mean / folds[k].mean_force, 1.0, 0.01) << "fold " << k;
    if (k >= 1) {
      EXPECT_GT(mean, 1.03 * last) << "fold " << k;
      ++rising;
    }
    last = mean;
  }
  EXPECT_GE(rising, 5);
  // The local law by hand: the narrow end's square folds at P_m(50 x 1.2), the wide one would
  // at a markedly higher force, and the member's folds climb between the two.
  const double narrow = section::analyse(testing::rectangle(50, 50, 1.2), steel(), {}).mean_force;
  const double wide = section::analyse(testing::rectangle(70, 70, 1.6), steel(), {}).mean_force;
  EXPECT_GT(folds.back().mean_force, narrow * 1.2);
  EXPECT_LT(folds.back().mean_force, wide);
}

TEST(TaperedSuperBeam, EqualEndSectionsReproduceThePrismaticMember) {
  for (const std::string trigger : {"", ", trigger: start", ", trigger: end"})
    for (int elements : {1, 3}) {
      const CrushRecord prismatic =
          run(crush_model("section: tube", elements, 300, trigger, 120), 120);
      const CrushRecord tapered = run(
          crush_model("section: tube, section_end: same_tube", elements, 300, trigger, 120), 120);
      std::printf("measured: %d elements%s: energy %.6f J prismatic, %.6f J tapered (%.1e)\n",
                  elements, trigger.c_str(), prismatic.energy.back(), tapered.energy.back(),
                  tapered.energy.back() / prismatic.energy.back() - 1);
      EXPECT_GT(prismatic.crush.back(), 100);
      EXPECT_NEAR(tapered.energy.back() / prismatic.energy.back(), 1.0, 1e-9);
      EXPECT_NEAR(tapered.crush.back() / prismatic.crush.back(), 1.0, 1e-9);
    }
}

// Through compaction as well: once the folds are used up both compact from the force the last
// fold closed on (a taper of equal ends compacted from 4 kN below the prismatic member, whose
// lobe law at a whole number of lobes gave the next lobe's start; a review, session 18).
TEST(TaperedSuperBeam, EqualEndSectionsCompactAsThePrismaticMember) {
  const double end_time = 260;  // 258 mm of the 300 mm member's crush: past its 8 folds
  Simulation prismatic(
      testing::model_from(crush_model("section: tube", 1, 300, "", end_time), "prismatic"));
  Simulation tapered(testing::model_from(
      crush_model("section: tube, section_end: same_tube", 1, 300, "", end_time), "tapered"));
  double worst_force = 0, compacted_force = 0;
  while (prismatic.time() < end_time) {
    prismatic.compute();
    tapered.compute();
    const auto &a = superbeams(prismatic).state[0], &b = superbeams(tapered).state[0];
    worst_force = std::max(worst_force, std::abs(a.forces[0] - b.forces[0]));
    if (a.mode == elements::SuperBeamMode::compacted)
      compacted_force = std::max(compacted_force, std::abs(a.forces[0]));
    prismatic.advance();
    tapered.advance();
  }
  const double internal_a = prismatic.energies().internal, internal_b = tapered.energies().internal;
  std::printf(
      "measured: compacted up to %.1f kN; largest force difference %.2e kN; internal "
      "%.6f against %.6f J\n",
      compacted_force, worst_force, internal_a, internal_b);
  EXPECT_GT(compacted_force, 100);  // the run did compact
  EXPECT_LT(worst_force, 1e-6 * compacted_force);
  EXPECT_NEAR(internal_b / internal_a, 1.0, 1e-9);
}

// A wall with `surface: sections` meets each end of a tapered element with that end's section:
// the wide 70 x 70 end 35.8 mm below the centre line, the narrow 50 x 50 end 25.6 mm (outer
// faces, half the height plus half the wall). Before, both ends reached with the element's
// middle section, 60 x 60 x 1.4: both touched at 9.3 ms.
TEST(TaperedSuperBeam, AWallMeetsEachEndWithItsOwnSection) {
  // One wall per run: once one end is pushed, the element lifts the other.
  auto first_contact = [](int node) {
    const std::string yaml =
        std::string(kSections) +
        "nodes: {1: [0, 0, 0], 2: [250, 0, 0]}\n"
        "members: [{type: superbeam, nodes: [1, 2], section: wide, section_end: narrow, "
        "elements: 1}]\nfixed: [{nodes: [1, 2], dofs: [x, y, rx, ry, rz]}]\n"
        "walls: [{name: floor, point: [0, 0, -40], normal: [0, 0, 1], velocity: [0, 0, 1 m/s], "
        "surface: sections, nodes: [" +
        std::to_string(node) + "]}]\ncontrol: {end_time: 20}\n";
    Simulation sim(testing::model_from(yaml, "tapered wall"));
    while (sim.time() < 20) {
      sim.compute();
      sim.advance();
    }
    return sim.walls()[0].first_contact;
  };
  // The wall moves at 1 mm/ms from 40 mm below the centre line.
  const double wide_reach = 35 + 0.8, narrow_reach = 25 + 0.6;
  const double wide = first_contact(1), narrow = first_contact(2);
  std::printf(
      "measured: first contact %.4f ms (wide end, hand %.4f), %.4f ms (narrow, hand %.4f)\n", wide,
      40 - wide_reach, narrow, 40 - narrow_reach);
  EXPECT_NEAR(wide, 40 - wide_reach, 0.05);
  EXPECT_NEAR(narrow, 40 - narrow_reach, 0.05);
}

TEST(TaperedSuperBeam, SplittingATaperedMemberDoesNotChangeItsEnergy) {
  const CrushRecord one = run(crush_model(kTapered, 1, kLength, "", 200), 200);
  const CrushRecord three = run(crush_model(kTapered, 3, kLength, "", 200), 200);
  for (double s : {40.0, 80.0, 120.0, 160.0}) {
    ASSERT_LT(s, std::min(one.crush.back(), three.crush.back()));
    const double e1 = one.energy_at(s), e3 = three.energy_at(s);
    std::printf("measured: crush %.0f mm: one element %.1f J, three %.1f J (%+.2f %%)\n", s, e1, e3,
                100 * (e3 / e1 - 1));
    EXPECT_NEAR(e3 / e1, 1.0, 0.02) << "at " << s << " mm";
  }
  EXPECT_LT(three.worst_balance, 0.005);
}

TEST(TaperedSuperBeam, TriggerAtTheNarrowEndStartsTheFoldsThereWithoutThePeak) {
  // Triggered at node 2 (the narrow end): the first lobe is shaped like a later one, so the
  // force never reaches the narrow section's first-fold peak (§3.1, §9.5).
  Simulation sim(
      testing::model_from(crush_model(kTapered, 1, kLength, ", trigger: end", 20), "tapered"));
  const auto narrow = section::analyse(testing::rectangle(50, 50, 1.2), steel(), {});
  double peak = 0;
  while (sim.time() < 20) {
    sim.compute();
    peak = std::max(peak, -superbeams(sim).state[0].forces[0]);
    sim.advance();
  }
  std::printf("measured: peak %.2f kN; narrow end's first-fold peak %.2f, later peak %.2f kN\n",
              peak, narrow.peak_force, narrow.later_peak_force);
  EXPECT_LT(peak, 0.5 * (narrow.later_peak_force + narrow.peak_force));
  EXPECT_GT(peak, 0.9 * narrow.later_peak_force);
}

TEST(TaperedSuperBeam, FoldsStartAtTheEndWhoseFirstLobeNeedsTheLeastForce) {
  // Untriggered, the narrow end folds first wherever it is: the member turned round (narrow end
  // at the fixed node 1) absorbs what it does the other way round.
  const CrushRecord narrow_moving = run(crush_model(kTapered, 1, kLength, "", 150), 150);
  const CrushRecord narrow_fixed =
      run(crush_model("section: narrow, section_end: wide", 1, kLength, "", 150), 150);
  for (double s : {50.0, 100.0}) {
    std::printf("measured: crush %.0f mm: narrow end moving %.1f J, fixed %.1f J\n", s,
                narrow_moving.energy_at(s), narrow_fixed.energy_at(s));
    EXPECT_NEAR(narrow_fixed.energy_at(s) / narrow_moving.energy_at(s), 1.0, 0.01);
  }
  // A trigger at the wide end (node 1): its later-lobe peak, 32.9 kN, is below the narrow end's
  // first-fold peak, 60 kN, so the folds start there and the force falls fold after fold.
  const auto narrow = section::analyse(testing::rectangle(50, 50, 1.2), steel(), {});
  const auto wide = section::analyse(testing::rectangle(70, 70, 1.6), steel(), {});
  ASSERT_LT(wide.later_peak_force, narrow.peak_force);
  // Each fold after the first dissipates its own local P_m delta_e, falling fold by fold. (The
  // first, triggered fold falls short as a prismatic member's does: docs/derivations.md §9.5.)
  const std::vector<ReferenceFold> folds = reference_folds(false);
  const CrushRecord rec = run(crush_model(kTapered, 1, kLength, ", trigger: start", 200), 200);
  int checked = 0;
  for (std::size_t k = 0; k + 1 < folds.size() && folds[k + 1].start_crush <= rec.crush.back();
       ++k) {
    const double measured =
        rec.energy_at(folds[k + 1].start_crush) - rec.energy_at(folds[k].start_crush);
    const double expected = folds[k].mean_force * folds[k].delta_e;
    std::printf("measured: from the wide end, fold %zu: %.1f J, local P_m delta_e %.1f J\n", k,
                measured, expected);
    if (k >= 1) {
      EXPECT_NEAR(measured / expected, 1.0, 0.02) << "fold " << k;
      EXPECT_LT(folds[k].mean_force, folds[k - 1].mean_force);
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(TaperedSuperBeam, SingleTaperedElementIsTheMemberOfOneElement) {
  const std::string single =
      std::string(kSections) +
      "nodes: {1: [0, 0, 0], 2: [250, 0, 0]}\n"
      "elements: [{type: superbeam, nodes: [1, 2], section: wide, section_end: narrow}]\n"
      "fixed: [{nodes: [1], dofs: all}, {nodes: all, dofs: [y, z, rx, ry, rz]}]\n"
      "prescribed: [{nodes: [2], velocity: [-1 m/s, ~, ~], curve: [[0, 0], [2, 1], [1000, "
      "1]]}]\ncontrol: {end_time: 150}\n";
  const CrushRecord element = run(single, 150);
  const CrushRecord member = run(crush_model(kTapered, 1, kLength, "", 150), 150);
  std::printf("measured: single element %.6f J, member of one %.6f J\n", element.energy.back(),
              member.energy.back());
  EXPECT_GT(element.crush.back(), 100);
  EXPECT_NEAR(element.energy.back() / member.energy.back(), 1.0, 1e-9);
}

TEST(TaperedSuperBeam, InterpolatedSectionIsLinearInEveryDimension) {
  const section::SectionSpec a = testing::rectangle(50, 40, 1.2),
                             b = testing::rectangle(70, 80, 1.6);
  const section::SectionSpec q = section::interpolate_section(a, b, 0.25);
  EXPECT_NEAR(q.width, 55, 1e-12);
  EXPECT_NEAR(q.height, 50, 1e-12);
  EXPECT_NEAR(q.thickness, 1.3, 1e-12);
  EXPECT_EQ(section::interpolate_section(a, b, 1).width, 70);
  // Equal ends: the section itself, to the bit, anywhere along the member.
  const section::SectionSpec same = section::interpolate_section(a, a, 0.3);
  EXPECT_EQ(same.width, a.width);
  EXPECT_EQ(same.thickness, a.thickness);
  // A hat's plate thickness left out at one end is that end's wall thickness.
  section::SectionSpec h1, h2;
  h1.shape = section::Shape::hat;
  h1.width = 60;
  h1.height = 50;
  h1.flange = 15;
  h1.thickness = 1.0;
  h2 = h1;
  h2.thickness = 2.0;
  h2.plate_thickness = 3.0;
  EXPECT_NEAR(section::interpolate_section(h1, h2, 0.5).plate_thickness, 2.0, 1e-12);
}

TEST(TaperedSuperBeam, EndsOfAnotherTopologyAreRefused) {
  const section::SectionSpec two = testing::multicell(80, 40, 1.5, 2, 1);
  const section::SectionSpec three = testing::multicell(80, 40, 1.5, 3, 1);
  EXPECT_NE(section::topology_difference(two, three).find("cells"), std::string::npos);
  EXPECT_EQ(section::topology_difference(two, two), "");
  EXPECT_EQ(section::topology_difference(testing::rectangle(50, 50, 1.2),
                                         testing::rectangle(70, 60, 2.0)),
            "");
  EXPECT_NE(section::topology_difference(testing::rectangle(50, 50, 1.2), testing::circle(60, 1.2))
                .find("rectangle and circle"),
            std::string::npos);
}

TEST(TaperedSuperBeam, EndSectionOfAnotherMaterialIsAnInputError) {
  const std::string yaml =
      "materials: {a: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa},\n"
      "            b: {E: 210 GPa, density: 7850 kg/m^3, yield: 350 MPa}}\n"
      "sections:\n"
      "  s1: {shape: rectangle, width: 50, height: 50, thickness: 1.2, material: a}\n"
      "  s2: {shape: rectangle, width: 70, height: 70, thickness: 1.6, material: b}\n"
      "nodes: {1: [0, 0, 0], 2: [250, 0, 0]}\n"
      "elements: [{type: superbeam, nodes: [1, 2], section: s1, section_end: s2}]\n"
      "control: {end_time: 1}\n";
  try {
    testing::model_from(yaml, "tbad_material");
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(e.what().find("elements[0].section_end"), std::string::npos) << e.what();
    EXPECT_NE(e.what().find("one material"), std::string::npos) << e.what();
  }
}

TEST(TaperedSuperBeam, EndSectionsOfAnotherShapeAreAnInputError) {
  try {
    testing::model_from(crush_model("section: tube, section_end: round", 1, 300, "", 1), "tbad");
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("members[0].section_end"), std::string::npos) << what;
    EXPECT_NE(what.find("rectangle and circle"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace macrocrash
