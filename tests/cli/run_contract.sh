#!/usr/bin/env bash
# Output contract of `macrocrash run`: summary.json keys and values, history.csv columns and
# rows, byte-identical results for --threads 1 and 2, the default output directory, and the
# exit code 3 of a run that goes unstable or whose stable step is below control.min_dt.
#
# usage: run_contract.sh MACROCRASH_BINARY
#
# Prints "ok NAME" or "FAIL NAME: why" per check and a last line "N passed, M failed"; exits
# non-zero when any check failed. Needs bash and python3 (standard library only).
set -u

if [ $# -ne 1 ]; then
  echo "usage: $0 MACROCRASH_BINARY" >&2
  exit 2
fi

. "$(dirname "$0")/lib.sh"

require_executable "$1"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=$(command -v python3 2>/dev/null) || PY=""
if [ -z "$PY" ]; then
  fail setup "python3 is not available"
  finish
fi
BIN=$(abspath "$1")

make_work run-contract 60

# run NAME ARGS...: runs the binary in $WORK; stdout/stderr in $WORK/NAME.out/.err; sets rc.
run() {
  local name=$1
  shift
  (cd "$WORK" && "${TIMEOUT[@]}" "$BIN" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" </dev/null)
  rc=$?
}

# model_head TITLE [STEEL]: the start of a model file: TITLE, the material steel (STEEL, or else
# E, density and yield only) and the section bar, a 10 mm square. The rest follows on stdin.
model_head() {
  cat <<YAML
title: $1
materials:
  steel: {${2:-E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
YAML
  cat
}

# The contract model: a cantilever (a member of 10 beams and a tube beam), a spring to a tip
# mass that hits a wall, a tip force, gravity and damping. Runs in well under a second. The
# history interval is below the time step, so every step is a history row.
MODEL="$WORK/model.yaml"
model_head "run contract" \
  "E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa, hardening_modulus: 0 MPa" \
  >"$MODEL" <<'YAML'
  tube: {shape: rectangle, width: 54 mm, height: 54 mm, thickness: 1.4 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [1000, 0, 0], 3: [1100, 0, 0], 4: [1200, 0, 0]}
members:
  - {nodes: [1, 2], type: beam, section: bar, elements: 10, orientation: [0, 0, 1]}
elements:
  - {type: beam, nodes: [2, 3], section: tube, orientation: [0, 0, 1]}
  - {type: spring, nodes: [3, 4], direction: [1, 0, 0], curve: [[0 mm, 0 kN], [10 mm, 5 kN]], unloading: elastic, damping: 0 kN*ms/mm}
  - {type: mass, node: 4, mass: 10 kg, inertia: [1e4, 1e4, 1e4]}
fixed: [{nodes: [1], dofs: all}]
loads: [{node: 2, force: [0, -0.05 kN, 0], ramp: 1 ms}]
initial_velocity: [{nodes: [4], velocity: [5 m/s, 0, 0]}]
walls: [{name: stop, point: [1205, 0, 0], normal: [-1, 0, 0], friction: 0.2}]
gravity: [0, 0, -9.81 m/s^2]
control: {end_time: 4 ms, dt_scale: 0.9, damping: 0.01 /ms}
output: {history_interval: 0.001 ms, state_interval: 1 ms, nodes: [1, 2, 4], elements: [1, 11, 12]}
YAML
# What the checker is told about the model: end time, output nodes, fixed node, beams, walls.
MODEL_FACTS='{"end_time": 4, "nodes": [1, 2, 4], "fixed": 1, "beams": [1, 11], "walls": ["stop"]}'

# Larger than one element chunk (256) and one node chunk (1024), so that --threads 2 really
# splits the loops: a long bar dropped onto a floor with friction.
BIG="$WORK/big.yaml"
model_head "threads determinism" \
  "E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa, hardening_modulus: 1 GPa" \
  >"$BIG" <<'YAML'
nodes: {1: [0, 0, 0], 2: [11000, 0, 0], 3: [11000, 0, 500]}
members:
  - {nodes: [1, 2], type: beam, section: bar, elements: 1100, orientation: [0, 0, 1]}
  - {nodes: [2, 3], type: beam, section: bar, elements: 50, orientation: [1, 0, 0]}
fixed: [{nodes: [1], dofs: all}]
loads: [{node: 3, force: [0, 1 kN, 0], ramp: 0.1 ms}]
initial_velocity: [{nodes: all, velocity: [0, 0, -20 m/s]}]
walls: [{name: floor, point: [0, 0, -0.5], normal: [0, 0, 1], friction: 0.3}]
gravity: [0, 0, -9.81 m/s^2]
control: {end_time: 0.5 ms}
output: {history_interval: 0.01 ms, nodes: [1, 2, 3], elements: [1, 600, 1120]}
YAML

# 1. A quiet run: exit 0, nothing on stdout or stderr, the three outputs.
run quiet run "$MODEL" -o out --quiet
if [ "$rc" -ne 0 ]; then
  fail quiet-run "exit code $rc, stderr: $(snippet "$WORK/quiet.err")"
  finish
elif [ -s "$WORK/quiet.out" ] || [ -s "$WORK/quiet.err" ]; then
  fail quiet-run "--quiet printed: $(snippet "$WORK/quiet.out") / $(snippet "$WORK/quiet.err")"
else
  ok quiet-run
fi
for f in summary.json history.csv states.pvd; do
  if [ -s "$WORK/out/$f" ]; then ok "output-$f"; else fail "output-$f" "out/$f is missing or empty"; fi
done

# 2. summary.json and history.csv.
check_outputs() {
  "$PY" - "$WORK/out" "$MODEL_FACTS" <<'PY'
import csv, json, math, sys

out, facts = sys.argv[1], json.loads(sys.argv[2])


def check(name, cond, why=""):
    print(f"ok {name}" if cond else f"FAIL {name}: {why}")


def num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def all_finite(v):
    if isinstance(v, dict):
        return all(all_finite(x) for x in v.values())
    if isinstance(v, list):
        return all(all_finite(x) for x in v)
    return not num(v) or math.isfinite(v)


def close(a, b, rel=1e-8, floor=1e-12):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + floor


try:
    s = json.load(open(f"{out}/summary.json"))
except Exception as e:  # noqa: BLE001 - any failure to read is the finding
    check("summary-json", False, f"cannot read summary.json: {e}")
    sys.exit(0)
check("summary-json", isinstance(s, dict), "the top level is not an object")
missing = [k for k in ("end_time_ms", "steps", "dt_min_ms", "wall_time_s",
                       "energy_balance_error", "added_mass_kg") if not num(s.get(k))]
check("summary-scalars", not missing, f"missing or not numbers: {missing}")
check("summary-status", s.get("status") == "completed", f"status is {s.get('status')!r}")
e = s.get("energy_J", {})
missing = [k for k in ("kinetic", "internal", "external_work", "wall", "damping", "added_mass")
           if not num(e.get(k))]
check("summary-energy", isinstance(e, dict) and not missing, f"energy_J lacks {missing}")
check("summary-finite", all_finite(s), "a number in summary.json is not finite")
nodes = s.get("nodes", {})
for n in facts["nodes"]:
    v = nodes.get(str(n), {})
    bad = [k for k in ("displacement_mm", "rotation_deg", "velocity_m_per_s", "reaction_kN")
           if not (isinstance(v.get(k), list) and len(v[k]) == 3 and all(num(x) for x in v[k]))]
    check(f"summary-node-{n}", not bad, f"nodes.{n} lacks three numbers for {bad}")
walls = s.get("walls", {})
for w in facts["walls"]:
    v = walls.get(w, {})
    bad = [k for k in ("peak_force_kN", "mean_force_kN", "impulse_N_s") if not num(v.get(k))]
    check(f"summary-wall-{w}", not bad, f"walls.{w} lacks {bad}")
if not all(num(s.get(k)) for k in ("end_time_ms", "dt_min_ms", "steps")):
    sys.exit(0)
T, dt = facts["end_time"], s["dt_min_ms"]
check("summary-end-time", abs(s["end_time_ms"] - T) <= dt + 1e-12,
      f"end_time_ms {s['end_time_ms']} is not within one step ({dt}) of {T}")
check("summary-steps", s["steps"] > 0 and abs(s["steps"] * dt - s["end_time_ms"]) <= 2 * dt,
      f"{s['steps']} steps of {dt} ms do not make {s['end_time_ms']} ms")
check("summary-energy-balance", num(s["energy_balance_error"]) and s["energy_balance_error"] < 0.01,
      f"energy_balance_error {s['energy_balance_error']}")
fixed = nodes.get(str(facts["fixed"]), {})
r = fixed.get("reaction_kN", [0, 0, 0])
check("fixed-node-reaction", math.sqrt(sum(x * x for x in r)) > 1e-6,
      f"reaction of the loaded structure's fixed node {facts['fixed']} is {r}")
moved = [k for k in ("displacement_mm", "rotation_deg", "velocity_m_per_s")
         if any(x != 0 for x in fixed.get(k, [1]))]
check("fixed-node-still", not moved, f"fixed node {facts['fixed']} has non-zero {moved}")
w = walls.get(facts["walls"][0], {})
if all(num(w.get(k)) for k in ("peak_force_kN", "mean_force_kN", "impulse_N_s")):
    check("wall-contact", w["peak_force_kN"] > 0 and w["impulse_N_s"] > 0 and
          0 < w["mean_force_kN"] <= w["peak_force_kN"],
          f"the mass hits the wall but peak/mean/impulse are {w['peak_force_kN']}/"
          f"{w['mean_force_kN']}/{w['impulse_N_s']}")

# history.csv
try:
    rows = list(csv.reader(open(f"{out}/history.csv", newline="")))
except Exception as e:  # noqa: BLE001
    check("history-csv", False, f"cannot read history.csv: {e}")
    sys.exit(0)
check("history-csv", len(rows) >= 3, f"only {len(rows)} lines")
if len(rows) < 3:
    sys.exit(0)
head, body = rows[0], rows[1:]
want = ["time_ms", "kinetic_J", "internal_J", "external_work_J", "wall_J", "damping_J",
        "added_mass_J", "energy_balance_error"]
for n in facts["nodes"]:
    for q in ("ux_mm", "uy_mm", "uz_mm", "vx_m_per_s", "vy_m_per_s", "vz_m_per_s",
              "rx_deg", "ry_deg", "rz_deg", "fx_kN", "fy_kN", "fz_kN"):
        want.append(f"node{n}_{q}")
want += [f"element{b}_N_kN" for b in facts["beams"]]
want += [f"wall_{w}_force_kN" for w in facts["walls"]]
missing = [c for c in want if c not in head]
check("history-columns", not missing, f"missing columns {missing}")
check("history-first-column", head[0] == "time_ms", f"the first column is {head[0]!r}")
dup = sorted({c for c in head if head.count(c) > 1})
check("history-unique-columns", not dup, f"repeated columns {dup}")
ragged = [i + 2 for i, r in enumerate(body) if len(r) != len(head)]
check("history-rectangular", not ragged, f"lines with a wrong number of fields: {ragged[:5]}")
try:
    data = [[float(x) for x in r] for r in body]
except ValueError as err:
    check("history-numbers", False, str(err))
    sys.exit(0)
check("history-finite", all(math.isfinite(x) for r in data for x in r), "a value is not finite")
col = {c: i for i, c in enumerate(head)}
t = [r[0] for r in data]
check("history-time-increases", t[0] == 0 and all(b > a for a, b in zip(t, t[1:])),
      f"time_ms does not start at 0 and increase: {t[:5]}...")
check("history-last-time", close(t[-1], s["end_time_ms"], 1e-9),
      f"last time_ms {t[-1]} is not summary end_time_ms {s['end_time_ms']}")
check("history-kinetic-non-negative", all(r[col["kinetic_J"]] >= 0 for r in data),
      f"kinetic_J goes down to {min(r[col['kinetic_J']] for r in data)}")
last = data[-1]
pairs = [(f"energy_J.{k}", e.get(k), f"{k}_J") for k in
         ("kinetic", "internal", "external_work", "wall", "damping", "added_mass")]
pairs.append(("energy_balance_error", s["energy_balance_error"], "energy_balance_error"))
for n in facts["nodes"]:
    v = nodes.get(str(n), {})
    for key, cols in (("displacement_mm", ("ux_mm", "uy_mm", "uz_mm")),
                      ("velocity_m_per_s", ("vx_m_per_s", "vy_m_per_s", "vz_m_per_s")),
                      ("rotation_deg", ("rx_deg", "ry_deg", "rz_deg")),
                      ("reaction_kN", ("fx_kN", "fy_kN", "fz_kN"))):
        for k, c in enumerate(cols):
            pairs.append((f"nodes.{n}.{key}[{k}]", (v.get(key) or [None] * 3)[k], f"node{n}_{c}"))
off = [f"{a}={b} vs {c}={last[col[c]]}" for a, b, c in pairs
       if c in col and not (num(b) and close(b, last[col[c]], 1e-8, 1e-10 * max(1, abs(b))))]
check("history-last-row-is-summary", not off, "; ".join(off[:4]))
fixed_cols = [f"node{facts['fixed']}_{q}" for q in
              ("ux_mm", "uy_mm", "uz_mm", "rx_deg", "ry_deg", "rz_deg")]
check("history-fixed-node-still",
      all(r[col[c]] == 0 for r in data for c in fixed_cols if c in col),
      f"node {facts['fixed']} moves")
check("history-fixed-node-reaction",
      any(r[col[f"node{facts['fixed']}_fy_kN"]] != 0 for r in data),
      "the fixed node's fy_kN stays 0 under a y force")
check("history-every-step", len(data) == s["steps"] + 1,
      f"{len(data)} rows for {s['steps']} steps with history_interval below the step")
wc = col.get(f"wall_{facts['walls'][0]}_force_kN")
if wc is not None and all(num(w.get(k)) for k in ("peak_force_kN", "impulse_N_s")):
    force = [r[wc] for r in data]
    check("history-wall-peak", close(max(force), w["peak_force_kN"], 1e-8),
          f"largest wall force in history {max(force)}, summary peak {w['peak_force_kN']}")
    check("history-wall-impulse", close(sum(force) * dt, w["impulse_N_s"], 1e-6),
          f"sum of wall force * dt = {sum(force) * dt} N s, summary impulse {w['impulse_N_s']}")
    touching = [r[0] for r in data if r[wc] > 0]
    if touching and all(num(w.get(k)) for k in ("contact_start_ms", "contact_end_ms")):
        check("history-wall-contact-times",
              close(touching[0], w["contact_start_ms"], 1e-8) and
              close(touching[-1], w["contact_end_ms"], 1e-8),
              f"force in history from {touching[0]} to {touching[-1]} ms, summary contact "
              f"{w['contact_start_ms']} to {w['contact_end_ms']} ms")
PY
}
relay "the python checker" check_outputs

# 3. --threads 2 must give the same history.csv and states, and a summary that differs only in
# wall_time_s and threads; on the small model and on one large enough to split the loops.
same_summary() {
  "$PY" - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for j in (a, b):
    j.pop("wall_time_s", None)
    j.pop("threads", None)
diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
print("same" if not diff else "differs in " + ", ".join(diff))
PY
}
compare_threads() {
  local name=$1 model=$2 one=$3 two=$4
  if [ -n "$one" ]; then
    run "$name-1" run "$model" -o "$one" --quiet --threads 1
    [ "$rc" -eq 0 ] || { fail "$name" "--threads 1: exit code $rc: $(snippet "$WORK/$name-1.err")"; return; }
  fi
  run "$name-2" run "$model" -o "$two" --quiet --threads 2
  if [ "$rc" -ne 0 ]; then
    fail "$name" "--threads 2: exit code $rc: $(snippet "$WORK/$name-2.err")"
    return
  fi
  one=${one:-out}
  local verdict
  verdict=$(same_summary "$WORK/$one/summary.json" "$WORK/$two/summary.json" 2>&1)
  if ! cmp -s "$WORK/$one/history.csv" "$WORK/$two/history.csv"; then
    fail "$name" "history.csv differs: $(cmp "$WORK/$one/history.csv" "$WORK/$two/history.csv" 2>&1 | head -c 200)"
  elif ! diff -r -q "$WORK/$one/states" "$WORK/$two/states" >/dev/null ||
    ! cmp -s "$WORK/$one/states.pvd" "$WORK/$two/states.pvd"; then
    fail "$name" "states differ: $(diff -r -q "$WORK/$one/states" "$WORK/$two/states" 2>&1 | head -c 200)"
  elif [ "$verdict" != same ]; then
    fail "$name" "summary.json $verdict"
  else
    ok "$name"
  fi
}
compare_threads threads-2-identical "$MODEL" "" out-threads2
compare_threads threads-2-identical-large "$BIG" big-1 big-2

# 4. Without --quiet: a report on stdout naming the output directory.
run report run "$MODEL" -o out-report
if [ "$rc" -ne 0 ]; then
  fail report "exit code $rc, stderr: $(snippet "$WORK/report.err")"
elif ! grep -q "out-report" "$WORK/report.out"; then
  fail report "stdout does not name the output directory: $(snippet "$WORK/report.out")"
else
  ok report
fi

# 5. Without -o: MODEL-results next to the working directory, named after the model file.
run default-dir run model.yaml --quiet
if [ "$rc" -ne 0 ] || [ ! -s "$WORK/model-results/summary.json" ] ||
  [ ! -s "$WORK/model-results/history.csv" ] || [ ! -s "$WORK/model-results/states.pvd" ]; then
  fail default-output-dir "exit code $rc, model-results/ holds: $(ls -A "$WORK/model-results" 2>&1 | tr '\n' ' ')"
else
  ok default-output-dir
fi

# 6. A run that goes unstable: two 1 kg masses on a 1 kN/mm spring at dt_scale 1.0 run at the
# stability limit of the pair, and rounding makes the oscillation grow. Exit 3, one line
# "FILE: unstable at t = T ms: ...", summary.json with status "unstable" at that time, and a
# states.pvd whose states all exist.
UNSTABLE="$WORK/unstable.yaml"
model_head "unstable at the stability limit" >"$UNSTABLE" <<'YAML'
nodes: {1: [0, 0, 0], 2: [10, 0, 0]}
elements:
  - {type: spring, nodes: [1, 2], stiffness: 1 kN/mm}
  - {type: mass, node: 1, mass: 1 kg}
  - {type: mass, node: 2, mass: 1 kg}
initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]
control: {end_time: 10000 ms, dt_scale: 1.0}
output: {nodes: [2], elements: [1]}
YAML
check_unstable() {
  "$PY" - "$WORK/out-unstable" "$WORK/unstable.err" "$UNSTABLE" <<'PY'
import json, math, os, re, sys
import xml.etree.ElementTree as ET

out, errfile, model = sys.argv[1:4]


def check(name, cond, why=""):
    print(f"ok {name}" if cond else f"FAIL {name}: {why}")


lines = open(errfile).read().splitlines()
line = lines[0] if lines else ""
m = re.match(re.escape(model) + r": unstable at t = ([-+0-9.eE]+) ms", line)
check("unstable-message", len(lines) == 1 and m is not None,
      f"expected one line '{model}: unstable at t = T ms: ...', got {lines[:3]}")
try:
    s = json.load(open(f"{out}/summary.json"))
except Exception as e:  # noqa: BLE001
    check("unstable-summary", False, f"cannot read summary.json: {e}")
    sys.exit(0)
check("unstable-summary", s.get("status") == "unstable" and "unstable at t =" in
      str(s.get("message", "")), f"status {s.get('status')!r}, message {s.get('message')!r}")
if m:
    t = float(m.group(1))
    check("unstable-time", abs(t - s.get("end_time_ms", math.nan)) <= 1e-5 * max(1, abs(t)),
          f"the message says t = {t} ms, summary end_time_ms is {s.get('end_time_ms')}")
check("unstable-history", os.path.getsize(f"{out}/history.csv") > 0
      if os.path.exists(f"{out}/history.csv") else False, "history.csv is missing or empty")
try:
    root = ET.parse(f"{out}/states.pvd").getroot()
    sets = root.findall("./Collection/DataSet")
    times = [float(d.get("timestep")) for d in sets]
    problems = []
    if root.get("type") != "Collection" or not sets:
        problems.append("not a Collection with DataSets")
    if any(b < a for a, b in zip(times, times[1:])):
        problems.append(f"timesteps go back: {times}")
    for d in sets:
        f = os.path.join(out, d.get("file", ""))
        if not os.path.isfile(f):
            problems.append(f"{d.get('file')} does not exist")
            continue
        v = ET.parse(f).getroot()
        if v.get("type") != "UnstructuredGrid" or v.find("./UnstructuredGrid/Piece") is None:
            problems.append(f"{d.get('file')} is not an UnstructuredGrid")
    if times and abs(times[-1] - s.get("end_time_ms", math.nan)) > 1e-6 * max(1, times[-1]):
        problems.append(f"the last state is at {times[-1]}, not at {s.get('end_time_ms')}")
    check("unstable-states-pvd", not problems, "; ".join(problems))
except (ET.ParseError, OSError, ValueError, TypeError) as e:
    check("unstable-states-pvd", False, str(e))
PY
}
run unstable run "$UNSTABLE" -o out-unstable --quiet
if [ "$rc" -ne 3 ]; then
  fail unstable-run "exit code $rc, expected 3; stderr: $(snippet "$WORK/unstable.err")"
elif [ -s "$WORK/unstable.out" ]; then
  fail unstable-run "stdout is not empty: $(snippet "$WORK/unstable.out")"
else
  ok unstable-run
  relay "the python checker" check_unstable
fi

# 7. A stable step below control.min_dt (a very stiff spring between two tiny masses): exit 3
# before the first step, with one line naming min_dt.
MINDT="$WORK/min_dt.yaml"
model_head "stable step below min_dt" >"$MINDT" <<'YAML'
nodes: {1: [0, 0, 0], 2: [1, 0, 0]}
elements:
  - {type: spring, nodes: [1, 2], stiffness: 1e9 kN/mm}
  - {type: mass, node: 1, mass: 1e-6 kg}
  - {type: mass, node: 2, mass: 1e-6 kg}
initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]
control: {end_time: 10 ms, dt_scale: 1.0, min_dt: 1 ms}
YAML
run min-dt run "$MINDT" -o out-min-dt
if [ "$rc" -ne 3 ]; then
  fail min-dt "exit code $rc, expected 3; stderr: $(snippet "$WORK/min-dt.err")"
elif [ -s "$WORK/min-dt.out" ]; then
  fail min-dt "stdout is not empty: $(snippet "$WORK/min-dt.out")"
elif [ "$(wc -l <"$WORK/min-dt.err")" -ne 1 ] || ! grep -q "^$MINDT: .*min_dt" "$WORK/min-dt.err"; then
  fail min-dt "expected one line '$MINDT: ... min_dt ...', got: $(snippet "$WORK/min-dt.err")"
else
  ok min-dt
fi

# 7b. Without control.min_dt a stable step below 1e-7 ms stops the run the same way (a density
# of 1e-300 kg/mm^3 stepped at 1.7e-149 ms and never ended).
# The model of 7 with masses a million times lighter and no min_dt: a step of 4e-11 ms.
TINY="$WORK/tiny_step.yaml"
sed -e 's/mass: 1e-6 kg/mass: 1e-12 kg/' -e 's/, min_dt: 1 ms//' "$MINDT" >"$TINY"
run tiny-step run "$TINY" -o out-tiny-step
if [ "$rc" -ne 3 ] || [ "$(wc -l <"$WORK/tiny-step.err")" -ne 1 ] ||
  ! grep -q "^$TINY: .*below the smallest step a run takes (control.min_dt)" "$WORK/tiny-step.err"; then
  fail tiny-step "exit code $rc, expected 3 with one line naming the smallest step; got: $(snippet "$WORK/tiny-step.err")"
else
  ok tiny-step
fi

# 7c. A value that would overflow (1e300 kN on a 1 kg mass: an infinite kinetic energy) is
# refused as implausible (exit 2), or, past the input's bounds, stops the run as unstable (exit
# 3): either way no output holds NaN or inf (a non-finite history row is not written).
HUGE="$WORK/overflow.yaml"
model_head "a load that overflows" >"$HUGE" <<'YAML'
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 1 kg}]
loads: [{nodes: [1], force: [1e300 kN, 0, 0]}]
control: {end_time: 1 ms}
YAML
run overflow run "$HUGE" -o out-overflow --quiet
if [ "$rc" -eq 2 ] && grep -q "loads\[0\].force: '1e300 kN' is implausibly large" "$WORK/overflow.err" &&
  [ ! -e "$WORK/out-overflow" ]; then
  ok overflow
elif [ "$rc" -ne 3 ]; then
  fail overflow "exit code $rc, expected 2 or 3; stderr: $(snippet "$WORK/overflow.err")"
elif grep -qiE "(^|,)-?(nan|inf)(,|$)" "$WORK/out-overflow/history.csv" ||
  grep -qiE "\b(NaN|Infinity)\b" "$WORK/out-overflow/summary.json"; then
  fail overflow "NaN or inf in the outputs"
else
  ok overflow
fi

# 8. A spring whose loading curve (1000 kN/mm) is a million times stiffer than its 'stiffness'
# (0.001 kN/mm). Either the model is refused (exit 2, one line) or the step honours the curve and
# the run completes with its energy balanced; a run that blows up and still exits 0 is wrong.
STIFF="$WORK/stiff_curve.yaml"
model_head "spring curve far stiffer than its stiffness" >"$STIFF" <<'YAML'
nodes: {1: [0, 0, 0], 2: [10, 0, 0]}
elements:
  - {type: spring, nodes: [1, 2], stiffness: 0.001 kN/mm, curve: [[0 mm, 0 kN], [1 mm, 1000 kN]], unloading: nonlinear_elastic}
  - {type: mass, node: 2, mass: 1 kg}
fixed: [{nodes: [1], dofs: all}]
initial_velocity: [{nodes: [2], velocity: [1 m/s, 0, 0]}]
control: {end_time: 100 ms}
output: {nodes: [2], elements: [1]}
YAML
name=spring-curve-stiffer-than-stiffness
run stiff run "$STIFF" -o out-stiff --quiet
case $rc in
  2)
    if [ "$(wc -l <"$WORK/stiff.err")" -eq 1 ] && [ ! -e "$WORK/out-stiff" ]; then
      ok "$name"
    else
      fail "$name" "refused, but not with one line and no output: $(snippet "$WORK/stiff.err")"
    fi ;;
  0)
    verdict=$("$PY" - "$WORK/out-stiff" <<'PY' 2>&1
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
ke = min(float(r["kinetic_J"]) for r in csv.DictReader(open(sys.argv[1] + "/history.csv")))
err = s.get("max_energy_balance_error", 1)
if s.get("status") == "completed" and err < 0.05 and ke >= 0:
    print("balanced")
else:
    print(f"status {s.get('status')}, {s.get('steps')} steps of {s.get('dt_ms')} ms, "
          f"max energy balance error {err}, kinetic energy down to {ke} J, "
          f"internal {s['energy_J']['internal']} J from 0.5 J")
PY
)
    if [ "$verdict" = balanced ]; then ok "$name"; else fail "$name" "exit code 0 but $verdict"; fi ;;
  *) fail "$name" "exit code $rc (want 2, or 0 with a balanced run): $(snippet "$WORK/stiff.err")" ;;
esac

# A moving kinematic wall meeting a mass at rest gives it the wall's speed in one step: the
# kinetic energy holds the step's wall work before the ledger books its second half, and that
# is no runaway (the guard stopped this run with exit 3, "6.75 J ... more than ten times 0.5 J").
cat >"$WORK/moving-wall.yaml" <<'YAML'
nodes: {1: [50, 0, -40]}
elements: [{id: 1, type: mass, node: 1, mass: 1 kg}]
initial_velocity: [{nodes: [1], velocity: [0, 0, 1 m/s]}]
walls: [{name: w, point: [0, 0, 0], normal: [1, 0, 0], velocity: [5 m/s, 0, 0]}]
control: {end_time: 25, max_dt: 0.01}
output: {nodes: all}
YAML
run moving-wall run "$WORK/moving-wall.yaml" -o out-moving-wall --quiet
if [ "$rc" -ne 0 ]; then
  fail moving-wall-meets-a-mass "exit code $rc: $(snippet "$WORK/moving-wall.err")"
else
  verdict=$("$PY" - "$WORK/out-moving-wall" <<'PY' 2>&1
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
v = s["nodes"]["1"]["velocity_m_per_s"]
# It takes the wall's 5 m/s and keeps its own 1 m/s along z: 13 J, 12.5 J of it from the wall.
ok = abs(v[0] - 5) < 1e-9 and abs(v[2] - 1) < 1e-9 and abs(s["energy_J"]["wall"] + 12.5) < 1e-6
print("ok" if ok else f"velocity {v}, wall energy {s['energy_J']['wall']} J")
PY
)
  if [ "$verdict" = ok ]; then ok moving-wall-meets-a-mass; else fail moving-wall-meets-a-mass "$verdict"; fi
fi

# The balance is watched at every step, whatever the history's interval: the contract model with
# an energy_error_limit it cannot hold stops at the same step and time with history_interval
# 0.001 and 0.37 ms (it was checked at the history's rows only: a run stopped for 0.000488 %
# completed with a sparser history).
for hi in 0.001 0.37; do
  sed -e "s/energy_error_limit: [^,}]*//" -e "s/control: {end_time: 4 ms,/control: {end_time: 4 ms, energy_error_limit: 1e-7,/" \
    -e "s/history_interval: 0.001 ms/history_interval: $hi ms/" "$MODEL" >"$WORK/tight-$hi.yaml"
  run "tight-$hi" run "$WORK/tight-$hi.yaml" -o "out-tight-$hi" --quiet
  eval "rc_$(echo $hi | tr . _)=$rc"
done
verdict=$("$PY" - "$WORK/out-tight-0.001" "$WORK/out-tight-0.37" <<'PY' 2>&1
import json, sys
a, b = (json.load(open(d + "/summary.json")) for d in sys.argv[1:3])
keys = ["status", "steps", "end_time_ms", "max_energy_balance_error", "energy_balance_error"]
diff = [k for k in keys if a.get(k) != b.get(k)]
print("ok" if not diff and a["status"] == "unstable" else f"{[(k, a.get(k), b.get(k)) for k in keys]}")
PY
)
if [ "$rc_0_001" -eq 3 ] && [ "$rc_0_37" -eq 3 ] && [ "$verdict" = ok ]; then
  ok balance-watched-at-every-step
else
  fail balance-watched-at-every-step "exit codes $rc_0_001 / $rc_0_37; $verdict"
fi

# 9. -o reused: a run with fewer states than the one before removes the earlier run's
# state_NNNN.vtu that its states.pvd does not list, and no other file of states/; a run refused
# at its input leaves the folder as it was.
cat >"$WORK/reuse.yaml" <<'YAML'
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 1 kg}]
initial_velocity: [{nodes: [1], velocity: [1 m/s, 0, 0]}]
control: {end_time: 10 ms, max_dt: 0.1 ms}
output: {state_interval: 1 ms}
YAML
run reuse-long run "$WORK/reuse.yaml" -o out-reuse --quiet
sed -i 's/end_time: 10 ms/end_time: 3 ms/' "$WORK/reuse.yaml"
echo mine >"$WORK/out-reuse/states/notes.txt"
echo mine >"$WORK/out-reuse/states/state_final.vtu"
run reuse-short run "$WORK/reuse.yaml" -o out-reuse --quiet
states_now=$(cd "$WORK/out-reuse/states" && ls | tr '\n' ' ')
want="notes.txt state_0000.vtu state_0001.vtu state_0002.vtu state_0003.vtu state_final.vtu "
listed=$(grep -o 'file="[^"]*"' "$WORK/out-reuse/states.pvd" | wc -l)
if [ "$rc" -eq 0 ] && [ "$states_now" = "$want" ] && [ "$listed" -eq 4 ]; then
  ok reused-output-dir-keeps-only-its-states
else
  fail reused-output-dir-keeps-only-its-states "rc $rc, states/: $states_now; $listed in states.pvd"
fi
before=$(cd "$WORK/out-reuse" && find . -type f -exec md5sum {} + | sort)
echo "nodes: [" >"$WORK/reuse-bad.yaml"
run reuse-bad run "$WORK/reuse-bad.yaml" -o out-reuse --quiet
after=$(cd "$WORK/out-reuse" && find . -type f -exec md5sum {} + | sort)
if [ "$rc" -eq 2 ] && [ "$before" = "$after" ]; then
  ok refused-run-leaves-the-output-dir
else
  fail refused-run-leaves-the-output-dir "rc $rc; files changed: $(diff <(echo "$before") <(echo "$after") | head -3 | tr '\n' ' ')"
fi
finish
