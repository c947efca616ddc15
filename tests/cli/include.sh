#!/usr/bin/env bash
# `include:` in model files: the same model in one file and split into a structure file and a
# load-case file that includes it runs to the same history, bit for bit; an error in the
# included file names that file, its line and its key (an empty key too); a key given in both
# files, a missing included file, a directory, the file itself and an included file that
# includes another are refused at the including file's line; every refusal is one line, exit
# code 2, nothing written.
# usage: include.sh MACROCRASH_BINARY
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
BIN=$(abspath "$1")
make_work include 60
mkdir -p "$WORK/cases/parts"
cat >"$WORK/cases/parts/bar.yaml" <<'YAML'
# a cantilever with a tip mass: the structure
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements:
  - {type: beam, nodes: [1, 2], section: bar}
  - {type: mass, node: 2, mass: 1 kg}
fixed: [{nodes: [1], dofs: all}]
YAML
cat >"$WORK/cases/loadcase.yaml" <<'YAML'
include: parts/bar.yaml
title: tip pushed sideways
initial_velocity: [{nodes: [2], velocity: [0, 2 m/s, 0]}]
control: {end_time: 5 ms}
output: {nodes: [2], history_interval: 0.05 ms}
YAML
{ cat "$WORK/cases/parts/bar.yaml"; grep -v '^include:' "$WORK/cases/loadcase.yaml"; } >"$WORK/cases/single.yaml"
(cd "$WORK/cases" && "$BIN" run loadcase.yaml -o split --quiet && "$BIN" run single.yaml -o single --quiet)
if cmp -s "$WORK/cases/split/history.csv" "$WORK/cases/single/history.csv"; then
  ok same_model_two_ways
else
  fail same_model_two_ways "the split model's history differs from the single file's"
fi

# refused FILE_CONTENT PREFIX SUBSTRING NAME [EXTRA_FILE EXTRA_CONTENT]
refused() {
  local dir="$WORK/bad.$4"
  mkdir -p "$dir/parts"
  printf '%s\n' "$1" >"$dir/model.yaml"
  if [ $# -ge 6 ]; then printf '%s\n' "$6" >"$dir/$5"; fi
  local before
  before=$(files_in "$dir")
  run_in "$dir" run model.yaml -o out
  local why
  why=$(stderr_problem "$2" "$3" required)
  if [ "$rc" -ne 2 ]; then
    fail "$4" "exit $rc, expected 2: $(snippet "$err")"
  elif [ -s "$out" ]; then
    fail "$4" "stdout not empty"
  elif [ -n "$why" ]; then
    fail "$4" "$why"
  elif [ "$(files_in "$dir")" != "$before" ]; then
    fail "$4" "it wrote files: $(files_in "$dir")"
  else
    ok "$4"
  fi
}
refused "include: parts/none.yaml
control: {end_time: 1 ms}" model.yaml "include: no file 'parts/none.yaml'" missing_included_file
refused "include: parts/bar.yaml
nodes: {3: [0, 0, 0]}
control: {end_time: 1 ms}" model.yaml "nodes: also given in the included file 'parts/bar.yaml'" key_in_both parts/bar.yaml "$(cat "$WORK/cases/parts/bar.yaml")"
refused "include: parts/bar.yaml
control: {end_time: 1 ms}" parts/bar.yaml "sections.bar.width" error_in_included_file parts/bar.yaml "$(sed 's/width: 10 mm/width: -10 mm/' "$WORK/cases/parts/bar.yaml")"
refused "include: parts/bar.yaml
control: {end_time: 1 ms}" parts/bar.yaml "include: an included file cannot include another" nested_include parts/bar.yaml "include: other.yaml
$(cat "$WORK/cases/parts/bar.yaml")"
refused "include: model.yaml
control: {end_time: 1 ms}" model.yaml "include: a file cannot include itself" self_include
refused "include: parts
control: {end_time: 1 ms}" model.yaml "include: 'parts' is a directory, not a file" directory_include
# An empty key of the included file, at its line there (not the next line's, as "a map").
refused "include: parts/bar.yaml
control: {end_time: 1 ms}" parts/bar.yaml "parts/bar.yaml:1:1: output: expected a map, got nothing" \
  empty_key_in_included_file parts/bar.yaml "output:
$(cat "$WORK/cases/parts/bar.yaml")"
finish
