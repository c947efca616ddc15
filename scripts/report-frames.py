#!/usr/bin/env python3
"""Cut frames of a `macrocrash report` page into one SVG for a README: the top and side views
of the deformed structure at the given times, one row per time.

    python3 scripts/report-frames.py report.html 0 40 80 -o deformed.svg
"""
import argparse
import re
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report")
    ap.add_argument("times", nargs="+", type=float, help="frame times, ms")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    html = open(a.report, encoding="utf-8").read()
    frames = {}
    for m in re.finditer(r'<div class="frame" data-time="([^"]+)">(.*?)</div>\s*</div>', html, re.S):
        views = re.findall(r'(<svg class="frame-(?:top|side)".*?</svg>)', m.group(2), re.S)
        if len(views) == 2:
            frames[float(m.group(1))] = views
    if not frames:
        sys.exit(f"{a.report}: no frames found (is it a macrocrash report?)")
    rows, y, width = [], 0.0, 0.0
    for t in a.times:
        near = min(frames, key=lambda f: abs(f - t))
        if abs(near - t) > 0.5:  # states are written at the first step past each interval
            sys.exit(f"{a.report}: no frame at {t:g} ms (frames: {', '.join(f'{f:g}' for f in sorted(frames))})")
        top, side = frames[near]
        w_top, h_top = (float(v) for v in re.search(r'width="([\d.]+)" height="([\d.]+)"', top).groups())
        w_side, h_side = (float(v) for v in re.search(r'width="([\d.]+)" height="([\d.]+)"', side).groups())
        rows.append(f'<text x="4" y="{y + 16:.1f}" font-family="sans-serif" font-size="14">t = {t:g} ms</text>')
        rows.append(f'<g transform="translate(0,{y + 22:.1f})">{top}</g>')
        rows.append(f'<g transform="translate({w_top + 16:.1f},{y + 22:.1f})">{side}</g>')
        width = max(width, w_top + 16 + w_side)
        y += 22 + max(h_top, h_side) + 10
    with open(a.output, "w", encoding="utf-8") as out:
        out.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{y:.0f}" '
                  f'viewBox="0 0 {width:.0f} {y:.0f}">\n<rect width="100%" height="100%" fill="white"/>\n')
        out.write("\n".join(rows) + "\n</svg>\n")


if __name__ == "__main__":
    main()
