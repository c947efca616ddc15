#!/usr/bin/env bash
# Runs examples/t-joint/strong.yaml and checks what its README promises against hand figures:
# the post's root moment at the compact box's collapse moment sigma_y t (a b + b^2/2) =
# 0.25 x 1.5 x (3600 + 1800) = 2025 kN*mm within 2 %, the peak sideways force at most
# 2025 / 285 kN (5 %) and at least 90 % of it, the horizontal legs elastic and the post in bending
# collapse, kinetic energy below 2 % of the internal one and the energy balance below 1 %. The
# hinge softens from the collapse on (docs/derivations.md §9.2, eq. 9.2i), so the force peaks
# when the root moment first reaches the collapse moment, at 2.5 mm of push (the force's
# magnitude peaks at 2.47 mm, its diagonal component, which this test checks, at 2.28 mm), while the horizontal tube still vibrates under the post: the root moment is then
# about 1.09 times the force times 285 mm (the ratio is 1.00 from 8 mm of push on).
# usage: example_t_joint.sh MACROCRASH_BINARY EXAMPLES_DIR
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
make_work tjoint 60
if "$1" run "$2/t-joint/strong.yaml" -o "$WORK/out" --quiet; then ok run; else fail run "exit $?"; fi
check=$(python3 - "$WORK/out" <<'PY'
import csv, json, math, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
rows = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))
force = max((float(r["node4_fx_kN"]) + float(r["node4_fy_kN"])) / math.sqrt(2) for r in rows)
moment = max(math.hypot(float(r["element3_My1_kN_mm"]), float(r["element3_Mz1_kN_mm"])) for r in rows)
p = []
if abs(moment / 2025 - 1) > 0.02: p.append(f"root moment {moment:.0f} vs 2025 kN mm")
if not 0.90 <= force / (2025 / 285) <= 1.05: p.append(f"peak force {force:.2f} vs {2025 / 285:.2f} kN")
e = s["elements"]
if e["1"]["mode"] != "elastic" or e["2"]["mode"] != "elastic": p.append("horizontal legs not elastic")
if e["3"]["mode"] != "bending collapse": p.append(f"post mode {e['3']['mode']}")
E = s["energy_J"]
if E["kinetic"] > 0.02 * E["internal"]: p.append(f"kinetic {E['kinetic']:.3g} J of {E['internal']:.3g} J")
if s["max_energy_balance_error"] > 0.01: p.append(f"balance {s['max_energy_balance_error']}")
if s["joints"]["tee"]["core"] != "rigid": p.append("joint core")
print("; ".join(p) if p else "ok")
PY
)
if [ "$check" = ok ]; then ok strong_joint_physics; else fail strong_joint_physics "$check"; fi
finish
