#!/usr/bin/env bash
# `macrocrash report` and `macrocrash plot` on damaged results folders, without a browser: a
# history.csv row cut short, run together or holding a value that is no number, nan or inf is
# one line `DIR/history.csv:LINE: ...`, the same from both commands, exit 2, nothing written;
# a states.pvd that is no collection is `DIR/states.pvd: ...` (a missing one is a report without
# states); a file given for the folder and a summary.json that is a directory say so. And what
# the report shows of a short run: a wall never touched has no contact times (null in
# summary.json, "—" in the table), the output elements in numeric order, the wall's own name in
# the force plot's legend, and frames every 1 ms to the last state of a 5 ms run (whose last
# step ends a little past 5 ms).
# usage: report_contract.sh MACROCRASH_BINARY
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
BIN=$(abspath "$1")
make_work report-contract 60

# Three tubes (output elements 4, 10, 12) struck by masses, and a wall below the base that
# nothing reaches, its name not a column name.
cat >"$WORK/m.yaml" <<'YAML'
materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}
sections: {tube: {shape: rectangle, width: 54 mm, height: 54 mm, thickness: 1.4 mm, material: steel}}
nodes: {1: [0, 0, 0], 2: [0, 0, 300], 3: [200, 0, 0], 4: [200, 0, 300], 5: [400, 0, 0], 6: [400, 0, 300]}
elements:
  - {id: 4, type: superbeam, nodes: [1, 2], section: tube, orientation: [1, 0, 0], trigger: end}
  - {id: 10, type: superbeam, nodes: [3, 4], section: tube, orientation: [1, 0, 0], trigger: end}
  - {id: 12, type: superbeam, nodes: [5, 6], section: tube, orientation: [1, 0, 0], trigger: end}
  - {type: mass, node: 2, mass: 100 kg}
  - {type: mass, node: 4, mass: 100 kg}
  - {type: mass, node: 6, mass: 100 kg}
fixed:
  - {nodes: [1, 3, 5], dofs: all}
  - {nodes: [2, 4, 6], dofs: [x, y, rx, ry, rz]}
initial_velocity: [{nodes: [2, 4, 6], velocity: [0, 0, -10 m/s]}]
walls: [{name: "far w<1>", point: [0, 0, -1000], normal: [0, 0, 1]}]
control: {end_time: 5 ms}
output: {history_interval: 0.1 ms, state_interval: 0.5 ms, elements: [12, 4, 10]}
YAML
"$BIN" run "$WORK/m.yaml" -o "$WORK/res" --quiet || fail run "exit $?"

# --- what the report shows ---------------------------------------------------------------
if "$BIN" report "$WORK/res" >"$WORK/out" 2>"$WORK/err"; then ok report; else fail report "$(snippet "$WORK/err")"; fi
relay "the report checker" python3 - "$WORK/res" <<'PY'
import json, re, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
w = s["walls"]["far w<1>"]
print("ok contact_times_null" if w["contact_start_ms"] is None and w["contact_end_ms"] is None
      else f"FAIL contact_times_null: {w['contact_start_ms']} to {w['contact_end_ms']}")
html = open(f"{d}/report.html", encoding="utf-8").read()
row = re.search(r"<tr><td>far w&lt;1&gt;</td>(.*?)</tr>", html)
cells = re.findall(r"<td>(.*?)</td>", row.group(1)) if row else []
print("ok contact_shown_as_none" if cells[-2:] == ["—", "—"] else f"FAIL contact_shown_as_none: {cells}")
order = [html.find(f"<tr><td>{e}</td><td>") for e in (4, 10, 12)]
print("ok elements_in_numeric_order" if -1 not in order and order == sorted(order)
      else f"FAIL elements_in_numeric_order: positions {order}")
legend = re.search(r">wall far w&lt;1&gt;( \(CFC 60\))?<", html) is not None and "far_w_1_" not in html
print("ok legend_uses_the_walls_name" if legend else "FAIL legend_uses_the_walls_name: " +
      str(re.findall(r">wall [^<]*<", html)))
times = [float(t) for t in re.findall(r'class="frame" data-time="([^"]+)"', html)]
last = s["end_time_ms"]
good = "Deformed structure every 1 ms" in html and len(times) == 6 and times[0] == 0 and abs(times[-1] - last) < 1e-4
print("ok short_run_frames" if good else f"FAIL short_run_frames: {times}, last state at {last}")
PY

# --- damaged folders --------------------------------------------------------------------
# damaged NAME LINE PYTHON: a copy of the results folder, its history.csv rewritten by PYTHON
# (rows: the lines; `rows[LINE - 1]` is line LINE); report and plot must both refuse it with one
# line starting `COPY/history.csv:LINE: SUB`, the same line, and write nothing.
damaged() {
  local name=$1 line=$2 sub=$3 edit=$4 copy="$WORK/$1"
  cp -r "$WORK/res" "$copy"
  rm -f "$copy/report.html"
  python3 - "$copy/history.csv" "$edit" <<'PY'
import sys
path, edit = sys.argv[1], sys.argv[2]
rows = open(path).read().split("\n")
exec(edit)
open(path, "w").write("\n".join(rows))
PY
  expect_refused "report_$name" "$copy/history.csv:$line" "$sub" none report "$copy" -o out.html
  local report_err=$err
  expect_refused "plot_$name" "$copy/history.csv:$line" "$sub" none \
    plot "$copy" --x time_ms --y internal_J -o p.svg
  if [ -e "$copy/report.html" ]; then fail "${name}_nothing_written" "report.html in the folder"; fi
  if cmp -s "$report_err" "$err"; then ok "${name}_same_message"; else
    fail "${name}_same_message" "report: $(snippet "$report_err") plot: $(snippet "$err")"
  fi
}
damaged short_row 10 "2 values for the header's" 'rows[9] = "0.5,100"'
damaged not_a_number 5 "kinetic_J: 'abc' is not a number" \
  'c = rows[4].split(","); c[1] = "abc"; rows[4] = ",".join(c)'
damaged ragged_row 7 "values for the header's" 'rows[6] = rows[6] + ",1"'
damaged cut_mid_row 9 "values for the header's" 'rows[:] = rows[:8] + [rows[8][:len(rows[8]) // 2]]'
damaged nan_value 6 "kinetic_J: 'nan' is not a finite number" \
  'c = rows[5].split(","); c[1] = "nan"; rows[5] = ",".join(c)'
damaged inf_value 6 "internal_J: 'inf' is not a finite number" \
  'c = rows[5].split(","); c[2] = "inf"; rows[5] = ",".join(c)'

cp -r "$WORK/res" "$WORK/badpvd"
rm -f "$WORK/badpvd/report.html"
echo garbage >"$WORK/badpvd/states.pvd"
expect_refused garbage_states_pvd "$WORK/badpvd/states.pvd" "not a ParaView collection" none \
  report "$WORK/badpvd" -o out.html
rm "$WORK/badpvd/states.pvd"
if "$BIN" report "$WORK/badpvd" -o "$WORK/nostates.html" >/dev/null 2>"$WORK/err" &&
  grep -q "This folder has no states" "$WORK/nostates.html"; then
  ok missing_states_pvd_is_no_states
else
  fail missing_states_pvd_is_no_states "$(snippet "$WORK/err")"
fi
expect_refused file_for_folder "$WORK/res/history.csv" "not a folder" none report "$WORK/res/history.csv"
cp -r "$WORK/res" "$WORK/sumdir"
rm "$WORK/sumdir/summary.json" "$WORK/sumdir/report.html"
mkdir "$WORK/sumdir/summary.json"
expect_refused summary_is_a_directory "$WORK/sumdir/summary.json" "a directory, not a file" none \
  report "$WORK/sumdir" -o out.html
finish
