// The channel frequency class (CFC) filter of crash-test practice, SAE J211/1 (1995) Appendix C
// and ISO 6487: a second-order Butterworth low-pass run forward and then backward over the
// record, so that the whole is a phaseless four-pole filter (docs/derivations.md §13). Crash
// pulses and wall forces are read through CFC 60 (3 dB at 100 Hz).
#pragma once

#include <vector>

namespace macrocrash {

// The class crash tests read wall forces and crash pulses through.
inline constexpr double kCrashTestCfc = 60;

// The record filtered with class `cfc` (60, 180, 600, 1000), sampled every `interval_s`
// seconds. Each pass starts from the record's end value held (a signal at rest before it starts
// stays at rest). Requires at least the standard's sampling rate, ten times the class
// (`cfc_sampling_is_enough`).
std::vector<double> cfc_filter(const std::vector<double>& record, double interval_s, double cfc);
bool cfc_sampling_is_enough(double interval_s, double cfc);

// For records at a run's history rows (`time` in ms, spaced by up to a step around their mean):
// the mean rate of a cumulative quantity over each row's interval (its change over the
// interval's length, 0 at the first row: a wall's mean force from its impulse, a deceleration
// from a velocity), and a record filtered with class `cfc` at the rows' mean spacing, empty
// when there are fewer than three rows or they are too far apart for the class.
std::vector<double> interval_rates(const std::vector<double>& time,
                                   const std::vector<double>& cumulative);
std::vector<double> cfc_filter_rows(const std::vector<double>& time_ms,
                                    const std::vector<double>& record, double cfc);

}  // namespace macrocrash
