#!/usr/bin/env python3
"""RAE 2822 case 9: computed wall Cp (surface.csv of an `airfoil` run) against
the AGARD-AR-138 experiment (../shared/data/rae2822/case9_cp_experiment.plt).

Usage: compare_cp.py RUN_DIR [RUN_DIR ...] [--mach 0.734] [--reynolds 6.5e6] [--csv OUT.csv] [--png OUT.png]

Per run: the upper/lower split of the wall face centres (at the leading edge,
the face of minimum x; upper = the side with the larger mean y), the shock
position on the upper surface by two measures,
  x_steep : x of the steepest Cp rise dCp/dx (between consecutive points,
            searched on 0.1 < x < 0.95, away from the LE suction peak and the TE),
  x_star  : the last (most downstream) point where Cp rises through the
            critical Cp* (sonic line at the wall), linearly interpolated,
the same measures for the experiment, and the RMS / max |Cp_cfd - Cp_exp| at
the experimental stations x >= 0.01 (CFD interpolated linearly in x on each
surface), with and without the shock band |x - x_shock,exp| < 0.05.
No numpy needed; --png draws the Cp plot with png_plot.py (pure Python).
"""
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EXP = os.path.join(HERE, "..", "..", "..", "shared", "data", "rae2822", "case9_cp_experiment.plt")
if not os.path.exists(EXP):
    EXP = "/work/shared/data/rae2822/case9_cp_experiment.plt"


def cp_star(mach, gamma=1.4):
    """Critical pressure coefficient (local Mach 1, isentropic)."""
    t = (2.0 + (gamma - 1.0) * mach * mach) / (gamma + 1.0)
    return 2.0 / (gamma * mach * mach) * (t ** (gamma / (gamma - 1.0)) - 1.0)


def read_experiment(path=EXP):
    """The .plt lists the upper surface TE -> LE, then the lower surface LE -> TE
    (one list, x = 0 once). Split where x stops decreasing."""
    xs, cps = [], []
    with open(path) as f:
        for line in f:
            parts = line.strip().split(",")
            if len(parts) != 2:
                continue
            try:
                x, cp = float(parts[0]), float(parts[1])
            except ValueError:
                continue
            xs.append(x)
            cps.append(cp)
    k = xs.index(min(xs))
    upper = list(zip(xs[: k + 1], cps[: k + 1]))[::-1]  # LE -> TE
    lower = list(zip(xs[k:], cps[k:]))
    return upper, lower


def read_surface(run_dir):
    xs, ys, cps, cfs = [], [], [], []
    with open(os.path.join(run_dir, "surface.csv")) as f:
        rows = list(csv.DictReader(f))  # one header line, then data (DESIGN.md §5)
    for r in rows:
        xs.append(float(r["x"]))
        ys.append(float(r["y"]))
        cps.append(float(r["cp"]))
        cfs.append(float(r.get("cf", 0.0)))
    k = xs.index(min(xs))
    a = [(xs[i], ys[i], cps[i], cfs[i]) for i in range(0, k + 1)][::-1]  # LE -> TE
    b = [(xs[i], ys[i], cps[i], cfs[i]) for i in range(k, len(xs))]
    mean_y = lambda s: sum(p[1] for p in s) / len(s)
    upper, lower = (a, b) if mean_y(a) > mean_y(b) else (b, a)
    return [(p[0], p[2], p[3]) for p in upper], [(p[0], p[2], p[3]) for p in lower]


def interp(curve, x):
    """Linear interpolation of (x, cp, ...) sorted by x; clamps outside."""
    pts = sorted(curve)
    if x <= pts[0][0]:
        return pts[0][1]
    for (x0, c0, *_), (x1, c1, *_) in zip(pts, pts[1:]):
        if x0 <= x <= x1:
            return c0 if x1 == x0 else c0 + (c1 - c0) * (x - x0) / (x1 - x0)
    return pts[-1][1]


def shock_steepest(upper, lo=0.1, hi=0.95):
    best, xs = -1e30, float("nan")
    pts = sorted(p for p in upper if lo <= p[0] <= hi)
    for (x0, c0, *_), (x1, c1, *_) in zip(pts, pts[1:]):
        if x1 - x0 <= 0:
            continue
        g = (c1 - c0) / (x1 - x0)
        if g > best:
            best, xs = g, 0.5 * (x0 + x1)
    return xs, best


def shock_star(upper, cps, lo=0.1, hi=0.95):
    pts = sorted(p for p in upper if lo <= p[0] <= hi)
    xs = float("nan")
    for (x0, c0, *_), (x1, c1, *_) in zip(pts, pts[1:]):
        if c0 < cps <= c1:
            xs = x0 + (cps - c0) * (x1 - x0) / (c1 - c0)
    return xs


def history_stats(run_dir, window=1000):
    """Residual drop (orders, from the largest of the first 50 iterations, as the
    driver counts for viscous runs) and the CL band max - min over the last
    `window` iterations of history.csv."""
    path = os.path.join(run_dir, "history.csv")
    if not os.path.exists(path):
        return float("nan"), float("nan"), 0
    with open(path) as f:
        rows = list(csv.DictReader(f))  # one header line, then data (DESIGN.md §5)
    res = [float(r["residual"]) for r in rows]
    cl = [float(r["cl"]) for r in rows]
    drop = math.log10(max(res[:50]) / res[-1]) if res and res[-1] > 0 else float("nan")
    tail = cl[-window:]
    return drop, max(tail) - min(tail), len(rows)


def integrate_cp(upper, lower, alpha_deg, x_ref=0.25):
    """Normal force and quarter-chord moment of a Cp distribution by the
    trapezoid rule in x (pressure only; the axial force is neglected, so
    CL_p = CN cos(alpha), an error of CA sin(alpha) ~ 1e-3 CA). CM nose-up positive."""
    def trap(pts, f):
        pts = sorted(pts)
        return sum(0.5 * (f(a) + f(b)) * (b[0] - a[0]) for a, b in zip(pts, pts[1:]))
    cn = trap(lower, lambda p: p[1]) - trap(upper, lambda p: p[1])
    cm = -(trap(lower, lambda p: p[1] * (p[0] - x_ref)) - trap(upper, lambda p: p[1] * (p[0] - x_ref)))
    return cn * math.cos(math.radians(alpha_deg)), cm


def wall_yplus(run_dir, upper, lower, reynolds):
    """y+ of the first cell, h Re sqrt(|cf|/2), h the height of the wall cell
    (node (i,0) to (i,1) of grid.xyz, unformatted PLOT3D, 1 block, double),
    with free-stream density and viscosity (the adiabatic wall at M 0.73 has
    nu_w ~ 1.2 nu_inf, so this overestimates by ~10 %). Faces matched to the
    mid-points of j = 0 edges by nearest x. Returns (max, median) or None."""
    import struct
    path = os.path.join(run_dir, "grid.xyz")
    if not os.path.exists(path):
        return None
    with open(path, "rb") as f:
        data = f.read()
    try:
        (n,) = struct.unpack_from("<i", data, 4)
        if n != 1:
            return None
        rec = struct.unpack_from("<i", data, 12)[0]
        dims = struct.unpack_from("<%di" % (rec // 4), data, 16)
        ni, nj = dims[0], dims[1]
        nk = dims[2] if len(dims) > 2 else 1
        off = 16 + rec + 4 + 4
        npts = ni * nj * nk
        xyz = struct.unpack_from("<%dd" % (2 * npts), data, off)
    except struct.error:
        return None
    X, Y = xyz[:npts], xyz[npts:2 * npts]
    node = lambda i, j: (X[j * ni + i], Y[j * ni + i])
    edges = []
    for i in range(ni - 1):
        (x0, y0), (x1, y1) = node(i, 0), node(i + 1, 0)
        (a0, b0), (a1, b1) = node(i, 1), node(i + 1, 1)
        h = 0.5 * (math.hypot(a0 - x0, b0 - y0) + math.hypot(a1 - x1, b1 - y1))
        edges.append((0.5 * (x0 + x1), 0.5 * (y0 + y1), h))
    yp = []
    for side in (upper, lower):
        for x, _cp, cf in side:
            e = min(edges, key=lambda e: abs(e[0] - x) + (0 if (e[1] > 0) == (side is upper) else 1))
            yp.append(e[2] * reynolds * math.sqrt(abs(cf) / 2.0))
    yp.sort()
    return yp[-1], yp[len(yp) // 2]


def errors(cfd, exp, skip=None, x_min=0.01):
    """Differences at the stations with x >= x_min (the LE stations x < 0.01 sit
    where Cp changes by ~1 within 0.001 c: interpolation in x is meaningless there)
    and, with skip, outside |x - skip| < 0.05."""
    d = [interp(cfd, x) - c for x, c in exp if x >= x_min and (skip is None or abs(x - skip) >= 0.05)]
    return math.sqrt(sum(v * v for v in d) / len(d)), max(abs(v) for v in d), len(d)


def main(argv):
    mach, reynolds, out_csv, out_png, runs = 0.734, 6.5e6, None, None, []
    it = iter(argv)
    for a in it:
        if a == "--mach":
            mach = float(next(it))
        elif a == "--reynolds":
            reynolds = float(next(it))
        elif a == "--csv":
            out_csv = next(it)
        elif a == "--png":
            out_png = next(it)
        else:
            runs.append(a)
    if not runs:
        print(__doc__)
        return 2
    cs = cp_star(mach)
    eu, el = read_experiment()
    xe_steep, ge = shock_steepest(eu)
    xe_star = shock_star(eu, cs)
    print(f"Cp* (M {mach}) = {cs:.4f}")
    cle, cme = integrate_cp(eu, el, 2.54)
    print(f"experiment Cp integrated (trapezoid, stations 0 <= x <= 0.9937): CL_p {cle:.4f}, CM_p {cme:.4f}")
    print(f"experiment: shock x_steep {xe_steep:.4f} (dCp/dx {ge:.1f}), x_star {xe_star:.4f}, "
          f"{len(eu)} upper / {len(el)} lower stations")
    table = []
    curves = [("experiment", eu + el, "exp")]
    for run in runs:
        s = {}
        sp = os.path.join(run, "summary.json")
        if os.path.exists(sp):
            with open(sp) as f:
                s = json.load(f)
        up, lo = read_surface(run)
        x_steep, g = shock_steepest(up)
        x_star = shock_star(up, cs)
        ru, mu, nu = errors(up, eu)
        rl, ml, nl = errors(lo, el)
        ru2, mu2, _ = errors(up, eu, skip=xe_steep)
        drop, cl_band, n_hist = history_stats(run)
        yplus = wall_yplus(run, up, lo, reynolds) or (float("nan"), float("nan"))
        clp, cmp_ = integrate_cp(up, lo, 2.54)
        clp_st, cmp_st = integrate_cp([(x, interp(up, x)) for x, _ in eu], [(x, interp(lo, x)) for x, _ in el], 2.54)
        row = {
            "run": os.path.basename(os.path.normpath(run)),
            "turbulence": s.get("plugins", {}).get("turbulence", "?"),
            "status": s.get("status", "?"),
            "iterations": s.get("iterations", ""),
            "residual_drop": s.get("residual_drop", ""),
            "wall_seconds": s.get("wall_seconds", ""), "history_drop": drop, "cl_band_last1000": cl_band,
            "cl": s.get("cl", ""), "cd": s.get("cd", ""), "cd_pressure": s.get("cd_pressure", ""),
            "cd_friction": s.get("cd_friction", ""), "cm": s.get("cm", ""),
            "cl_p_int": clp, "cm_p_int": cmp_, "cl_p_exp_stations": clp_st, "cm_p_exp_stations": cmp_st,
            "yplus_max": yplus[0], "yplus_median": yplus[1],
            "x_shock_steep": x_steep, "x_shock_star": x_star,
            "rms_upper": ru, "max_upper": mu, "rms_upper_no_shock": ru2, "max_upper_no_shock": mu2,
            "rms_lower": rl, "max_lower": ml,
        }
        table.append(row)
        curves.append((f"{row['turbulence']} ({row['run']})", up + lo, "cfd"))
        print(f"{row['run']} ({row['turbulence']}, {row['status']}, {row['iterations']} it): "
              f"CL {row['cl']:.4f} CD {row['cd']:.5f} (p {row['cd_pressure']:.5f}, f {row['cd_friction']:.5f}) "
              f"CM {row['cm']:.4f}" if s else row["run"])
        print(f"  history: {n_hist} rows, residual drop {drop:.2f} orders, CL band over the last 1000 it "
              f"{cl_band:.2e}, max cf upper {max(p[2] for p in up):.5f} lower {max(p[2] for p in lo):.5f}; "
              f"first-cell y+ max {yplus[0]:.2f} median {yplus[1]:.2f}")
        print(f"  Cp integrated: all faces CL_p {clp:.4f} CM_p {cmp_:.4f}; at the experimental stations "
              f"CL_p {clp_st:.4f} CM_p {cmp_st:.4f}")
        print(f"  shock x_steep {x_steep:.4f} (dCp/dx {g:.1f}), x_star {x_star:.4f}; "
              f"dx vs exp {x_steep - xe_steep:+.4f} / {x_star - xe_star:+.4f}")
        print(f"  |dCp| upper rms {ru:.4f} max {mu:.4f} ({nu} st.); without shock band rms {ru2:.4f} "
              f"max {mu2:.4f}; lower rms {rl:.4f} max {ml:.4f} ({nl} st.)")
    if out_csv:
        with open(out_csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            for r in table:
                w.writerow(r)
    if out_png:
        sys.path.insert(0, HERE)
        import png_plot
        series = []
        colours = [(200, 30, 30), (30, 90, 200), (20, 150, 60), (150, 60, 160)]
        for n, (name, pts, kind) in enumerate(curves):
            if kind == "exp":
                series.append({"label": "experiment (AGARD-AR-138 case 9)", "points": [(x, -c) for x, c in pts],
                               "style": "marker", "colour": (0, 0, 0)})
            else:
                up = [p for p in pts[: len(pts)]]
                series.append({"label": name, "points": [(x, -c) for x, c, _ in pts],
                               "style": "marker_small", "colour": colours[(n - 1) % len(colours)]})
        series.append({"label": f"-Cp* = {-cs:.3f}", "points": [(0.0, -cs), (1.0, -cs)],
                       "style": "line", "colour": (150, 150, 150)})
        png_plot.plot(out_png, series, xlim=(0.0, 1.0), ylim=(-1.2, 1.6),
                      title="RAE 2822 case 9: -Cp vs x/c (M 0.734, alpha 2.54, Re 6.5e6)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
