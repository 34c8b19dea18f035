#!/usr/bin/env python3
"""Tables of validation/unsteady/RESULTS.md sections 2-3 from the runs of
run_indicial_gust.sh: Cn/alpha, Cm/alpha against Eq. D.1 and the corrected
Eq. D.2 (core/motion/indicial_exact.hpp), gust Cl slopes against Eq. D.3."""
import csv, math, os, sys

DEG = math.pi / 180


def read(path):
    with open(path, newline='') as f:
        rows = list(csv.reader(f))  # one header line, then data (DESIGN.md §5)
    return [dict(zip(rows[0], map(float, r))) for r in rows[1:]]


def d1(M, s):
    return 4 / M * (1 - (1 - M) / (2 * M) * s)


def d2_corrected(M, s):  # quarter chord, nose-up positive
    return -1 / M * (1 - (1 - M) / (2 * M) * s - (1 - M / 2) * s * s / (2 * M))


def d3(M, l, s):
    return 2 * s / math.sqrt(M * l ** 3) * math.sqrt(l / (l + (1 - l) * M))


def main(out):
    for M in (0.5, 0.65, 0.8):
        smax = 2 * M / (1 + M)
        for t in ('0001', '0002', '0006', '0012'):
            p = os.path.join(out, f'step_m{M}_{t}', 'loads.csv')
            if not os.path.exists(p):
                continue
            d = [r for r in read(p) if 0.05 <= r['s'] <= smax + 1e-9]
            cn = max(abs(r['cn'] / DEG - d1(M, r['s'])) for r in d) * M / 4
            cm = max(abs(r['cm'] / DEG - d2_corrected(M, r['s'])) for r in d) * M
            print(f'step M {M} NACA {t}: max |Cn/a - D.1| {100 * cn:.1f} % of 4/M, '
                  f'max |Cm/a - D.2 corr.| {100 * cm:.1f} % of 1/M')
    for t in ('0002', '0012'):
        for l in (0.5, 1, 2):
            p = os.path.join(out, f'gust_l{l}_{t}', 'loads.csv')
            if not os.path.exists(p):
                continue
            pts = [(r['s'], r['cl'] / DEG) for r in read(p) if 0.05 <= r['s'] <= 0.6]
            n = len(pts)
            sx = sum(x for x, _ in pts); sy = sum(y for _, y in pts)
            sxx = sum(x * x for x, _ in pts); sxy = sum(x * y for x, y in pts)
            slope = (n * sxy - sx * sy) / (n * sxx - sx * sx)
            print(f'gust lambda {l} NACA {t}: dCl/ds {slope:.3f}, Eq. D.3 {d3(0.6, l, 1):.3f} '
                  f'({100 * (slope / d3(0.6, l, 1) - 1):+.1f} %)')


if __name__ == '__main__':
    main(sys.argv[1])
