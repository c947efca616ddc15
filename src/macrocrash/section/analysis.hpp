// Axial crush analysis of a cross-section: the common fold length and mean crushing force from
// the Superfolding Elements (or the circular-tube solutions), the instantaneous force-crush
// curve, strain-rate enhancement, the stop distance of a striking mass, and the design checks.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "macrocrash/material/material.hpp"
#include "macrocrash/section/geometry.hpp"
#include "macrocrash/section/superfolding.hpp"

namespace macrocrash::section {

// Constants of the folding laws that the mechanism leaves open, each with a physical meaning and
// shared by every section (docs/derivations.md §12). They are calibrated on the public
// references by `macrocrash validate --calibrate`, which writes data/folding_constants.json;
// the build compiles that file in.
struct FoldingConstants {
  // Height a compacted fold adds to the stack, in wall thicknesses: kappa = 1 - n t / 2H (§2.7).
  double stack_thicknesses_per_fold = 0;
  // Energy a fold dissipates relative to the rigid-plastic Superfolding mechanism (§2.9).
  double fold_energy_factor = 1;
  // Fold angle (rad) from which a lobe after the first starts, the fold below having already
  // turned its hinge lines (§3.1); 0: every lobe starts like the first.
  double later_lobe_start_angle = 0;
};
// The constants compiled in from data/folding_constants.json.
FoldingConstants calibrated_folding_constants();

struct AnalysisOptions {
  std::optional<double> crush;     // mm
  std::optional<double> velocity;  // m/s (= mm/ms)
  std::optional<double> mass;      // kg
  std::optional<double> length;    // member length, mm (global buckling checks)
  int curve_points = 0;  // evenly spaced points of the force-crush curve, 0: no curve; two more
                         // at each lobe start, where the force jumps
  FoldingConstants folding = calibrated_folding_constants();
};

struct Finding {
  std::string severity;  // error | warning | info
  std::string where;
  std::string message;
  std::string fix;
};

struct ElementResult {
  int node = -1;
  double y = 0, z = 0;              // position of the corner / junction, mm
  std::string kind;                 // corner | T-junction | cross-junction | junction
  std::vector<double> angles_deg;   // central angle of each sector
  std::vector<double> arm_lengths;  // mm
  std::vector<double> thickness;    // mm, per arm
  double H = 0;                     // fold half-length, mm
  double r = 0;                     // rolling radius, mm (0 when no sector rolls)
  std::string mode;                 // asymmetric | symmetric | mixed
  double mean_force = 0;            // kN, this element's share of the section force
};

// One wall of the graph as the report numbers it (id = index + 1, the number findings use).
struct WallResult {
  int id = 0;
  double y0 = 0, z0 = 0, y1 = 0, z1 = 0;  // ends, mm
  double length = 0;                      // mm
  double thickness = 0;                   // mm, all plies (mean over joined pieces)
  int plies = 1;
  std::string role;        // outer | web (between two cells) | flange (free edge) | open
  std::string first_lobe;  // in | out: how an outer or open wall folds in the first lobe
};

struct CurvePoint {
  double crush = 0, force = 0, energy = 0;  // mm, kN, J
};

struct CrushResult {
  double distance = 0;  // mm
  double lobes = 0;     // folds started over the distance
  double energy = 0;    // J
  double sea = 0;       // J/kg
  double crush_force_efficiency = 0;
};

// A striking mass against a member of given length (design-checks.md rule 5c).
struct StrokeCheck {
  double useful_stroke = 0;      // mm, kappa L: the crush the folds can take before compacting
  double kinetic_energy = 0;     // J, of the striker
  bool bottoms_out = false;      // the kinetic energy exceeds what the useful stroke absorbs
  double absorbable_energy = 0;  // J absorbed over the useful stroke (set when it bottoms out)
};

struct SectionResult {
  std::string name;
  std::string shape;
  std::string folding_model;  // which solution gave the mean force
  double flow_stress = 0;     // GPa
  std::string flow_stress_origin;
  double representative_strain = 0;
  double static_mean_force = 0;  // kN
  double dynamic_factor = 1;
  double mean_force = 0;                // kN (dynamic when a velocity is given)
  double fold_half_length = 0;          // H, mm
  double fold_length = 0;               // 2H, mm
  double effective_crush_ratio = 0;     // kappa = delta_e / 2H
  double stack_height_per_fold = 0;     // mm, what a compacted fold adds to the stack (§2.7)
  double effective_crush_per_lobe = 0;  // mm
  double peak_force = 0;                // kN, first-fold peak (at least the mean force)
  double later_peak_force = 0;          // kN, the peak of every lobe after the first (§3.1)
  double squash_load = 0;               // kN, area x flow stress: the bound of the mean force
  double folding_mechanism_force = 0;   // kN, the folding mechanism's mean force, uncapped
  double area = 0;                      // mm^2
  double perimeter = 0;                 // mm
  double mass_per_length = 0;           // kg/mm
  double strain_rate = 0;               // 1/ms, characteristic fold strain rate
  double strain_rate_per_velocity = 0;  // 1/mm: fold strain rate per unit crushing speed
  double euler_load = 0;                // kN, when a length is given
  double critical_length = 0;           // mm
  std::vector<WallResult> walls;
  std::vector<ElementResult> sfe;
  std::vector<Finding> findings;
  std::optional<CrushResult> crush;
  // mm: crush that stops the striker, on a member long enough for it (see stroke_check)
  std::optional<double> stop_distance;
  std::optional<StrokeCheck> stroke_check;  // with a striker and a member length
  std::vector<CurvePoint> curve;

  // Energies of one complete fold by mechanism (J), used by the curve and by macro elements.
  double fold_energy_hinges = 0, fold_energy_rolling = 0, fold_energy_extension = 0;
  // Shape of each lobe's force: capped at the peak up to this fold angle, then scaled; the
  // first lobe, and the lobes after it (capped at later_peak_force).
  double lobe_force_scale = 1, lobe_cap_angle = 0;
  double later_lobe_force_scale = 1, later_lobe_cap_angle = 0;
  // What static_crush_response integrates per lobe, computed once by analyse() (a SuperBeam
  // asks for it at every step): the energy under the cap and of the whole lobe, for the first
  // lobe [0] and a later one [1]. A result built by hand leaves them unset and they are
  // computed on each call.
  struct LobeEnergy {
    double cap = 0, lobe = 0;
    bool set = false;
  };
  std::array<LobeEnergy, 2> lobe_energy{};
};

// Analyses a section; throws GeometryError for geometry that cannot fold.
SectionResult analyse(const SectionSpec& spec, const material::Material& mat,
                      const AnalysisOptions& options);

// The fold half-length H of a non-circular section alone, without its forces: the design
// checks solve their fixes on the changed section with it, since H follows the geometry a fix
// changes. Throws GeometryError as analyse() does.
double fold_half_length(const SectionSpec& spec, const FoldingConstants& folding);

// Instantaneous crushing force (kN) and absorbed energy (J) at crush `delta` (mm), for the
// static material (multiply by a rate factor for dynamic use).
struct ForceEnergy {
  double force = 0, energy = 0;
};
// `triggered`: a trigger dent has started the first fold, so the first lobe is shaped like the
// later ones (docs/derivations.md §3.1) and still dissipates P_m delta_e.
ForceEnergy static_crush_response(const SectionResult& r, double delta, bool triggered = false);
// The static force at the end of a later lobe, where its fold has closed (a = pi/2): the force
// a member's folds leave when they are all used up and the stack compacts instead of forming
// the next lobe (static_crush_response at a whole number of lobes gives that next lobe's start).
double later_lobe_end_force(const SectionResult& r);

}  // namespace macrocrash::section
