#!/usr/bin/env bash
# Runs examples/t-joint/weak.yaml (the deformable core) and checks what its README promises:
# the horizontal tube's side walls under the post collapse first (a weak joint, the core
# governs), the post's root moment reaches the core's interaction surface |M_ip| / 854.3 +
# |M_op| / 1518.75 = 1 (EN 1993-1-8 side-wall bearing by hand: l = 60 + 5 x 1.5 = 67.5 mm,
# M_ip = 0.5 x 0.25 x 1.5 x 67.5^2, M_op = 0.25 x 1.5 x 60 x 67.5) within 5 %, and the post
# stays elastic; quasi-static (kinetic below 2 % of internal) with the energy balance below
# 1 %. Then the same joint pushed along x alone: the root moment peaks at M_ip within 3 %, and
# at the end of the push is what the folded side walls keep of it, s(dent) M_ip (derivations
# §14, from the final dent), within 3 %. And
# a post half as wide (30 across x 60 along the tube, beta = 0.5) pushed along x: the face
# yields (yield lines, EN 1993-1-8 Table 7.14) and holds M_ip = sigma t0^2 h1 (1/(2 eta) +
# 2/sqrt(1 - beta) + eta/(1 - beta)) = 0.25 x 1.5^2 x 60 x (0.5 + 2.8284 + 2) = 179.83 kN mm to
# the end of the push, within 3 %. Last, the post pulled off the face: the side walls bear the
# collapse load in tension without folding (no dent), 1.76 kJ over 35 mm within 1 %.
# usage: example_t_joint_weak.sh MACROCRASH_BINARY EXAMPLES_DIR
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
make_work tjoint-weak 60
if "$1" run "$2/t-joint/weak.yaml" -o "$WORK/out" --quiet; then ok run; else fail run "exit $?"; fi
sed 's/velocity: \[0.7071 m\/s, 0.7071 m\/s, ~\]/velocity: [1 m\/s, 0, ~]/' "$2/t-joint/weak.yaml" >"$WORK/in_plane.yaml"
if "$1" run "$WORK/in_plane.yaml" -o "$WORK/in_plane" --quiet; then ok run_in_plane; else fail run_in_plane "exit $?"; fi
sed -e 's/^  tube: \(.*\)$/  tube: \1\n  post: {shape: rectangle, width: 30 mm, height: 60 mm, thickness: 1.5 mm, material: steel}/' \
  -e 's/nodes: \[13, 4\], type: superbeam, section: tube/nodes: [13, 4], type: superbeam, section: post/' \
  "$WORK/in_plane.yaml" >"$WORK/narrow.yaml"
if "$1" run "$WORK/narrow.yaml" -o "$WORK/narrow" --quiet; then ok run_narrow; else fail run_narrow "exit $?"; fi
sed -e 's/velocity: \[0.7071 m\/s, 0.7071 m\/s, ~\]/velocity: [0, 0, 1 m\/s]/' -e 's/end_time: 155 ms/end_time: 40 ms/' \
  -e 's/^fixed: \[{nodes: \[1, 2\], dofs: all}\]/fixed: [{nodes: [1, 2, 3], dofs: all}]/' \
  "$2/t-joint/weak.yaml" >"$WORK/pulled.yaml"
if "$1" run "$WORK/pulled.yaml" -o "$WORK/pulled" --quiet; then ok run_pulled; else fail run_pulled "exit $?"; fi
check=$(python3 - "$WORK" <<'PY'
import csv, json, math, sys
w = sys.argv[1]
M_ip, M_op = 0.5 * 0.25 * 1.5 * 67.5**2, 0.25 * 1.5 * 60 * 67.5
p = []
s = json.load(open(w + "/out/summary.json"))
rows = list(csv.DictReader(open(w + "/out/history.csv")))
tee = s["joints"]["tee"]
b = tee["branches"]["3"]
if tee["core"] != "deformable" or tee["rating"] != "weak" or tee["core_state"] != "collapsed":
    p.append(f"core {tee['core']} {tee['rating']} {tee['core_state']}")
if b["governs"] != "core" or b["mode"] != "side walls":
    p.append(f"governs {b['governs']}, mode {b['mode']}")
if abs(b["collapse_in_plane_kN_mm"] / M_ip - 1) > 1e-9 or abs(b["collapse_out_of_plane_kN_mm"] / M_op - 1) > 1e-9:
    p.append("collapse moments differ from the hand values")
u = max(abs(float(r["element3_My1_kN_mm"])) / M_ip + abs(float(r["element3_Mz1_kN_mm"])) / M_op for r in rows)
if abs(u - 1) > 0.05:
    p.append(f"root moment reaches {u:.3f} of the core's surface")
if s["elements"]["3"]["mode"] != "elastic":
    p.append(f"post mode {s['elements']['3']['mode']}")
E = s["energy_J"]
if E["kinetic"] > 0.02 * E["internal"]:
    p.append(f"kinetic {E['kinetic']:.3g} J of {E['internal']:.3g} J")
if s["max_energy_balance_error"] > 0.01:
    p.append(f"balance {s['max_energy_balance_error']}")
if abs(tee["core_energy_J"] / E["internal"] - 1) > 0.02:
    p.append(f"core energy {tee['core_energy_J']:.3g} J of {E['internal']:.3g} J internal")
# The core is its own kind of cell in the states (type 4), under the id the summary gives it,
# with the core's energy: it was written as a SuperBeam of an id found nowhere else.
import glob, re, xml.etree.ElementTree as ET
last = sorted(glob.glob(w + "/out/states/state_*.vtu"))[-1]
cells = {a.get("Name"): a.text.split() for a in ET.parse(last).iter("DataArray") if a.get("Name")}
kinds = dict(zip(map(int, cells["element_id"]), map(int, cells["element_type"])))
energy = dict(zip(map(int, cells["element_id"]), map(float, cells["energy_J"])))
core = b.get("element")
if core is None or kinds.get(core) != 4 or sorted(kinds.values()).count(4) != 1:
    p.append(f"core cell: element {core}, types {kinds}")
elif abs(energy[core] - b["energy_J"]) > 1e-6 * max(1.0, b["energy_J"]):
    p.append(f"core cell energy {energy[core]} against {b['energy_J']}")
rows = list(csv.DictReader(open(w + "/in_plane/history.csv")))
m = max(math.hypot(float(r["element3_My1_kN_mm"]), float(r["element3_Mz1_kN_mm"])) for r in rows)
if abs(m / M_ip - 1) > 0.03:
    p.append(f"in-plane root moment {m:.1f} vs {M_ip:.1f} kN mm")
# After the collapse the side walls keep s(dent) of it (docs/derivations.md §14, by hand from
# the final dent): [t0 (l + h0/2) / h0 + sqrt(t0 h0 / 6) f' / sqrt(f)] / (l sin th).
dent = json.load(open(w + "/in_plane/summary.json"))["joints"]["tee"]["branches"]["3"]["dent_mm"]
t0, h0, l = 1.5, 60.0, 67.5
c = 1 - dent / h0
th = math.acos(c)
f, df = th * (1 - c), 1 - c + th * math.sin(th)
kept = min(1, (t0 * (l + h0 / 2) / h0 + math.sqrt(t0 * h0 / 6) * df / math.sqrt(f)) / (l * math.sin(th)))
end = math.hypot(float(rows[-1]["element3_My1_kN_mm"]), float(rows[-1]["element3_Mz1_kN_mm"]))
if not dent > 5 or abs(end / (kept * M_ip) - 1) > 0.03:
    p.append(f"in-plane root moment at the end {end:.1f} vs {kept:.3f} x {M_ip:.1f} kN mm (dent {dent:.1f} mm)")
s = json.load(open(w + "/narrow/summary.json"))
b = s["joints"]["tee"]["branches"]["3"]
if b["mode"] != "face":
    p.append(f"narrow post: mode {b['mode']}")
rows = list(csv.DictReader(open(w + "/narrow/history.csv")))
M_face = 0.25 * 1.5**2 * 60 * (0.5 + 2 / math.sqrt(0.5) + 2)
end = math.hypot(float(rows[-1]["element3_My1_kN_mm"]), float(rows[-1]["element3_Mz1_kN_mm"]))
if abs(end / M_face - 1) > 0.03:
    p.append(f"narrow post holds {end:.1f} vs {M_face:.1f} kN mm")
# The post pulled off the face (the through-member held at the core): the side walls bear 2 x 0.25 x 1.5 x 67.5 = 50.625 kN in tension
# and fold nothing (no dent), so the core holds that load over the pull's 35 mm (a 10 ms ramp
# to 1 m/s, then 30 ms), less the post's and the core's elastic stretch at it (0.22 mm):
# 1760.7 J. Counting the pull as a dent softened it to 8-12 kN (404 J).
s = json.load(open(w + "/pulled/summary.json"))
tee = s["joints"]["tee"]
dent = tee["branches"]["3"]["dent_mm"]
expected = 50.625 * (35 - 50.625 / 252 - 50.625 / 2520)
if abs(dent) > 1e-6 or abs(tee["core_energy_J"] / expected - 1) > 0.01:
    p.append(f"pulled post: dent {dent:.3g} mm, core energy {tee['core_energy_J']:.1f} vs {expected:.1f} J")
print("; ".join(p) if p else "ok")
PY
)
if [ "$check" = ok ]; then ok weak_joint_physics; else fail weak_joint_physics "$check"; fi
finish
