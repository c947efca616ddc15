#!/usr/bin/env bash
# Installs what is missing, builds the release configuration and runs the main job: the
# mid-size car of examples/frontal-crash into the full-width rigid wall at 56 km/h. Prints the
# crash-pulse figures and the energy balance, and writes the crash report
# (frontal-crash-results/report.html, one self-contained file).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target macrocrash
bin=./build/release/src/macrocrash/macrocrash
out=frontal-crash-results
"$bin" run examples/frontal-crash/full-frontal.yaml -o "$out" "$@"
echo
python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
c = s["crash"]
def f(x, fmt):
    return "n/a" if x is None else format(x, fmt)
rows = [
    ("pulse taken from", c["body"] if c["body"] != "cg" else "the car's centre of gravity"),
    ("impact speed", f(c["initial_velocity_m_per_s"] * 3.6, ".1f") + " km/h"),
    ("dynamic crush", f(c["dynamic_crush_mm"], ".0f") + " mm at " + f(c["time_of_dynamic_crush_ms"], ".1f") + " ms"),
    ("time to zero velocity", f(c["time_to_zero_velocity_ms"], ".1f") + " ms"),
    ("rebound velocity", f(c["rebound_velocity_m_per_s"], ".2f") + " m/s"),
    ("peak deceleration, CFC 60", f(c["peak_deceleration_cfc60_g"], ".1f") + " g"),
    ("peak deceleration, raw", f(c["peak_deceleration_g"], ".1f") + " g"),
    ("mean deceleration", f(c["mean_deceleration_g"], ".1f") + " g"),
    ("occupant load criterion (OLC)", f(c["olc_g"], ".1f") + " g"),
    ("energy balance error (largest)", f(100 * s["max_energy_balance_error"], ".2f") + " %"),
]
print("crash pulse (summary.json: crash)")
for k, v in rows:
    print(f"  {k:<32} {v}")
PY
"$bin" report "$out" -o "$out/report.html"
