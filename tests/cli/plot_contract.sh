#!/usr/bin/env bash
# Contract of `macrocrash plot`: one curve per results folder, y against x, where a comma list
# of columns is their vector magnitude; checked on a run whose history is known by hand (a mass
# on a node moving at (3, 4, 0) m/s for 10 ms: its displacement magnitude is 5 mm per ms, so
# the plotted points lie on y = 5 x). A missing column or history is one line naming the file
# and the column, exit 2, and no SVG; so are labels that are not one per folder. (Damaged
# histories: report_contract.sh, which checks plot and report together.)
# usage: plot_contract.sh MACROCRASH_BINARY
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
make_work plot 60
cat >"$WORK/m.yaml" <<'YAML'
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 1 kg}]
initial_velocity: [{nodes: [1], velocity: [3 m/s, 4 m/s, 0]}]
control: {end_time: 10 ms, max_dt: 0.1 ms}
output: {nodes: [1], history_interval: 1 ms}
YAML
"$1" run "$WORK/m.yaml" -o "$WORK/run" --quiet || fail run "exit $?"
if "$1" plot "$WORK/run" "$WORK/run" --labels a,b --x time_ms --y node1_ux_mm,node1_uy_mm -o "$WORK/p.svg"; then
  ok plot
else
  fail plot "exit $?"
fi
check=$(python3 - "$WORK/p.svg" <<'PY'
import re, sys
svg = open(sys.argv[1]).read()
lines = re.findall(r'<polyline[^>]*points="([^"]+)"', svg)
print("ok" if len(lines) == 2 and svg.count(">a<") == 1 and svg.count(">b<") == 1 else f"{len(lines)} polylines")
PY
)
if [ "$check" = ok ]; then ok two_curves_with_labels; else fail two_curves_with_labels "$check"; fi
# The points on y = 5 x: read back through the history the plot used.
ratio=$(python3 - "$WORK/run/history.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
worst = max(abs(math.hypot(float(r["node1_ux_mm"]), float(r["node1_uy_mm"])) - 5 * float(r["time_ms"])) for r in rows)
print("ok" if worst < 1e-9 else f"off by {worst}")
PY
)
if [ "$ratio" = ok ]; then ok magnitude_of_columns; else fail magnitude_of_columns "$ratio"; fi
"$1" plot "$WORK/run" --x time_ms --y node1_wx -o "$WORK/bad.svg" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$WORK/bad.svg" ] && [ "$(wc -l <"$WORK/err")" -eq 1 ] && grep -q "history.csv:1: node1_wx: no such column" "$WORK/err"; then
  ok unknown_column
else
  fail unknown_column "rc $rc: $(snippet "$WORK/err")"
fi
"$1" plot "$WORK/none" --x time_ms --y node1_ux_mm -o "$WORK/bad.svg" 2>"$WORK/err"
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$WORK/bad.svg" ]; then ok missing_history; else fail missing_history "rc $rc"; fi

# The command line: labels one per folder (in either spelling, before or after -o), no empty
# column name in a list; a history of the header only names that history, not the plot.
BIN=$(abspath "$1")
R="$WORK/run"
expect_refused labels_too_many "command line" "--labels: 3 labels for 2 results folders" none \
  plot "$R" "$R" --x time_ms --y node1_ux_mm -o p.svg --labels a b c
expect_refused labels_too_few "command line" "--labels: 1 label for 2 results folders" none \
  plot "$R" "$R" --x time_ms --y node1_ux_mm --labels a -o p.svg
expect_refused labels_take_no_option "command line" "--labels: no label after it" none \
  plot "$R" "$R" --x time_ms --y node1_ux_mm --labels -o p.svg
expect_refused labels_took_the_folders "command line" "--labels: 4 labels for 0 results folders" none \
  plot --labels a b "$R" "$R" --x time_ms --y node1_ux_mm -o p.svg
expect_refused empty_column_name "command line" "--y: 'node1_ux_mm,' is not a column" none \
  plot "$R" --x time_ms --y node1_ux_mm, -o p.svg
if "$1" plot "$R" "$R" --x time_ms --y node1_ux_mm --labels a b -o "$WORK/ab.svg" 2>"$WORK/err" &&
  grep -q ">a<" "$WORK/ab.svg" && grep -q ">b<" "$WORK/ab.svg"; then
  ok labels_before_output
else
  fail labels_before_output "$(snippet "$WORK/err")"
fi
mkdir "$WORK/header-only"
head -1 "$R/history.csv" >"$WORK/header-only/history.csv"
expect_refused header_only "$WORK/header-only/history.csv" "no rows" none \
  plot "$WORK/header-only" --x time_ms --y node1_ux_mm -o p.svg
# What plot and report write: an SVG (a report an HTML page) and nothing else, so that neither
# replaces a results folder's own files (a review: "plot -o RUN/history.csv" overwrote the
# history, exit 0, and the folder could no longer be read); a magnitude of one unit only (mm
# with m/s plotted a number of no unit).
cp "$R/history.csv" "$WORK/history.before"
expect_refused plot_onto_history "command line" "-o: '$R/history.csv' is not an .svg file" none \
  plot "$R" --x time_ms --y node1_ux_mm -o "$R/history.csv"
expect_refused plot_onto_summary "command line" "is not an .svg file" none \
  plot "$R" --x time_ms --y node1_ux_mm -o "$R/summary.json"
expect_refused plot_png "command line" "-o: 'p.png' is not an .svg file" none \
  plot "$R" --x time_ms --y node1_ux_mm -o p.png
expect_refused report_onto_history "command line" "is not an .html file" none \
  report "$R" -o "$R/history.csv"
if cmp -s "$R/history.csv" "$WORK/history.before"; then ok results_untouched; else fail results_untouched "history.csv changed"; fi
expect_refused magnitude_of_two_units "command line" "node1_ux_mm and node1_vx_m_per_s are in different units" none \
  plot "$R" --x time_ms --y node1_ux_mm,node1_vx_m_per_s -o p.svg
if "$1" plot "$R" --x time_ms --y node1_ux_mm -o "$WORK/upper.SVG" 2>"$WORK/err"; then
  ok svg_in_capitals
else
  fail svg_in_capitals "$(snippet "$WORK/err")"
fi
finish
