#!/usr/bin/env bash
# Cost of the rotor blade CFD per cell and subiteration (issue 16, Performance):
# the UH-60A C8534 case (cases/uh60a_prescribed_c8534.info) on the thesis's coarse
# C-H size 133x43x43 (wrap 133, normal 43, 31 + 12 span planes), forward flight
# (rotating and pitching grid, GCL metrics every step), STEPS steps of 0.25 deg
# with SUBIT subiterations each, on 1 and 2 threads, one after the other.
# Prints wall seconds, cells, subiterations and microseconds per cell per
# subiteration (wall time of the whole run, set-up included, over cells x
# subiterations). Usage: bash bench/rotor_cfd/run_bench.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
exe="${1:-build}/bin/rotorflow"
steps="${STEPS:-6}"
subit="${SUBIT:-10}"
implicit="${IMPLICIT:-lusgs}"
for threads in 1 2; do
  out="$(mktemp -d)"
  "$exe" run cases/uh60a_prescribed_c8534.info --quiet --no-plots --threads "$threads" --out "$out" \
    --set mesh.wrap=133 --set mesh.normal=43 --set mesh.span=31 --set mesh.tip_span=12 \
    --set solver.dpsi_deg=0.25 --set solver.revolutions="$(python3 -c "print($steps*0.25/360)")" \
    --set solver.subiterations="$subit" --set solver.subiteration_tolerance=1e-12 \
    --set solver.implicit="$implicit" --set output.vtk=false --set output.plot3d=false > /dev/null || true
  python3 - "$out" "$threads" <<'PY'
import csv, json, sys
out, threads = sys.argv[1], sys.argv[2]
s = json.load(open(f"{out}/summary.json"))
h = list(csv.DictReader(open(f"{out}/history.csv")))
sub = sum(int(float(r["subiterations"])) for r in h)
us = s["wall_seconds"] / (s["cells"] * sub) * 1e6
print(f"threads {threads}: {s['wall_seconds']:.1f} s, {s['cells']} cells, {len(h)} steps, {sub} subiterations, "
      f"{us:.3f} us per cell per subiteration, status {s['status']}")
PY
  rm -rf "$out"
done
