#!/usr/bin/env bash
# Bad-input contract of `macrocrash section` (docs: "Errors and exit codes").
#
# usage: bad_input.sh MACROCRASH_BINARY BAD_DIR
#
# For every "FILE|SUBSTRING" line of BAD_DIR/expected.txt runs
#   macrocrash section BAD_DIR/FILE --json out.json --csv out.csv --crush 100mm
# in an empty directory and checks: exit code 2, nothing on stdout, exactly one line on stderr of
# the form "FILE:LINE:COL: key: what is wrong" (line and column may be left out only for the
# empty and the binary file: "FILE: message") containing SUBSTRING, and that no file at all (no
# out.json, out.csv or temporary file) was created. Then a pre-existing output file must survive
# a bad run unchanged, and bad command-line values must be refused the same way.
#
# Prints "ok NAME" or "FAIL NAME: why" per case and a last line "N passed, M failed"; exits
# non-zero when any case failed.
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 MACROCRASH_BINARY BAD_DIR" >&2
  exit 2
fi

. "$(dirname "$0")/lib.sh"

require_executable "$1"
use_bad_dir "$2"
BIN=$(abspath "$1")

make_work bad-input 10

# A valid section for the command-line cases (the square tube of examples/square-tube).
EXAMPLE="$WORK/valid.yaml"
cat >"$EXAMPLE" <<'YAML'
section:
  shape: rectangle
  width: 54 mm
  height: 54 mm
  thickness: 1.4 mm
  length: 1400 mm
material:
  E: 210 GPa
  density: 7850 kg/m^3
  yield: 250 MPa
YAML

# 1. Every bad file listed in expected.txt (and no bad file without a line there).
refuse_bad_file() {
  expect_refused "$1" "$BAD/$1" "$2" "$3" \
    section "$BAD/$1" --json out.json --csv out.csv --crush 100mm
}
expect_listed_refused 24 refuse_bad_file

# 2. A bad run must leave pre-existing output files alone (no truncation, no temporary files).
name=keep-existing-output
dir="$WORK/keep"
mkdir "$dir"
echo keep >"$dir/out.json"
echo keep >"$dir/out.csv"
run_in "$dir" section "$BAD/11-negative-thickness.yaml" --json out.json --csv out.csv --crush 100mm
if [ "$rc" -ne 2 ]; then
  fail "$name" "exit code $rc, expected 2"
elif [ "$(cat "$dir/out.json" 2>/dev/null)" != keep ] || [ "$(cat "$dir/out.csv" 2>/dev/null)" != keep ]; then
  fail "$name" "out.json or out.csv no longer contains 'keep'"
elif [ "$(files_in "$dir")" != "out.csv out.json " ]; then
  fail "$name" "directory holds: $(files_in "$dir")"
else
  ok "$name"
fi

# 3. The valid file the command-line cases use must itself pass, or they would prove nothing.
name=valid-file-accepted
dir="$WORK/valid"
mkdir "$dir"
run_in "$dir" section "$EXAMPLE" --json out.json --csv out.csv --crush 100mm
if [ "$rc" -ne 0 ] || [ -s "$err" ] || [ ! -s "$dir/out.json" ] || [ ! -s "$dir/out.csv" ]; then
  fail "$name" "exit code $rc, stderr: $(head -c 300 "$err" | tr '\n' '|'), files: $(files_in "$dir")"
else
  ok "$name"
fi

# 4. Bad command-line values, on a valid file: "command line: --option: message".
cl() { expect_refused "$1" "command line" "$2" none section "$EXAMPLE" --json out.json "${@:3}"; }
cl option-crush-mass "--crush: expected a length" --crush 3kg --csv out.csv
cl option-velocity-not-a-number "--velocity: expected a number" --velocity abc
cl option-mass-without-velocity "--mass: a striking mass needs --velocity" --mass 10kg
cl option-velocity-too-fast "--velocity: at most 10000 m/s" --velocity 20000m/s
cl option-crush-zero "--crush: must be positive" --crush 0
cl option-crush-negative "--crush: must be positive" --crush -5mm
cl option-crush-nan "--crush:" --crush nan
cl option-crush-too-long "--crush: at most 100000 mm" --crush 1e8mm --csv out.csv
cl option-length-wrong-dimension "--length: expected a length" --length 3kg
cl option-csv-without-crush "--csv: the force-crush curve needs --crush" --csv out.csv
# A CLI11-checked option must follow the same one-line rule.
expect_refused option-curve-points-too-few "command line" "--curve-points" none \
  section "$EXAMPLE" --json out.json --csv out.csv --crush 100mm --curve-points 1
expect_refused missing-file "$WORK/no-such-file.yaml" "cannot open" optional \
  section "$WORK/no-such-file.yaml" --json out.json --csv out.csv --crush 100mm

# An output that cannot be written must not leave the other output behind.
name=unwritable-json-leaves-no-csv
dir="$WORK/unwritable"
mkdir "$dir"
run_in "$dir" section "$EXAMPLE" --json no-such-dir/out.json --csv out.csv --crush 100mm
if [ "$rc" -eq 0 ]; then
  fail "$name" "exit code 0 although no-such-dir/out.json cannot be written"
elif [ "$(wc -l <"$err")" -ne 1 ] || ! grep -q "no-such-dir/out.json" "$err"; then
  fail "$name" "expected one stderr line naming no-such-dir/out.json, got: $(head -c 300 "$err" | tr '\n' '|')"
elif [ -n "$(files_in "$dir")" ]; then
  fail "$name" "exit code $rc but created files: $(files_in "$dir")"
else
  ok "$name"
fi
finish
