#!/usr/bin/env python3
"""Convergence histories of airfoil runs (history.csv): residual drop in orders
(log10 of the largest residual of the first 50 iterations over the current one,
the viscous runs' reference) and CL, against the iteration, as two PNG files.

Usage: convergence_plot.py OUT_PREFIX RUN_DIR[+CONTINUATION_DIR][=LABEL] ...
writes OUT_PREFIX_residual.png and OUT_PREFIX_cl.png and prints, per run,
every 2000th iteration (iteration, wall seconds, drop, CL, CD, CM).
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png_plot  # noqa: E402

COLOURS = [(200, 30, 30), (30, 90, 200), (20, 150, 60), (150, 60, 160), (230, 140, 0), (0, 0, 0)]


def read(run):
    """run: a run directory, or DIR1+DIR2+... for a run continued with --restart
    (histories concatenated; the drop stays relative to the first run's start;
    the time column of each continuation restarts at 0 and is offset here)."""
    rows = []
    for part in run.split("+"):
        with open(os.path.join(part, "history.csv")) as f:
            new = list(csv.DictReader(f))  # one header line, then data (DESIGN.md §5)
        t0 = float(rows[-1]["time"]) if rows else 0.0
        for r in new:
            r["time"] = str(float(r["time"]) + t0)
        rows += new
    it = [int(r["iteration"]) for r in rows]
    res = [float(r["residual"]) for r in rows]
    ref = max(res[:50])
    drop = [math.log10(ref / v) if v > 0 else 0.0 for v in res]
    return it, drop, rows


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    prefix, runs = argv[0], argv[1:]
    s_res, s_cl, it_max = [], [], 1
    cl_lo, cl_hi = 1e30, -1e30
    for k, spec in enumerate(runs):
        run, _, label = spec.partition("=")
        label = label or os.path.basename(os.path.normpath(run.split("+")[0]))
        it, drop, rows = read(run)
        cl = [float(r["cl"]) for r in rows]
        it_max = max(it_max, it[-1])
        step = max(1, len(it) // 3000)
        col = COLOURS[k % len(COLOURS)]
        s_res.append({"label": label, "points": list(zip(it, drop))[::step], "style": "line", "colour": col})
        s_cl.append({"label": label, "points": list(zip(it, cl))[::step], "style": "line", "colour": col})
        tail = cl[len(cl) // 4:]
        cl_lo, cl_hi = min(cl_lo, min(tail)), max(cl_hi, max(tail))
        print(label)
        for r, d in zip(rows, drop):
            if int(r["iteration"]) % 2000 == 0 or r is rows[-1]:
                print(f"  it {r['iteration']:>6}  t {float(r['time']):8.1f} s  drop {d:5.2f}  CL {float(r['cl']):.5f}  "
                      f"CD {float(r['cd']):.5f}  CM {float(r['cm']):.5f}")
    pad = 0.1 * (cl_hi - cl_lo) + 1e-3
    png_plot.plot(prefix + "_residual.png", s_res, xlim=(0, it_max), ylim=(0, 6),
                  title="RESIDUAL DROP (ORDERS) VS ITERATION", xlabel="ITERATION", ylabel="DROP")
    png_plot.plot(prefix + "_cl.png", s_cl, xlim=(0, it_max), ylim=(cl_lo - pad, cl_hi + pad),
                  title="CL VS ITERATION", xlabel="ITERATION", ylabel="CL")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
