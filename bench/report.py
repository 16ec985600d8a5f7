#!/usr/bin/env python3
"""Summarises the CSV fixedgl_bench writes (one row per scene and run).

    bench/report.py CSV [--svg PATH]

Prints one markdown table with every run side by side and, with --svg, draws
time against error: one point per scene and FixedGL precision mode (x: ms per
frame, log scale; y: mean error against refgl's double-precision image, in
8-bit units), with llvmpipe's point for the same scene in grey. Only the
standard library: matplotlib is not assumed.
"""
import argparse
import csv
import math
import sys
from collections import OrderedDict

# The run fixedgl_bench labels from its environment, in table order.
RUN_TITLES = OrderedDict([
    ("equal", "equal threads: llvmpipe LP_NUM_THREADS=1"),
    ("default", "default threads: llvmpipe"),
    ("softpipe", "softpipe"),
])


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def runs_in(rows):
    seen = OrderedDict((r["run"], r) for r in rows)
    known = [run for run in RUN_TITLES if run in seen]
    return known + [run for run in seen if run not in RUN_TITLES]


def run_title(run, rows):
    row = next(r for r in rows if r["run"] == run)
    base = RUN_TITLES.get(run, run)
    if run == "equal":
        return base
    if run == "softpipe":
        return f"{base} (FixedGL {row['fixedgl_threads']})"
    return f"{base} ({row['osmesa_threads']}, FixedGL {row['fixedgl_threads']})"


def cell(row):
    if row is None:
        return "-"
    fixedgl, osmesa = float(row["fixedgl_ms"]), float(row["osmesa_ms"])
    return f"{fixedgl:.2f} / {osmesa:.2f} ({float(row['speedup']):.2f}x)"


def error_cell(row):
    if row is None or not row["fixedgl_error_mean"]:
        return "-"
    return f"{float(row['fixedgl_error_mean']):.3f} / {float(row['osmesa_error_mean']):.3f}"


def print_table(rows):
    runs = runs_in(rows)
    by_key = {(r["scene"], r["mode"], r["run"]): r for r in rows}
    keys = list(OrderedDict(((r["scene"], r["mode"]), None) for r in rows))
    print("FixedGL ms / OSMesa ms (speed-up = OSMesa time / FixedGL time); the equal run gives "
          "each one thread, the others their default counts (in the column titles). Pixels "
          "differing from llvmpipe: colour/depth. Error: mean |byte - 255*exact| against refgl, "
          "FixedGL / llvmpipe.\n")
    head = ["scene", "mode"] + [run_title(run, rows) for run in runs]
    head += ["px != llvmpipe", "error vs exact"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for scene, mode in keys:
        cells = [scene, mode] + [cell(by_key.get((scene, mode, run))) for run in runs]
        # Exactness and error are llvmpipe's: from the first llvmpipe run present.
        ref = next((by_key[(scene, mode, run)] for run in runs
                    if run != "softpipe" and (scene, mode, run) in by_key), None)
        mismatch = "-" if ref is None else \
            f"{ref['mismatching_color_pixels']}/{ref['mismatching_depth_pixels']}"
        cells += [mismatch, error_cell(ref)]
        print("| " + " | ".join(cells) + " |")


def print_pairs(rows):
    """Feature-off scenes against their baselines, per run: 1.00 costs nothing."""
    by_key = {(r["scene"], r["mode"], r["run"]): r for r in rows}
    pairs = [r for r in rows if r.get("baseline")]
    if not pairs:
        return
    print("\nFeature-off pairs: ms of the scene / ms of its baseline, each library timing "
          "the two alternately, FixedGL and OSMesa (1.00: the feature costs nothing).\n")
    print("| scene | baseline | " + " | ".join(runs_in(rows)) + " |")
    print("|" + "---|" * (2 + len(runs_in(rows))))
    for scene, mode, baseline in OrderedDict(((r["scene"], r["mode"], r["baseline"]), None)
                                             for r in pairs):
        cells = [scene, baseline]
        for run in runs_in(rows):
            a, b = by_key.get((scene, mode, run)), by_key.get((baseline, mode, run))
            if a is None or b is None:
                cells.append("-")
                continue
            if a.get("fixedgl_pair_ratio"):  # the two timed alternately
                f, o = float(a["fixedgl_pair_ratio"]), float(a["osmesa_pair_ratio"])
            else:  # an older CSV: the two scenes' own medians
                f = float(a["fixedgl_ms"]) / float(b["fixedgl_ms"])
                o = float(a["osmesa_ms"]) / float(b["osmesa_ms"])
            cells.append(f"{f:.2f} / {o:.2f}")
        print("| " + " | ".join(cells) + " |")


# --- The SVG plot -----------------------------------------------------------

WIDTH, HEIGHT = 900, 560
LEFT, RIGHT, TOP, BOTTOM = 70, 220, 40, 60
MODE_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]


def log_ticks(lo, hi):
    ticks = []
    for exponent in range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1):
        for m in (1, 2, 5):
            t = m * 10 ** exponent
            if lo <= t <= hi:
                ticks.append(t)
    return ticks


class Axes:
    """Maps ms (log x) and error (linear y) to SVG coordinates."""

    def __init__(self, times, errors):
        self.x0, self.x1 = min(times) / 1.5, max(times) * 1.5
        self.y1 = max(max(errors) * 1.15, 0.05)

    def x(self, ms):
        span = math.log10(self.x1) - math.log10(self.x0)
        return LEFT + (math.log10(ms) - math.log10(self.x0)) / span * (WIDTH - LEFT - RIGHT)

    def y(self, error):
        return HEIGHT - BOTTOM - error / self.y1 * (HEIGHT - TOP - BOTTOM)


def svg_axes(ax, title):
    out = [f'<text x="{LEFT}" y="24" font-size="15">{title}</text>',
           f'<rect x="{LEFT}" y="{TOP}" width="{WIDTH - LEFT - RIGHT}" '
           f'height="{HEIGHT - TOP - BOTTOM}" fill="none" stroke="#888"/>']
    for t in log_ticks(ax.x0, ax.x1):
        x = ax.x(t)
        out.append(f'<line x1="{x:.1f}" y1="{TOP}" x2="{x:.1f}" y2="{HEIGHT - BOTTOM}" '
                   'stroke="#eee"/>')
        out.append(f'<text x="{x:.1f}" y="{HEIGHT - BOTTOM + 16}" font-size="11" '
                   f'text-anchor="middle">{t:g}</text>')
    step = nice_step(ax.y1)
    for i in range(int(ax.y1 / step) + 1):
        e = i * step
        y = ax.y(e)
        out.append(f'<line x1="{LEFT}" y1="{y:.1f}" x2="{WIDTH - RIGHT}" y2="{y:.1f}" '
                   'stroke="#eee"/>')
        out.append(f'<text x="{LEFT - 6}" y="{y + 4:.1f}" font-size="11" '
                   f'text-anchor="end">{e:g}</text>')
    out.append(f'<text x="{(LEFT + WIDTH - RIGHT) / 2}" y="{HEIGHT - 18}" font-size="12" '
               'text-anchor="middle">ms per frame (log scale)</text>')
    out.append(f'<text x="16" y="{(TOP + HEIGHT - BOTTOM) / 2}" font-size="12" '
               f'text-anchor="middle" transform="rotate(-90 16 {(TOP + HEIGHT - BOTTOM) / 2})">'
               'mean error vs exact (8-bit units)</text>')
    return out


def nice_step(top):
    """A 1/2/5 step giving four to eight grid lines up to `top`."""
    step = 10 ** math.floor(math.log10(top / 4))
    for m in (1, 2, 5, 10):
        if top / (m * step) <= 8:
            return m * step
    return 10 * step


def svg_legend(modes, scenes):
    """Series colours, then the scene each point number stands for."""
    out = []
    entries = [(f"FixedGL {m}", MODE_COLOURS[i % len(MODE_COLOURS)]) for i, m in enumerate(modes)]
    entries.append(("llvmpipe, same scene", "#999"))
    x = WIDTH - RIGHT + 16
    for i, (label, colour) in enumerate(entries):
        y = TOP + 10 + 18 * i
        out.append(f'<circle cx="{x + 4}" cy="{y}" r="5" fill="{colour}"/>')
        out.append(f'<text x="{x + 16}" y="{y + 4}" font-size="12">{label}</text>')
    y0 = TOP + 18 * len(entries) + 24
    for i, scene in enumerate(scenes):
        out.append(f'<text x="{x}" y="{y0 + 15 * i}" font-size="11">{i + 1}  {scene}</text>')
    return out


def write_svg(rows, path):
    # One point per scene and mode: the equal-thread run (else the first run).
    run = next((r for r in runs_in(rows) if r == "equal"), runs_in(rows)[0])
    points = [r for r in rows if r["run"] == run and r["fixedgl_error_mean"]]
    if not points:
        print(f"no rows with an error against refgl: {path} not written", file=sys.stderr)
        return
    modes = list(OrderedDict((r["mode"], None) for r in points))
    scenes = list(OrderedDict((r["scene"], None) for r in points))
    times = [float(r[k]) for r in points for k in ("fixedgl_ms", "osmesa_ms")]
    errors = [float(r[k]) for r in points for k in ("fixedgl_error_mean", "osmesa_error_mean")]
    ax = Axes(times, errors)
    labels = []  # where point numbers went, so that close points stack theirs
    out = svg_axes(ax, f"Time against error, run '{run}' "
                       f"(FixedGL 1 thread, llvmpipe {points[0]['osmesa_threads']})")
    for r in points:
        colour = MODE_COLOURS[modes.index(r["mode"]) % len(MODE_COLOURS)]
        fx, fy = ax.x(float(r["fixedgl_ms"])), ax.y(float(r["fixedgl_error_mean"]))
        ox, oy = ax.x(float(r["osmesa_ms"])), ax.y(float(r["osmesa_error_mean"]))
        out.append(f'<line x1="{fx:.1f}" y1="{fy:.1f}" x2="{ox:.1f}" y2="{oy:.1f}" '
                   'stroke="#bbb" stroke-dasharray="3,3"/>')
        out.append(f'<circle cx="{ox:.1f}" cy="{oy:.1f}" r="4" fill="#999"/>')
        out.append(f'<circle cx="{fx:.1f}" cy="{fy:.1f}" r="5" fill="{colour}"/>')
        ly = fy - 8
        while any(abs(fx - x) < 14 and abs(ly - y) < 11 for x, y in labels):
            ly -= 11
        labels.append((fx, ly))
        out.append(f'<text x="{fx:.1f}" y="{ly:.1f}" font-size="11" text-anchor="middle">'
                   f'{scenes.index(r["scene"]) + 1}</text>')
    out += svg_legend(modes, scenes)
    with open(path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
                f'font-family="sans-serif">\n<rect width="100%" height="100%" fill="white"/>\n')
        f.write("\n".join(out))
        f.write("\n</svg>\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--svg", help="write the time-against-error plot here")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    if not rows:
        sys.exit(f"{args.csv} has no rows")
    print_table(rows)
    print_pairs(rows)
    if args.svg:
        write_svg(rows, args.svg)


if __name__ == "__main__":
    main()
