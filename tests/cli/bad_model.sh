#!/usr/bin/env bash
# Bad-input contract of `macrocrash run` (model files and command line).
#
# usage: bad_model.sh MACROCRASH_BINARY BAD_MODEL_DIR
#
# For every "FILE|SUBSTRING" line of BAD_MODEL_DIR/expected.txt runs
#   macrocrash run BAD_MODEL_DIR/FILE -o out
# in an empty directory and checks: exit code 2, nothing on stdout, exactly one line on stderr of
# the form "FILE:LINE:COL: key: what is wrong" (line and column may be left out only for the
# empty and the binary file: "FILE: message") containing SUBSTRING, and that nothing at all was
# created (no out/ directory, no MODEL-results/ directory, no temporary file). Then a pre-existing
# output directory must survive a bad run unchanged, a bad model without -o must not create the
# default directory, and bad command-line values must be refused the same way.
#
# Prints "ok NAME" or "FAIL NAME: why" per case and a last line "N passed, M failed"; exits
# non-zero when any case failed.
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 MACROCRASH_BINARY BAD_MODEL_DIR" >&2
  exit 2
fi

. "$(dirname "$0")/lib.sh"

require_executable "$1"
use_bad_dir "$2"
BIN=$(abspath "$1")

make_work bad-model 30

# A small valid model for the command-line cases (a cantilever with a tip mass).
EXAMPLE="$WORK/valid.yaml"
cat >"$EXAMPLE" <<'YAML'
title: bad-model contract, valid model
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
members:
  - {nodes: [1, 2], type: beam, section: bar, elements: 4}
elements:
  - {type: mass, node: 2, mass: 1 kg}
fixed: [{nodes: [1], dofs: all}]
loads: [{node: 2, force: [0, -0.01 kN, 0], ramp: 0.5 ms}]
control: {end_time: 1 ms}
output: {nodes: [1, 2], elements: [1]}
YAML

# snippet FILE: the start of FILE on one line (carriage returns of a progress line blanked).
# refused ARGS...: expect_refused (lib.sh) with failure messages that show stdout and stderr
# as snippets.
refused() { expect_refused --extract snippet "$@"; }

# 1. Every bad model listed in expected.txt (and no bad model without a line there).
refuse_bad_model() { refused "$1" "$BAD/$1" "$2" "$3" run "$BAD/$1" -o out; }
expect_listed_refused 24 refuse_bad_model

# 2. A bad run must leave a pre-existing output directory alone (no new file, nothing changed).
name=keep-existing-output
dir="$WORK/keep"
mkdir -p "$dir/out/states"
echo keep >"$dir/out/summary.json"
echo keep >"$dir/out/history.csv"
echo keep >"$dir/out/states.pvd"
run_in "$dir" run "$BAD/11-node-without-mass.yaml" -o out
if [ "$rc" -ne 2 ]; then
  fail "$name" "exit code $rc, expected 2"
elif [ "$(cat "$dir/out/summary.json" 2>/dev/null)" != keep ] ||
  [ "$(cat "$dir/out/history.csv" 2>/dev/null)" != keep ] ||
  [ "$(cat "$dir/out/states.pvd" 2>/dev/null)" != keep ]; then
  fail "$name" "summary.json, history.csv or states.pvd no longer contains 'keep'"
elif [ "$(files_in "$dir/out")" != "history.csv states states.pvd summary.json " ] ||
  [ -n "$(files_in "$dir/out/states")" ] || [ "$(files_in "$dir")" != "out " ]; then
  fail "$name" "out/ holds: $(files_in "$dir/out"), out/states/ holds: $(files_in "$dir/out/states")"
else
  ok "$name"
fi

# 3. Without -o a bad model must not create the default directory MODEL-results either.
name=no-default-directory
dir="$WORK/default"
mkdir "$dir"
cp "$BAD/24-output-missing-element.yaml" "$dir/model.yaml"
run_in "$dir" run model.yaml
if [ "$rc" -ne 2 ]; then
  fail "$name" "exit code $rc, expected 2"
elif [ "$(files_in "$dir")" != "model.yaml " ]; then
  fail "$name" "directory holds: $(files_in "$dir")"
else
  ok "$name"
fi

# 4. The valid model the command-line cases use must itself pass, or they would prove nothing.
name=valid-model-accepted
dir="$WORK/valid"
mkdir "$dir"
run_in "$dir" run "$EXAMPLE" -o out --quiet
if [ "$rc" -ne 0 ] || [ -s "$err" ] || [ -s "$out" ] || [ ! -s "$dir/out/summary.json" ] ||
  [ ! -s "$dir/out/history.csv" ] || [ ! -s "$dir/out/states.pvd" ]; then
  fail "$name" "exit code $rc, stderr: $(snippet "$err"), files: $(files_in "$dir/out" 2>/dev/null)"
else
  ok "$name"
fi

# 5. Bad command-line values, on the valid model: "command line: --option: ...", as every
# option error.
refused option-threads-zero "command line" "--threads" none run "$EXAMPLE" -o out --threads 0
refused option-threads-too-many "command line" "--threads" none \
  run "$EXAMPLE" -o out --threads 100000
refused option-threads-not-a-number "command line" "--threads" none \
  run "$EXAMPLE" -o out --threads two
refused missing-model-file "$WORK/no-such-model.yaml" "cannot open" optional \
  run "$WORK/no-such-model.yaml" -o out
# A directory is not a model file; the message must say so rather than call it empty.
mkdir "$WORK/model.d"
refused model-is-a-directory "$WORK/model.d" "directory" optional run "$WORK/model.d" -o out

# -o under an existing regular file: the directory cannot be created; the file stays as it was.
for target in file/sub file; do
  refused --keep file "output-under-regular-file-${target//\//-}" "command line" \
    "-o: cannot create the directory '$target'" none run "$EXAMPLE" -o "$target"
done
finish
