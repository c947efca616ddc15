#!/usr/bin/env bash
# `macrocrash report` opened in a real browser (headless Chromium): the drop tower example and
# the front module's full-frontal run (a wall, a rigid body, parts, joints; it stops at the
# rebound, about 44 ms, in a fraction of a second) get their reports, and each page, once loaded, must raise no console
# error or uncaught exception (the page's own record and Chromium's log) and its self-check
# (<pre id="report-selfcheck">, written by the page's script) must show every plot with points,
# every deformed frame with members in both views and the 3-D view drawn (WebGL calls and
# pixels that are not the background). The drop tower, without walls, bodies or parts, must get
# its energy plots and none of the others; a copy of the front module's folder with the
# crash-pulse block and columns added by hand gets the crash table and the deceleration plot. The first screen of the front module's report is
# a real picture (PNG 1280 x 900, hundreds of different rows). Also: a folder that is not a results folder is
# one line `DIR: ...`, exit 2, nothing written; without three.js the report is still written,
# says so, and one line on stderr notes it.
# usage: report_browser.sh MACROCRASH_BINARY EXAMPLES_DIR
set -u
. "$(dirname "$0")/lib.sh"
require_executable "$1"
BIN=$(abspath "$1")
make_work report 120
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
  fail setup "chromium is not installed: MACROCRASH_WITH_BROWSER=1 bash scripts/setup.sh (bash scripts/test.sh does it)"
  finish
fi

"$BIN" run "$2/drop-tower/model.yaml" -o "$WORK/drop" --quiet || fail run_drop_tower "exit $?"
"$BIN" run "$2/front-module/full-frontal.yaml" -o "$WORK/front" --quiet || fail run_front_module "exit $?"

# The crash-pulse block and columns (`crash` in summary.json, crash_* in history.csv), added by
# hand to a copy of the front module's folder: the report shows the table and the
# deceleration plot, and takes the c.g. curves from the crash columns.
cp -r "$WORK/front" "$WORK/crash"
python3 - "$WORK/crash" <<'PY' || fail crash_folder "could not write the crash columns"
import csv, json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
s["crash"] = {"body": "cell", "dynamic_crush_mm": 521.6, "time_of_dynamic_crush_ms": 44.1,
              "time_to_zero_velocity_ms": 44.0, "rebound_velocity_m_per_s": 0.002,
              "peak_deceleration_g": 61.2, "peak_deceleration_cfc60_g": 48.5,
              "mean_deceleration_g": 35.9, "olc_g": 27.3}
json.dump(s, open(f"{d}/summary.json", "w"))
rows = list(csv.reader(open(f"{d}/history.csv")))
h = rows[0]
vx, ux = h.index("body_cell_vx_m_per_s"), h.index("body_cell_ux_mm")
with open(f"{d}/history.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(h + ["crash_velocity_m_per_s", "crash_displacement_mm", "crash_deceleration_g", "crash_deceleration_cfc60_g"])
    prev = None
    for r in rows[1:]:
        t, v = float(r[0]), float(r[vx])
        a = 0.0 if prev is None or t == prev[0] else (v - prev[1]) / (t - prev[0]) / 9.81
        prev = (t, v)
        w.writerow(r + [-v, -float(r[ux]), a, 0.8 * a])
PY

# Bad input.
expect_refused not_a_folder missing "no such folder" none report missing
expect_refused no_summary . "no summary.json" none report .
expect_refused --keep summary.json no_history . "no history.csv" none report .
expect_refused no_output_directory "command line" "-o: no directory 'nowhere'" none \
  report "$WORK/drop" -o nowhere/report.html
mkdir "$WORK/broken"
echo '{"title": ' >"$WORK/broken/summary.json"
echo 'time_ms' >"$WORK/broken/history.csv"
run_in "$WORK" report broken
why=$(stderr_problem broken/summary.json "not valid JSON" none)
if [ "$rc" -eq 2 ] && [ -z "$why" ] && [ ! -e "$WORK/broken/report.html" ]; then
  ok broken_summary
else
  fail broken_summary "rc $rc $why"
fi

# The reports.
if "$BIN" report "$WORK/drop" >"$WORK/out" 2>"$WORK/err" && [ -s "$WORK/drop/report.html" ] &&
  [ ! -s "$WORK/err" ]; then
  ok report_drop_tower_default_path
else
  fail report_drop_tower_default_path "$(snippet "$WORK/err")"
fi
if "$BIN" report "$WORK/front" -o "$WORK/front.html" >"$WORK/out" 2>"$WORK/err" &&
  [ -s "$WORK/front.html" ] && [ ! -s "$WORK/err" ]; then
  ok report_front_module
else
  fail report_front_module "$(snippet "$WORK/err")"
fi
if "$BIN" report "$WORK/crash" >"$WORK/out" 2>"$WORK/err" &&
  grep -q "Occupant load criterion, OLC (g)</th><td>27.3" "$WORK/crash/report.html"; then
  ok report_crash_block
else
  fail report_crash_block "$(snippet "$WORK/err")"
fi
if grep -q "wall_wall_force_kN" "$WORK/front/history.csv" && grep -q 'id="states-data"' "$WORK/front.html"; then
  ok three_js_inlined
else
  fail three_js_inlined "no 3-D data in the front module's report"
fi
MACROCRASH_THREE_JS="$WORK/none.js" "$BIN" report "$WORK/drop" -o "$WORK/no3d.html" >"$WORK/out" 2>"$WORK/err"
rc=$?
if [ $rc -eq 0 ] && [ "$(wc -l <"$WORK/err")" -eq 1 ] && grep -q "no three.js" "$WORK/err" &&
  grep -q "libjs-three" "$WORK/no3d.html" && ! grep -q 'id="states-data"' "$WORK/no3d.html" &&
  grep -q 'class="frame"' "$WORK/no3d.html"; then
  ok without_three_js
else
  fail without_three_js "rc $rc: $(snippet "$WORK/err")"
fi

# browse NAME HTML: Chromium's DOM after the page ran (WORK/NAME.dom) and its log (NAME.log).
browse() {
  "${TIMEOUT[@]}" "$CHROMIUM" --headless --no-sandbox --disable-gpu --use-angle=swiftshader \
    --enable-unsafe-swiftshader --user-data-dir="$WORK/profile-$1" --no-first-run \
    --enable-logging=stderr --v=0 --window-size=1280,900 --virtual-time-budget=10000 \
    --dump-dom "file://$2" >"$WORK/$1.dom" 2>"$WORK/$1.log"
}
# The console lines of Chromium's log but the WebGL driver's performance notes (a GPU stall when
# the page or the browser reads pixels back), and any uncaught exception.
console_problems() {
  grep -E "CONSOLE|Uncaught" "$1" | grep -v "GL Driver Message (OpenGL, Performance" | head -3
}
browse drop "$WORK/drop/report.html"
browse front "$WORK/front.html"
browse crash "$WORK/crash/report.html"
for name in drop front crash; do
  problems=$(console_problems "$WORK/$name.log")
  if [ -z "$problems" ]; then ok "${name}_console_clean"; else fail "${name}_console_clean" "$problems"; fi
done
relay selfcheck python3 - "$WORK" <<'PY'
import html, json, re, sys
work = sys.argv[1]
header = open(f"{work}/front/history.csv").readline().strip().split(",")
expect = {
    # plots that must be there, and plots that must not
    "drop": ({"energy", "energy_error"}, {"force", "velocity", "displacement", "deceleration", "part_energy"}),
    "front": ({"force", "velocity", "displacement", "energy", "energy_error", "part_energy"}
              | ({"deceleration"} if "crash_deceleration_g" in header else set()), set()),
    "crash": ({"force", "velocity", "displacement", "deceleration", "energy", "energy_error", "part_energy"}, set()),
}
for name, (present, absent) in expect.items():
    dom = open(f"{work}/{name}.dom").read()
    m = re.search(r'<pre id="report-selfcheck"[^>]*>(.*?)</pre>', dom, re.S)
    if not m or not m.group(1).strip():
        print(f"FAIL {name}_selfcheck: the page wrote no self-check (its script did not run to the end)")
        continue
    v = json.loads(html.unescape(m.group(1)))
    print(f"ok {name}_selfcheck" if not v["errors"] else f"FAIL {name}_selfcheck: page errors {v['errors'][:3]}")
    plots = v["plots"]
    empty = [p for p, n in plots.items() if n < 2]
    missing = sorted(present - set(plots))
    extra = sorted(absent & set(plots))
    if missing or extra or empty:
        print(f"FAIL {name}_plots: missing {missing}, not applicable but shown {extra}, empty {empty}")
    else:
        print(f"ok {name}_plots")
    frames = v["frames"]
    bad = [f for f in frames if len(f["segments"]) != 2 or min(f["segments"]) < 1]
    times = [f["time_ms"] for f in frames]
    if len(frames) < 4 or bad or times[0] != 0:
        print(f"FAIL {name}_frames: {len(frames)} frames at {times}, empty: {bad}")
    else:
        print(f"ok {name}_frames")
    g = v["view3d"] or {}
    if g.get("status") != "ok" or g.get("calls", 0) < 1 or g.get("lit_pixels", 0) < 200 or g.get("states", 0) < 2:
        print(f"FAIL {name}_view3d: {g}")
    else:
        print(f"ok {name}_view3d")
crash = open(f"{work}/crash.dom").read()
if "Centre-of-gravity velocity (crash body)" in crash and "Peak deceleration, CFC 60 (g)" in crash:
    print("ok crash_columns_used")
else:
    print("FAIL crash_columns_used: the c.g. plots do not come from the crash columns, or no crash table")
PY

# The first screen, as a PNG: its size, and that it is not one colour.
"${TIMEOUT[@]}" "$CHROMIUM" --headless --no-sandbox --disable-gpu --use-angle=swiftshader \
  --enable-unsafe-swiftshader --user-data-dir="$WORK/profile-shot" --no-first-run \
  --hide-scrollbars --window-size=1280,900 --virtual-time-budget=10000 \
  --screenshot="$WORK/front.png" "file://$WORK/front.html" >/dev/null 2>"$WORK/shot.log"
relay screenshot python3 - "$WORK/front.png" <<'PY'
import struct, sys, zlib
try:
    data = open(sys.argv[1], "rb").read()
except OSError:
    print("FAIL screenshot: no PNG written")
    sys.exit(0)
if data[:8] != b"\x89PNG\r\n\x1a\n" or len(data) < 20000:
    print(f"FAIL screenshot: not a PNG or too small ({len(data)} bytes)")
    sys.exit(0)
pos, idat, ihdr = 8, b"", None
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        ihdr = struct.unpack(">IIBBBBB", body)
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
w, h, depth, colour = ihdr[:4]
bpp = {2: 3, 6: 4}.get(colour)
if (w, h) != (1280, 900) or depth != 8 or bpp is None:
    print(f"FAIL screenshot: {w} x {h}, depth {depth}, colour type {colour}")
    sys.exit(0)
raw, stride = zlib.decompress(idat), w * bpp
# A picture of one colour filters every row (but the first) to the same bytes: count the
# distinct rows, and the rows that differ from their neighbour, without decoding the filters.
rows = [raw[y * (stride + 1):(y + 1) * (stride + 1)] for y in range(h)]
distinct = len(set(rows))
if len(raw) != h * (stride + 1) or distinct < 150:
    print(f"FAIL screenshot: {distinct} distinct rows of {h}")
else:
    print("ok screenshot")
PY
finish
