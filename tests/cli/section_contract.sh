#!/usr/bin/env bash
# Output contract of `macrocrash section`: JSON keys and types, the CSV curve, --json PATH versus
# --json -, --version and --help, and physical consistency of the square-tube example.
#
# usage: section_contract.sh MACROCRASH_BINARY EXAMPLES_DIR
#
# Prints "ok NAME" or "FAIL NAME: why" per check and a last line "N passed, M failed"; exits
# non-zero when any check failed. Needs bash and python3 (standard library only).
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 MACROCRASH_BINARY EXAMPLES_DIR" >&2
  exit 2
fi

. "$(dirname "$0")/lib.sh"

require_executable "$1"
if ! command -v python3 >/dev/null 2>&1; then
  fail setup "python3 is not available"
  finish
fi
BIN=$(abspath "$1")
EXAMPLES=$(cd "$2" 2>/dev/null && pwd) || EXAMPLES=$2
TUBE="$EXAMPLES/square-tube/section.yaml"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/macrocrash-contract.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
TIMEOUT=()
if command -v timeout >/dev/null 2>&1; then TIMEOUT=(timeout 10); fi

# run DIR NAME ARGS...: runs the binary in DIR; stdout/stderr in $WORK/NAME.out/.err; sets rc.
run() {
  local dir=$1 name=$2
  shift 2
  (cd "$dir" && "${TIMEOUT[@]}" "$BIN" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" </dev/null)
  rc=$?
}

# --version and --help.
run "$WORK" version --version
if [ "$rc" -ne 0 ]; then
  fail version "exit code $rc: $(snippet "$WORK/version.err")"
elif ! grep -Eq '[0-9]+\.[0-9]+' "$WORK/version.out"; then
  fail version "no version number in: $(snippet "$WORK/version.out")"
else
  ok version
fi
run "$WORK" help section --help
if [ "$rc" -ne 0 ]; then
  fail section-help "exit code $rc: $(snippet "$WORK/help.err")"
elif ! grep -q -- '--crush' "$WORK/help.out"; then
  fail section-help "help does not mention --crush: $(snippet "$WORK/help.out")"
else
  ok section-help
fi

# Every example must run cleanly.
found=0
for ex in "$EXAMPLES"/*/section.yaml; do
  [ -f "$ex" ] || continue
  found=$((found + 1))
  name="example-$(basename "$(dirname "$ex")")"
  run "$WORK" "$name" section "$ex" --crush 100mm
  if [ "$rc" -ne 0 ] || [ -s "$WORK/$name.err" ] || [ ! -s "$WORK/$name.out" ]; then
    fail "$name" "exit code $rc, stderr: $(snippet "$WORK/$name.err")"
  else
    ok "$name"
  fi
done
[ "$found" -gt 0 ] || fail examples "no */section.yaml under $EXAMPLES"

if [ ! -f "$TUBE" ]; then
  fail square-tube "$TUBE does not exist"
  finish
fi

ARGS=(--crush 150mm --velocity 10m/s --mass 200kg)
# JSON on stdout.
run "$WORK" stdout section "$TUBE" --json - "${ARGS[@]}"
if [ "$rc" -ne 0 ] || [ -s "$WORK/stdout.err" ]; then
  fail json-stdout "exit code $rc, stderr: $(snippet "$WORK/stdout.err")"
else
  ok json-stdout
fi
# JSON and CSV to files, in an otherwise empty directory.
mkdir "$WORK/files"
run "$WORK/files" files section "$TUBE" --json out.json --csv out.csv "${ARGS[@]}"
if [ "$rc" -ne 0 ] || [ -s "$WORK/files.err" ]; then
  fail json-csv-files "exit code $rc, stderr: $(snippet "$WORK/files.err")"
elif [ "$(cd "$WORK/files" && ls -A | tr '\n' ' ')" != "out.csv out.json " ]; then
  fail json-csv-files "expected exactly out.csv and out.json, found: $(cd "$WORK/files" && ls -A | tr '\n' ' ')"
else
  ok json-csv-files
fi

# The rest is checked in Python; it prints ok/FAIL lines that are counted here.
while IFS= read -r line; do
  case $line in
    "ok "*) ok "${line#ok }" ;;
    "FAIL "*) rest=${line#FAIL }; fail "${rest%%: *}" "${rest#*: }" ;;
    *) fail python "unexpected output: $line" ;;
  esac
done < <(python3 - "$WORK/stdout.out" "$WORK/files/out.json" "$WORK/files/out.csv" 2>&1 <<'PY'
import csv, json, math, sys

stdout_json, file_json, file_csv = sys.argv[1:4]

def report(name, problem):
    print(f"ok {name}" if problem is None else f"FAIL {name}: {problem}")

def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b))

def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)

def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f, parse_constant=lambda c: float(c)), None
    except Exception as e:  # missing file, bad JSON
        return None, f"{path}: {e}"

j, problem = load(stdout_json)
report("json-parses", problem)
if j is None or not isinstance(j, dict):
    if j is not None:
        report("json-object", f"top level is {type(j).__name__}")
    sys.exit(0)

def check_keys(obj, spec, where):
    """spec: key -> 'num' | 'str' | 'array' | 'object' | 'num-or-array'."""
    if not isinstance(obj, dict):
        return f"{where} is {type(obj).__name__}, not an object"
    for k, kind in spec.items():
        if k not in obj:
            return f"{where} lacks '{k}'"
        v = obj[k]
        good = {"num": is_num(v), "str": isinstance(v, str),
                "array": isinstance(v, list), "object": isinstance(v, dict),
                "num-or-array": is_num(v) or (isinstance(v, list) and v and all(map(is_num, v))),
                "num-array": isinstance(v, list) and len(v) > 0 and all(map(is_num, v))}[kind]
        if not good:
            return f"{where}.{k} = {json.dumps(v)[:80]} is not {kind}"
    return None

top = {"name": "str", "flow_stress_MPa": "num", "mean_force_kN": "num",
       "static_mean_force_kN": "num", "dynamic_factor": "num", "fold_length_mm": "num",
       "effective_crush_ratio": "num", "peak_force_kN": "num",
       "mass_per_length_kg_per_m": "num", "sfe": "array", "findings": "array",
       "crush": "object", "stop_distance_mm": "num"}
report("json-top-level-keys", check_keys(j, top, "output"))

sfe = j.get("sfe") if isinstance(j.get("sfe"), list) else []
sfe_spec = {"angle_deg": "num-or-array", "arm_lengths_mm": "num-array", "thickness_mm": "num-array",
            "H_mm": "num", "r_mm": "num", "mode": "str", "mean_force_kN": "num"}
problem = None if sfe else "sfe is empty"
for i, e in enumerate(sfe):
    problem = problem or check_keys(e, sfe_spec, f"sfe[{i}]")
report("json-sfe", problem)

# The wall list whose numbers the findings use.
walls = j.get("walls") if isinstance(j.get("walls"), list) else []
problem = None if len(walls) == 4 else f"{len(walls)} walls, the square tube has 4"
for i, w in enumerate(walls):
    problem = problem or check_keys(w, {"id": "num", "start_mm": "num-array", "end_mm": "num-array",
                                        "length_mm": "num", "thickness_mm": "num", "plies": "num",
                                        "role": "str", "first_lobe": "str"}, f"walls[{i}]")
    if problem is None and w["id"] != i + 1:
        problem = f"walls[{i}].id is {w['id']}"
report("json-walls", problem)

findings = j.get("findings") if isinstance(j.get("findings"), list) else None
problem = None if findings is not None else "findings is not an array"
for i, f in enumerate(findings or []):
    problem = problem or check_keys(f, {"severity": "str", "where": "str", "message": "str", "fix": "str"},
                                    f"findings[{i}]")
    if problem is None and f["severity"] not in ("error", "warning", "info"):
        problem = f"findings[{i}].severity is '{f['severity']}'"
report("json-findings", problem)

crush = j.get("crush") if isinstance(j.get("crush"), dict) else {}
report("json-crush", check_keys(crush, {"distance_mm": "num", "lobes": "num", "energy_kJ": "num",
                                        "sea_kJ_per_kg": "num", "crush_force_efficiency": "num"},
                                "crush"))

bad = []
def walk(v, where):
    if isinstance(v, dict):
        for k, x in v.items():
            walk(x, f"{where}.{k}")
    elif isinstance(v, list):
        for i, x in enumerate(v):
            walk(x, f"{where}[{i}]")
    elif is_num(v) and not math.isfinite(v):
        bad.append(f"{where} = {v}")
walk(j, "output")
report("json-numbers-finite", None if not bad else ", ".join(bad[:5]))

# --json PATH writes the same object as --json -.
jf, problem = load(file_json)
report("json-file-equals-stdout", problem if jf is None else (None if jf == j else "objects differ"))

# The force-crush curve.
rows, problem = [], None
try:
    with open(file_csv, newline="", encoding="utf-8") as f:
        text = f.read()
    lines = text.splitlines()
    if not lines or lines[0] != "crush_mm,force_kN,energy_kJ":
        problem = f"header is {lines[0]!r}" if lines else "file is empty"
    else:
        for n, r in enumerate(csv.reader(lines[1:]), start=2):
            if len(r) != 3:
                problem = f"line {n} has {len(r)} fields"
                break
            vals = [float(x) for x in r]
            if not all(map(math.isfinite, vals)):
                problem = f"line {n} is not finite: {r}"
                break
            rows.append(vals)
        if problem is None and len(rows) < 2:
            problem = f"only {len(rows)} data rows"
except Exception as e:
    problem = f"{file_csv}: {e}"
report("csv-format", problem)
if rows:
    dec_e = next((i for i in range(1, len(rows)) if rows[i][2] < rows[i - 1][2]), None)
    report("csv-energy-non-decreasing",
           None if dec_e is None else f"energy drops at data row {dec_e + 1}: {rows[dec_e - 1]} -> {rows[dec_e]}")
    dec_c = next((i for i in range(1, len(rows)) if rows[i][0] < rows[i - 1][0]), None)
    report("csv-crush-non-decreasing",
           None if dec_c is None else f"crush drops at data row {dec_c + 1}")
    # The energy column is what the force column does: trapezoid rule, kN * mm = J.
    work = sum(0.5 * (rows[i][1] + rows[i - 1][1]) * (rows[i][0] - rows[i - 1][0])
               for i in range(1, len(rows))) * 1e-3
    report("csv-energy-is-integral-of-force",
           None if close(work, rows[-1][2], 0.005) else
           f"trapezoid of the force column {work:.5f} kJ, energy column ends at {rows[-1][2]} kJ")
    if crush and is_num(crush.get("distance_mm")) and is_num(crush.get("energy_kJ")):
        last = rows[-1]
        report("csv-ends-at-crush-distance",
               None if close(last[0], crush["distance_mm"], 1e-3) and rows[0][0] == 0 else
               f"curve runs {rows[0][0]}..{last[0]} mm, crush distance {crush['distance_mm']} mm")
        report("csv-final-energy-equals-json",
               None if close(last[2], crush["energy_kJ"], 0.01) else
               f"CSV ends at {last[2]} kJ, JSON crush.energy_kJ {crush['energy_kJ']}")

# Physical consistency, with real tolerances.
def num(obj, k):
    v = obj.get(k) if isinstance(obj, dict) else None
    return v if is_num(v) else None

def physics(name, needed, test):
    if any(v is None for v in needed):
        report(name, "inputs missing (see the key checks)")
    else:
        report(name, test())

D, E_kJ = num(crush, "distance_mm"), num(crush, "energy_kJ")
Pm, Pmax = num(j, "mean_force_kN"), num(j, "peak_force_kN")
physics("crush-distance-is-150mm", [D],
        lambda: None if close(D, 150, 1e-9) else f"distance_mm = {D}")
# energy / distance is the mean force (kJ * 1000 / mm = kN).
physics("energy-over-distance-is-mean-force", [D, E_kJ, Pm], lambda:
        None if close(E_kJ * 1000 / D, Pm, 0.10) else
        f"energy {E_kJ} kJ / {D} mm = {E_kJ * 1000 / D:.3f} kN, mean force {Pm:.3f} kN (tolerance 10%)")
# 54 x 54 x 1.4 mm on the mid-line: area 4 * 54 * 1.4 = 302.4 mm^2; steel 7850 kg/m^3.
ml = num(j, "mass_per_length_kg_per_m")
expect_ml = 7850e-9 * 4 * 54 * 1.4 * 1000
physics("mass-per-length", [ml], lambda:
        None if close(ml, expect_ml, 0.005) else f"{ml} kg/m, expected {expect_ml:.4f} (tolerance 0.5%)")
# Lobes: each one takes kappa * 2H of crush.
lobes, kappa, fold = num(crush, "lobes"), num(j, "effective_crush_ratio"), num(j, "fold_length_mm")
physics("lobes-from-fold-length", [lobes, kappa, fold, D], lambda:
        None if close(lobes, D / (kappa * fold), 0.01) else
        f"lobes {lobes}, distance / (kappa 2H) = {D / (kappa * fold):.3f}")
physics("effective-crush-ratio-range", [kappa], lambda:
        None if 0.5 <= kappa <= 0.9 else f"effective_crush_ratio {kappa} outside 0.5..0.9")
# Specific energy absorption: energy over the crushed mass.
sea = num(crush, "sea_kJ_per_kg")
physics("sea-from-energy-and-mass", [sea, E_kJ, ml, D], lambda:
        None if close(sea, E_kJ / (ml * D / 1000), 0.01) else
        f"sea {sea} kJ/kg, energy / crushed mass = {E_kJ / (ml * D / 1000):.3f}")
cfe = num(crush, "crush_force_efficiency")
physics("crush-force-efficiency", [cfe, E_kJ, D, Pmax], lambda:
        None if 0 < cfe <= 1 and close(cfe, E_kJ * 1000 / D / Pmax, 0.01) else
        f"efficiency {cfe}, mean over stroke / peak = {E_kJ * 1000 / D / Pmax:.4f}")
physics("peak-above-mean", [Pm, Pmax], lambda:
        None if Pmax > Pm > 0 else f"peak {Pmax} kN, mean {Pm} kN")
df, Ps = num(j, "dynamic_factor"), num(j, "static_mean_force_kN")
physics("dynamic-factor", [df, Ps, Pm], lambda:
        None if df >= 1 and close(Pm, Ps * df, 1e-6) else
        f"dynamic_factor {df}, static {Ps} kN x factor != mean {Pm} kN")
# A 200 kg striker at 10 m/s brings 0.5 m v^2 = 10 kJ; at the mean force it stops after
# 10 kJ / Pm.
stop = num(j, "stop_distance_mm")
physics("stop-distance-absorbs-kinetic-energy", [stop, Pm], lambda:
        None if close(stop * Pm / 1000, 10.0, 0.10) else
        f"stop {stop:.1f} mm x mean force {Pm:.2f} kN = {stop * Pm / 1000:.3f} kJ, expected 10 kJ (tolerance 10%)")
flow = num(j, "flow_stress_MPa")
physics("flow-stress-between-yield-and-curve-end", [flow], lambda:
        None if 250 <= flow <= 408.1 else f"flow stress {flow} MPa outside 250..408.1 MPa")
PY
)

# --csv - writes the curve to standard output, as --json - writes the results (it wrote a file
# named "-"); both to standard output at once is refused.
mkdir -p "$WORK/csv-stdout"
(cd "$WORK/csv-stdout" && "$BIN" section "$TUBE" --crush 100mm --csv - --curve-points 4 >out.csv 2>err)
rc=$?
if [ $rc -eq 0 ] && [ ! -e "$WORK/csv-stdout/-" ] && [ "$(head -1 "$WORK/csv-stdout/out.csv")" = "crush_mm,force_kN,energy_kJ" ] &&
  [ "$(wc -l <"$WORK/csv-stdout/out.csv")" -eq 5 ]; then
  ok csv-to-stdout
else
  fail csv-to-stdout "rc $rc: $(snippet "$WORK/csv-stdout/out.csv")"
fi
(cd "$WORK/csv-stdout" && "$BIN" section "$TUBE" --crush 100mm --csv - --json - >out2 2>err2)
rc=$?
if [ $rc -eq 2 ] && [ ! -s "$WORK/csv-stdout/out2" ] && [ "$(wc -l <"$WORK/csv-stdout/err2")" -eq 1 ]; then
  ok csv-and-json-both-to-stdout-refused
else
  fail csv-and-json-both-to-stdout-refused "rc $rc: $(snippet "$WORK/csv-stdout/err2")"
fi

finish
