// The Occupant Load Criterion (OLC) of a vehicle's crash pulse (Kübler, Gargallo, Elsäßer,
// "Characterization and evaluation of frontal crash pulses with respect to occupant safety",
// Airbag 2008; Euro NCAP Technical Bulletin TB 027, the MPDB assessment): a virtual occupant
// flies on at the initial velocity until it has moved 65 mm relative to the vehicle, then
// slows down at one constant rate, the OLC, that brings it to the vehicle's velocity exactly
// when it has moved 235 mm more (300 mm in all). docs/derivations.md §17.
#pragma once

#include <optional>
#include <vector>

namespace macrocrash {

inline constexpr double kStandardGravity = 9.80665;  // g0, m/s^2

// The OLC in g of the velocity record `velocity` (m/s = mm/ms, along the direction of travel)
// at the times `time` (ms, increasing), the velocity taken linear between samples. The free
// flight starts at time[0] at velocity[0]. Empty when the occupant never gets 65 mm ahead of
// the vehicle, or never meets its velocity after 300 mm, within the record (or the record
// starts at rest or has fewer than two samples).
std::optional<double> occupant_load_criterion(const std::vector<double>& time,
                                              const std::vector<double>& velocity);

}  // namespace macrocrash
