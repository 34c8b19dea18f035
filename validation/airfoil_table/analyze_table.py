#!/usr/bin/env python3
"""Summarise an airfoil_table run for RESULTS.md: the table, the small-alpha lift
slope against Prandtl-Glauert scaling, the time-averaged points, and the C81
file read back. Optionally copies the run's plots, recompressed (the framework
writes stored-deflate PNGs of ~1.6 MB), into a figures folder.

usage: analyze_table.py OUT_DIR [--figures DIR] [--prefix NAME] [--ladson FILE]
"""
import argparse
import csv
import math
import os
import struct
import zlib


def read_table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))  # one header line, then data (DESIGN.md §5)
    for r in rows:
        for k in ('mach', 'alpha_deg', 'cl', 'cd', 'cm', 'wall_seconds', 'average_time', 'average_chords', 'cl_std'):
            r[k] = float(r[k])
    return rows


def recompress_png(src, dst):
    """Same image, IDAT recompressed with zlib level 9."""
    data = open(src, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n'
    pos, chunks, idat = 8, [], b''
    while pos < len(data):
        n, = struct.unpack('>I', data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b'IDAT':
            idat += body
        else:
            chunks.append((kind, body))
    raw = zlib.decompress(idat)
    out = data[:8]
    for kind, body in chunks:
        if kind == b'IEND':
            comp = zlib.compress(raw, 9)
            out += struct.pack('>I', len(comp)) + b'IDAT' + comp + struct.pack('>I', zlib.crc32(b'IDAT' + comp))
        out += struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body))
    open(dst, 'wb').write(out)


def read_ladson(path):
    pts = []
    for line in open(path):
        s = line.split()
        if len(s) == 3 and not line.startswith(('#', 'variables', 'zone')):
            try:
                pts.append(tuple(float(x) for x in s))
            except ValueError:
                pass
        if line.startswith('zone') and pts:
            break  # first zone only (80 grit)
    return pts


def interp(pts, a, col):
    for p, q in zip(pts, pts[1:]):
        if p[0] <= a <= q[0]:
            return p[col] + (q[col] - p[col]) * (a - p[0]) / (q[0] - p[0])
    return float('nan')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('out')
    ap.add_argument('--figures')
    ap.add_argument('--prefix', default='')
    ap.add_argument('--ladson')
    a = ap.parse_args()
    rows = read_table(os.path.join(a.out, 'table.csv'))
    machs = sorted({r['mach'] for r in rows})
    print('| M | alpha | CL | CD | CM | status | steady_check | rerun | iterations | avg periods | avg chords | CL std | s |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    for r in rows:
        print(f"| {r['mach']:g} | {r['alpha_deg']:g} | {r['cl']:.5f} | {r['cd']:.5f} | {r['cm']:.5f} | {r['status']} | "
              f"{r['steady_check']} | {r.get('rerun', '-')} | {r['iterations']} | {r['average_periods']} | "
              f"{r['average_chords']:.3g} | {r['cl_std']:.3g} | {r['wall_seconds']:.1f} |")
    print()
    print('Lift slope from the +-2 deg points (central difference), per radian, and times beta = sqrt(1 - M^2):')
    print()
    print('| M | CL_alpha (1/rad) | CL_alpha * beta | CL(-2) + CL(2) | CM(-2) + CM(2) |')
    print('| --- | --- | --- | --- | --- |')
    for m in machs:
        by = {r['alpha_deg']: r for r in rows if r['mach'] == m}
        if -2.0 in by and 2.0 in by:
            s = (by[2.0]['cl'] - by[-2.0]['cl']) / math.radians(4.0)
            print(f"| {m:g} | {s:.4f} | {s * math.sqrt(1 - m * m):.4f} | {by[2.0]['cl'] + by[-2.0]['cl']:.2e} | "
                  f"{by[2.0]['cm'] + by[-2.0]['cm']:.2e} |")
    if a.ladson:
        lad = read_ladson(a.ladson)
        print()
        print('Against Ladson (NASA TM 4074, M 0.15, Re 6e6, tripped, 80 grit), interpolated to the table alphas:')
        print()
        print('| M | alpha | CL | CL Ladson | CD | CD Ladson |')
        print('| --- | --- | --- | --- | --- | --- |')
        for r in rows:
            print(f"| {r['mach']:g} | {r['alpha_deg']:g} | {r['cl']:.4f} | {interp(lad, r['alpha_deg'], 1):.4f} | "
                  f"{r['cd']:.5f} | {interp(lad, r['alpha_deg'], 2):.5f} |")
    c81 = [f for f in os.listdir(a.out) if f.endswith('.c81')]
    if c81:
        print()
        print(f'C81 file `{c81[0]}`:')
        print()
        print('```')
        print(open(os.path.join(a.out, c81[0])).read().rstrip())
        print('```')
    if a.figures:
        os.makedirs(a.figures, exist_ok=True)
        for f in ('cl_alpha.png', 'cd_alpha.png', 'cm_alpha.png'):
            src = os.path.join(a.out, 'plots', f)
            if os.path.exists(src):
                recompress_png(src, os.path.join(a.figures, a.prefix + f))


if __name__ == '__main__':
    main()
