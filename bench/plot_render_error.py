#!/usr/bin/env python3
"""Plots run time against error from the CSV of diaphane-bench-render (--csv), as an SVG.

Usage: bench/plot_render_error.py RESULTS.csv OUT.svg

x: median frame time (ms) of the GL renderer; y: RMSE (LSB, log scale) of its 8-bit image vs the CPU
fine reference; one series per variant (corrected, paper), each point labelled with its step;
solid: the whole image, dashed: off the viewport diagonal (when the CSV has it). The
implementation error at the default step (the corrected renderer against the reference at the
GPU's exact sampling, whole image) is drawn as a grey dotted line. Python 3 standard library
only.
"""
import csv
import math
import sys
from xml.sax.saxutils import escape

WIDTH, HEIGHT = 640, 400
LEFT, RIGHT, TOP, BOTTOM = 60, 190, 40, 60
COLORS = {"corrected": "#1f77b4", "paper": "#d62728"}


def nice_ticks(high, count=5):
    """Round tick values from 0 to at least `high`."""
    if high <= 0:
        return [0.0, 1.0]
    raw = high / count
    magnitude = 10 ** math.floor(math.log10(raw))
    step = next(m * magnitude for m in (1, 2, 2.5, 5, 10) if m * magnitude >= raw)
    ticks = [0.0]
    while ticks[-1] < high:
        ticks.append(ticks[-1] + step)
    return ticks


def log_ticks(low, high):
    """1-2-5 ticks over whole decades from below `low` to above `high`."""
    first = math.floor(math.log10(low))
    last = math.ceil(math.log10(high))
    ticks = [m * 10.0 ** e for e in range(first, last + 1) for m in (1, 2, 5)]
    return [t for t in ticks if 10.0 ** first <= t <= 10.0 ** last]


def label(value):
    return f"{value:g}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    series = {}
    off_diagonal = {}
    implementation = None
    size = ""
    for row in rows:
        if row["section"] == "error" and row["rmse_lsb"]:
            series.setdefault(row["variant"], []).append(
                (float(row["wall_ms_median"]), float(row["rmse_lsb"]), float(row["step_mm"])))
            if row.get("off_diagonal_rmse_lsb"):
                off_diagonal.setdefault(row["variant"], []).append(
                    (float(row["wall_ms_median"]), float(row["off_diagonal_rmse_lsb"]),
                     float(row["step_mm"])))
            size = f'{row["width"]} x {row["height"]}'
        elif (row["section"] == "implementation" and row["rmse_lsb"]
              and abs(float(row["step_factor"]) - 0.5) < 1e-9):
            implementation = float(row["rmse_lsb"])
    if not series:
        sys.exit("no 'error' rows in " + sys.argv[1])
    points = [p for values in series.values() for p in values]
    x_ticks = nice_ticks(max(p[0] for p in points) * 1.05)
    # (y ticks below, on a log scale: the two variants lie an order of magnitude apart)
    all_points = points + [p for values in off_diagonal.values() for p in values]
    y_values = [p[1] for p in all_points] + ([implementation] if implementation else [])
    y_ticks = log_ticks(max(min(y for y in y_values if y > 0), 1e-3), max(y_values))
    plot_w = WIDTH - LEFT - RIGHT
    plot_h = HEIGHT - TOP - BOTTOM

    def px(x):
        return LEFT + plot_w * x / x_ticks[-1]

    def py(y):  # logarithmic
        low, high = math.log10(y_ticks[0]), math.log10(y_ticks[-1])
        return TOP + plot_h * (1.0 - (math.log10(max(y, y_ticks[0])) - low) / (high - low))

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
           f'viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">',
           f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>',
           f'<text x="{LEFT}" y="22" font-size="14">Run time against error, hybrid translucent '
           f'(0.4), {escape(size)}</text>']
    for x in x_ticks:
        out.append(f'<line x1="{px(x):.1f}" y1="{TOP}" x2="{px(x):.1f}" y2="{TOP + plot_h}" '
                   f'stroke="#e0e0e0"/>')
        out.append(f'<text x="{px(x):.1f}" y="{TOP + plot_h + 16}" text-anchor="middle">'
                   f'{label(x)}</text>')
    for y in y_ticks:
        out.append(f'<line x1="{LEFT}" y1="{py(y):.1f}" x2="{LEFT + plot_w}" y2="{py(y):.1f}" '
                   f'stroke="#e0e0e0"/>')
        out.append(f'<text x="{LEFT - 6}" y="{py(y) + 4:.1f}" text-anchor="end">{label(y)}</text>')
    out.append(f'<rect x="{LEFT}" y="{TOP}" width="{plot_w}" height="{plot_h}" fill="none" '
               f'stroke="black"/>')
    out.append(f'<text x="{LEFT + plot_w / 2}" y="{HEIGHT - 20}" text-anchor="middle">median '
               f'frame time (ms)</text>')
    out.append(f'<text x="18" y="{TOP + plot_h / 2}" text-anchor="middle" '
               f'transform="rotate(-90 18 {TOP + plot_h / 2})">RMSE vs fine reference (LSB, log)</text>')
    if implementation is not None:
        out.append(f'<line x1="{LEFT}" y1="{py(implementation):.1f}" x2="{LEFT + plot_w}" '
                   f'y2="{py(implementation):.1f}" stroke="#555" stroke-dasharray="2,3"/>')
    legend_y = TOP + 10
    for dashed, group in ((False, series), (True, off_diagonal)):
        for variant, values in sorted(group.items()):
            color = COLORS.get(variant, "black")
            values.sort(key=lambda p: p[2])
            path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y, _ in values)
            dash = ' stroke-dasharray="6,4"' if dashed else ""
            out.append(f'<polyline points="{path}" fill="none" stroke="{color}" '
                       f'stroke-width="1.5"{dash}/>')
            below = variant == "paper"  # the upper curve: labels under its points
            for k, (x, y, step) in enumerate(values):
                dy = (14 + 11 * (k % 2)) if below else -6
                if dashed:
                    out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3.5" fill="white" '
                               f'stroke="{color}" stroke-width="1.5"/>')
                else:
                    out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="4" fill="{color}"/>')
                out.append(f'<text x="{px(x) + 4:.1f}" y="{py(y) + dy:.1f}" fill="{color}" '
                           f'font-size="10">{label(step)} mm</text>')
            out.append(f'<line x1="{LEFT + plot_w + 8}" y1="{legend_y}" x2="{LEFT + plot_w + 26}" '
                       f'y2="{legend_y}" stroke="{color}" stroke-width="1.5"{dash}/>')
            name = variant + (", off diagonal" if dashed else "")
            out.append(f'<text x="{LEFT + plot_w + 30}" y="{legend_y + 4}" font-size="11">'
                       f'{escape(name)}</text>')
            legend_y += 20
    if implementation is not None:
        out.append(f'<line x1="{LEFT + plot_w + 8}" y1="{legend_y}" x2="{LEFT + plot_w + 26}" '
                   f'y2="{legend_y}" stroke="#555" stroke-dasharray="2,3"/>')
        for k, text in enumerate(("implementation", "error, default step")):
            out.append(f'<text x="{LEFT + plot_w + 30}" y="{legend_y + 4 + 14 * k}" '
                       f'font-size="11">{text}</text>')
    out.append("</svg>")
    with open(sys.argv[2], "w") as svg:
        svg.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
