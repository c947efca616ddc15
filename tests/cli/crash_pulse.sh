#!/usr/bin/env bash
# The crash pulse of `macrocrash run` (issue 12: summary.json `crash`, the history's crash_*
# columns) against hand calculations. A 100 kg sled (a rigid body) at v0 = 10 m/s runs into a
# rigid wall through a crusher that holds F = 50 kN from 0.01 mm of crush on (a spring, its
# front end a 0.01 kg mass that the wall stops at once). The sled slows down at
#   F / m = 500 m/s^2 = 50.986 g,
# stands after m v0 / F = 20 ms, having crushed m v0^2 / (2 F) = 100 mm, and springs back with
# the crusher's elastic energy F^2 / (2 k) = 0.25 J (unloading at k = 5000 kN/mm, its slope):
#   rebound v_r = F / sqrt(k m) = 0.0707 m/s.
# Its mean deceleration to rest is v0 / 20 ms = 50.986 g. OLC (docs/derivations.md §17): free
# flight to t1 = sqrt(2 * 65 mm / (0.5 mm/ms^2)) = 16.125 ms, the sled at s1 = v0 t1 - 65 =
# 96.245 mm; the sled at rest from ts = 20 ms at s = 100 mm, then backwards at v_r; the
# occupant meets -v_r at t2 = t1 + tau having led by 235 mm more:
#   0.5 (v0 - v_r) tau - (100 - v_r (t2 - ts) - s1) = 235
#   tau = (235 + 100 - s1 + v_r (ts - t1)) / (0.5 (v0 + v_r)) = 47.470 ms,
#   OLC = (v0 + v_r) / tau = 0.21215 mm/ms^2 = 21.633 g.
# The whole model's centre of mass (`cg`, the default) carries the 0.01 kg as well: the same
# figures within 1e-4. A model without walls or barriers has no crash block.
#
# usage: crash_pulse.sh MACROCRASH_BINARY
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
BIN=$(abspath "$1")
make_work crash-pulse 60

model() {  # model WALLS OUTPUT_EXTRA
  cat <<YAML
title: sled into a wall through a 50 kN crusher
nodes: {1: [0, 0, 0], 2: [500, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 0.01 kg}
  - {id: 2, type: spring, nodes: [1, 2], direction: [1, 0, 0],
     curve: [[-1000 mm, -50 kN], [-0.01 mm, -50 kN], [0, 0]]}
rigid_bodies:
  - {name: sled, nodes: [2], mass: 100 kg, inertia: [1000, 1000, 1000]}
fixed: [{nodes: [1], dofs: [y, z, rx, ry, rz]}]
initial_velocity:
  - {nodes: [1, 2], velocity: [-10 m/s, 0, 0]}
$1
control: {end_time: 80 ms}
output: {history_interval: 0.1 ms$2}
YAML
}
WALL='walls: [{name: wall, point: [0, 0, 0], normal: [1, 0, 0]}]'
model "$WALL" ", crash_body: sled" >"$WORK/sled.yaml"
model "$WALL" "" >"$WORK/cg.yaml"
model "" "" >"$WORK/free.yaml"

# A sled that starts with its front on the wall (a run that starts in contact): the wall
# stops it within the first step, an impulse m v0 = 1000 N s at t = 0. The pulse starts from
# v0 = 10 m/s (not from halfway through that impulse), and the deceleration carries all of it
# (sum a dt = v0 exactly). The phaseless CFC 60 filter spreads the first interval's impulse
# symmetrically in time, so of its area at least half (the part after the interval's middle)
# stays within the record: between 500 and 1000 N s (it was 0 when row 0 already held it).
cat >"$WORK/onwall.yaml" <<'YAML'
title: a sled that starts on the wall
nodes: {1: [0, 0, 0], 2: [500, 0, 0]}
rigid_bodies:
  - {name: sled, nodes: [1, 2], mass: 100 kg, inertia: [1000, 1000, 1000]}
initial_velocity: [{nodes: [1, 2], velocity: [-10 m/s, 0, 0]}]
walls: [{name: wall, point: [0, 0, 0], normal: [1, 0, 0]}]
control: {end_time: 5 ms, max_dt: 0.01}
output: {history_interval: 0.1 ms, crash_body: sled}
YAML

for case in sled cg free onwall; do
  run_in "$WORK" run "$case.yaml" -o "out-$case" --quiet
  if [ "$rc" -ne 0 ]; then fail "run ($case)" "rc $rc: $(snippet "$err")"; continue; fi
  relay "check ($case)" /usr/bin/env python3 - "$WORK/out-$case" "$case" <<'PY'
import csv, json, math, sys
d, case = sys.argv[1], sys.argv[2]
s = json.load(open(d + "/summary.json"))
rows = list(csv.DictReader(open(d + "/history.csv")))
cols = ["crash_displacement_mm", "crash_velocity_m_per_s", "crash_deceleration_g",
        "crash_deceleration_cfc60_g"]
def check(name, good, why):
    print(f"ok {name}" if good else f"FAIL {name}: {why}")
def near(name, got, want, tol):
    check(f"{case} {name}", got is not None and abs(got - want) <= tol,
          f"{got} vs {want} (tolerance {tol})")
if case == "onwall":
    c = s["crash"]
    near("initial velocity", c["initial_velocity_m_per_s"], 10.0, 1e-9)
    near("history velocity at 0 ms", float(rows[0]["crash_velocity_m_per_s"]), 10.0, 1e-9)
    t = [float(r["time_ms"]) for r in rows]
    area = lambda col: sum(float(rows[i][col]) * (t[i] - t[i - 1]) for i in range(1, len(rows)))
    near("wall impulse", s["walls"]["wall"]["impulse_N_s"], 1000.0, 1e-6)
    near("deceleration's area (m/s)", area("crash_deceleration_g") * 9.80665e-3, 10.0, 1e-6)
    f = area("wall_wall_force_cfc60_kN")
    check("onwall filtered wall force keeps at least half the t = 0 impulse", 500 <= f <= 1000, f"{f} N s")
    g = area("crash_deceleration_cfc60_g") * 9.80665e-3
    check("onwall filtered deceleration keeps at least half of v0", 5 <= g <= 10, f"{g} m/s")
    sys.exit(0)
if case == "free":
    check("no crash block without walls", "crash" not in s, f"crash: {s.get('crash')}")
    check("no crash columns without walls", not any(c in rows[0] for c in cols), str(list(rows[0])))
    sys.exit(0)
c = s.get("crash")
check(f"{case} crash block", isinstance(c, dict), f"summary has no crash block: {list(s)}")
if not isinstance(c, dict):
    sys.exit(0)
keys = ["body", "dynamic_crush_mm", "time_of_dynamic_crush_ms", "time_to_zero_velocity_ms",
        "rebound_velocity_m_per_s", "peak_deceleration_g", "peak_deceleration_cfc60_g",
        "mean_deceleration_g", "olc_g"]
check(f"{case} crash keys", all(k in c for k in keys), f"missing {[k for k in keys if k not in c]}")
check(f"{case} crash columns", all(k in rows[0] for k in cols), f"missing {[k for k in cols if k not in rows[0]]}")
g0 = 9.80665
a = 50e3 / 100 / g0  # F / m in g: 50.986
check(f"{case} body", c["body"] == case, c["body"])
near("dynamic crush (m v0^2 / 2F)", c["dynamic_crush_mm"], 100.0, 0.2)
near("time of dynamic crush (m v0 / F)", c["time_of_dynamic_crush_ms"], 20.0, 0.1)
near("time to zero velocity (m v0 / F)", c["time_to_zero_velocity_ms"], 20.0, 0.1)
near("mean deceleration (F / m)", c["mean_deceleration_g"], a, 0.005 * a)
if case == "sled":
    near("direction x", c["direction"][0], -1.0, 1e-12)
    near("initial velocity", c["initial_velocity_m_per_s"], 10.0, 1e-9)
    near("rebound (F / sqrt(k m))", c["rebound_velocity_m_per_s"], 50e3 / math.sqrt(5e9 * 100), 0.005)
    near("peak deceleration (F / m)", c["peak_deceleration_g"], a, 0.005 * a)
    p = c["peak_deceleration_cfc60_g"]
    check("sled peak CFC 60 deceleration within 15 % above F / m", p is not None and a * 0.995 <= p <= 1.15 * a, f"{p} vs {a}")
    near("OLC (hand value)", c["olc_g"], 21.633, 0.005 * 21.633)
    at = lambda t: min(rows, key=lambda r: abs(float(r["time_ms"]) - t))
    r0, r10, r20 = at(0), at(10), at(20)
    near("history velocity at 0 ms", float(r0["crash_velocity_m_per_s"]), 10.0, 1e-9)
    near("history velocity at 10 ms (v0 - F t / m)", float(r10["crash_velocity_m_per_s"]), 5.0, 0.01)
    near("history displacement at 10 ms (v0 t - F t^2 / 2m)", float(r10["crash_displacement_mm"]), 75.0, 0.05)
    near("history displacement at 20 ms", float(r20["crash_displacement_mm"]), 100.0, 0.2)
    near("history deceleration at 10 ms", float(r10["crash_deceleration_g"]), a, 0.005 * a)
    near("history CFC 60 deceleration at 10 ms", float(r10["crash_deceleration_cfc60_g"]), a, 0.01 * a)
    near("history deceleration at 40 ms (at rest)", float(at(40)["crash_deceleration_g"]), 0.0, 0.01)
PY
done

# A wall moving at 10 m/s strikes a 100 kg sled at rest through a 1 kN/mm spring 1 mm ahead of
# it: read in the wall's frame (frame_velocity_m_per_s), the sled comes at the wall at 10 m/s
# and the wall's push is its deceleration, the half sine of omega = sqrt(k/m) = 100 rad/s: peak
# v0 omega = 101.97 g, 1 + v0/omega = 101 mm of crush, at rest against the wall at 0.1 + pi/2
# / omega = 15.808 ms, leaving at 10 m/s, and the OLC of the same pulse from a fixed wall. (In
# the ground's frame its travel was the crush, 684 mm, and the push a negative deceleration.)
# A rigid sled with no element at all 20 mm short of a kinematic wall at 10 m/s: nothing sets a
# step, and a thousand steps resolve the stop at 2 ms (at a tenth of the run, 8 ms steps, it
# was 16 ms).
cat >"$WORK/movingwall.yaml" <<'YAML'
nodes: {1: [0, 0, 0], 2: [500, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 0.01 kg}
  - {id: 2, type: spring, nodes: [1, 2], direction: [1, 0, 0], stiffness: 1 kN/mm}
rigid_bodies: [{name: sled, nodes: [2], mass: 100 kg, inertia: [1000, 1000, 1000]}]
fixed: [{nodes: [1], dofs: [y, z, rx, ry, rz]}]
walls:
  - {name: ram, point: [-1, 0, 0], normal: [1, 0, 0], velocity: [10 m/s, 0, 0], nodes: [1]}
  - {name: floor, point: [0, 0, -10], normal: [0, 0, 1]}
control: {end_time: 50 ms, max_dt: 0.005}
output: {history_interval: 0.1 ms, crash_body: sled}
YAML
cat >"$WORK/noelement.yaml" <<'YAML'
nodes: {1: [20, 0, 0], 2: [520, 0, 0]}
rigid_bodies: [{name: sled, nodes: [1, 2], mass: 100 kg, inertia: [1000, 1000, 1000]}]
initial_velocity: [{nodes: [1, 2], velocity: [-10 m/s, 0, 0]}]
walls: [{name: wall, point: [0, 0, 0], normal: [1, 0, 0]}]
control: {end_time: 80 ms}
output: {crash_body: sled}
YAML
for case in movingwall noelement; do
  run_in "$WORK" run "$case.yaml" -o "out-$case" --quiet
  if [ "$rc" -ne 0 ]; then fail "run ($case)" "rc $rc: $(snippet "$err")"; continue; fi
  relay "check ($case)" /usr/bin/env python3 - "$WORK/out-$case" "$case" <<'PY'
import json, math, sys
d, case = sys.argv[1], sys.argv[2]
s = json.load(open(d + "/summary.json"))
c = s["crash"]
def check(name, good, why):
    print(f"ok {case} {name}" if good else f"FAIL {case} {name}: {why}")
def near(name, got, want, tol):
    check(name, got is not None and abs(got - want) <= tol, f"{got} vs {want} (tolerance {tol})")
if case == "movingwall":
    peak = 10 * 100 / 9.80665  # v0 omega in g
    near("frame is the wall's", c["frame_velocity_m_per_s"][0], 10.0, 1e-12)
    near("direction towards the wall", c["direction"][0], -1.0, 1e-12)
    near("initial velocity", c["initial_velocity_m_per_s"], 10.0, 1e-9)
    near("dynamic crush (1 + v0 / omega)", c["dynamic_crush_mm"], 101.0, 0.005 * 101)
    near("peak deceleration (v0 omega)", c["peak_deceleration_g"], peak, 0.005 * peak)
    near("time to zero velocity (0.1 + pi / 2 omega)", c["time_to_zero_velocity_ms"], 0.1 + math.pi / 0.2, 0.11)
    near("rebound velocity", c["rebound_velocity_m_per_s"], 10.0, 0.01)
    check("OLC given", c["olc_g"] is not None and c["olc_g"] > 0, c["olc_g"])
else:
    dt = s["dt_ms"]
    near("step: a thousandth of the run", dt, 0.08, 1e-12)
    near("time to zero velocity (20 mm at 10 m/s)", c["time_to_zero_velocity_ms"], 2.0, dt + 1e-9)
    near("dynamic crush", c["dynamic_crush_mm"], 20.0, 1e-6)
PY
done
finish
