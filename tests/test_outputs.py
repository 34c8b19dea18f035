#!/usr/bin/env python3
"""The output contract of DESIGN.md §5 on demo-size runs of several case kinds,
read as a user's tools read it (Python's stdlib csv module, no options):

  outputs: every *.csv (also in sub-folders) is one header line, then data; no
           line starts with '#'; every row has the header's length; summary.json
           has `columns` with every column of every CSV of its folder, each with a
           description (no "(undocumented)").
  plots:   `rotorflow plot` (matplotlib) on the same folders makes the expected
           PNGs; with no interpreter that has matplotlib a run still succeeds
           and says so in one line. Exit 77 (skipped) without matplotlib.

Usage: test_outputs.py outputs|plots EXE SOURCE_DIR WORK_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys

# (name, case file, --set overrides): small versions of shipped cases, seconds each.
RUNS = [
    ("demo", "cases/demo.info", ["solver.max_iterations=400"]),
    ("wing", "cases/wing_elliptic_weissinger.info", []),
    ("wake", "cases/wake_ring_direct.info", []),
    ("frequencies", "cases/uh60a_frequencies.info", ["analysis.fan_points=3", "structure.elements=10"]),
    ("blade_response", "cases/blade_response_uniform.info", []),
    ("rotor_ll", "cases/rotor_ll_hover_ideal_twist.info", []),
    ("prescribed_wake", "cases/caradonna_tung_prescribed_wake.info",
     ["wake.turns=2", "coupling.max_iterations=2"]),
    ("rotor", "cases/uh60a_c8534_lifting_line.info", ["output.azimuths=24", "structure.elements=8"]),
    ("indicial_step", "cases/indicial_step_naca0012.info",
     ["mesh.wrap=65", "mesh.normal=17", "solver.steps=20", "solver.steady_start=100", "solver.subiterations=5",
      "output.subiterations=true"]),
    ("indicial_fit", "cases/indicial_fit_table42_m06.info", []),
    ("airfoil_table", "cases/airfoil_table_naca0012_euler.info",
     ["mesh.wrap=65", "mesh.normal=17", "table.machs=0.5", "table.alphas_deg=0,4", "solver.max_iterations=200"]),
    ("pitching", "pitching_euler.info", []),
    # rotor_cfd on a small blade mesh: hover with the wake inflow, forward flight.
    ("rotor_cfd_hover", "cases/caradonna_tung_hover.info",
     ["mesh.wrap=49", "mesh.normal=13", "mesh.span=9", "mesh.tip_span=5", "mesh.farfield_chords=6",
      "solver.max_iterations=40", "inflow.model=wake", "inflow.first_update=20", "wake.turns=2",
      "output.stations=0.5 0.8"]),
    ("rotor_cfd_forward", "cases/uh60a_prescribed_c8534.info",
     ["mesh.wrap=49", "mesh.normal=13", "mesh.span=9", "mesh.tip_span=5", "mesh.farfield_chords=6",
      "solver.dpsi_deg=10", "solver.revolutions=0.1", "solver.subiterations=3",
      "output.stations=0.7 0.9"]),  # PITCHING below, written into the work folder
]

# One pitch cycle (k = 0.081, M 0.6: period 64.6 c/a_inf) of the AGARD case, Euler, coarse.
PITCHING = """; a coarse Euler pitch cycle of cases/pitching_naca0012_agard.info (tests/test_outputs.py)
case       { name pitching_euler; kind airfoil }
geometry   { type airfoil; airfoil naca0012_sharp }
mesh       { type c_mesh; wrap 65; normal 17; farfield_chords 20 }
flow       { mach 0.6; alpha_deg 0; farfield_vortex false }
flux       { plugin roe; limiter van_leer }
turbulence { plugin none }
motion     { type pitch; mean_deg 4.86; amplitude_deg 2.44; reduced_frequency 0.081; pivot_x 0.25 }
solver     { mode unsteady; dt 1.0; steps 66; order 2; subiterations 5; cfl 10; steady_start 100; residual_drop 8 }
output     { every 100; vtk false; plot3d false }
"""

# Plots each run must have (when matplotlib is there); rotor_ll and airfoil_table
# would repeat the airloads of `rotor` and the table of table_averaged below.
PLOTS = {
    "demo": ["convergence.png", "forces.png", "cp.png"],
    "wing": ["spanwise_loading.png"],
    "wake": [],
    "frequencies": ["fan_plot.png", "mode_shapes.png"],
    "blade_response": ["tip_response.png", "hub_loads.png", "root_moments.png"],
    "prescribed_wake": ["wake_geometry.png", "tip_vortex.png", "coupling_convergence.png", "airloads_M2cn.png"],
    "rotor": ["trim_convergence.png", "tip_response.png", "hub_loads.png", "airloads_M2cn.png", "airloads_map.png"],
    "indicial_step": ["convergence.png", "loads.png", "subiterations.png", "cp.png"],
    "indicial_fit": ["indicial_fit.png"],
    "pitching": ["loads.png", "loops.png"],
}

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def run(exe, source, work, name, case, sets, extra=(), env=None):
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)
    path = os.path.join(source, case)
    if case == "pitching_euler.info":
        path = os.path.join(work, case)
        with open(path, "w") as f:
            f.write(PITCHING)
    cmd = [exe, "run", path, "--out", out, "--threads", "1"]
    for s in sets:
        cmd += ["--set", s]
    cmd += list(extra)
    p = subprocess.run(cmd, cwd=source, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        fail(f"{name}: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}\n{p.stderr}")
    return out, p


def check_csv(path):
    with open(path, newline="") as f:
        text = f.read()
    for i, line in enumerate(text.splitlines()):
        if line.startswith("#"):
            fail(f"{path}:{i + 1}: comment line {line[:60]!r}")
            return None
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        fail(f"{path}: empty")
        return None
    header = rows[0]
    for c in header:
        try:
            float(c)
            fail(f"{path}: header cell {c!r} is a number (no header line?)")
        except ValueError:
            pass
    if len(set(header)) != len(header) or any(not c for c in header):
        fail(f"{path}: header {header} has empty or repeated names")
    for i, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            fail(f"{path}:{i}: {len(r)} cells, header has {len(header)}")
            break
    # pandas.read_csv / DictReader without options: the header gives the keys.
    with open(path, newline="") as f:
        first = next(csv.DictReader(f), None)
    if first is not None and list(first.keys()) != header:
        fail(f"{path}: DictReader keys {list(first.keys())} != header")
    return header


def check_folder(folder):
    """Every CSV of `folder` and of its sub-folders; summary.json columns where
    the folder has a summary."""
    for root, _, files in os.walk(folder):
        csvs = sorted(f for f in files if f.endswith(".csv"))
        headers = {f: check_csv(os.path.join(root, f)) for f in csvs}
        if not csvs or "summary.json" not in files:
            continue
        with open(os.path.join(root, "summary.json")) as f:
            summary = json.load(f)
        cols = summary.get("columns")
        if not isinstance(cols, dict):
            fail(f"{root}/summary.json: no columns object")
            continue
        for f, header in headers.items():
            entry = cols.get(f)
            if not isinstance(entry, dict):
                fail(f"{root}/summary.json: columns has no object for {f}")
                continue
            for c in header or []:
                d = entry.get(c)
                if not isinstance(d, str) or not d or d == "(undocumented)":
                    fail(f"{root}/summary.json: columns.{f}.{c} = {d!r} (document it in core/framework/src/csv_columns.cpp)")


def png_ok(path):
    try:
        with open(path, "rb") as f:
            return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 5000
    except OSError:
        return False


def python_with_matplotlib():
    """The interpreter the CLI would use (ROTORFLOW_PYTHON, python3, /usr/bin/python3), or None."""
    env = os.environ.get("ROTORFLOW_PYTHON")
    for py in [env] if env else ["python3", "/usr/bin/python3"]:
        try:
            if subprocess.run([py, "-c", "import matplotlib, numpy"], capture_output=True).returncode == 0:
                return py
        except OSError:
            pass
    return None


def main():
    mode, exe, source, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    if mode == "outputs":
        for name, case, sets in RUNS:
            out, _ = run(exe, source, work, name, case, sets, extra=["--quiet", "--no-plots"])
            check_folder(out)
            print(f"{name}: {len([f for f in os.listdir(out) if f.endswith('.csv')])} CSV files checked")
    elif mode == "plots":
        py = python_with_matplotlib()
        if not py:
            print("skipped: no python3 with matplotlib")
            return 77
        folders = {name: os.path.join(work, name) for name in PLOTS}
        for name, out in folders.items():
            if not os.path.isdir(out):
                fail(f"{name}: no output folder {out} (the outputs test runs first)")
            shutil.rmtree(os.path.join(out, "plots"), ignore_errors=True)
        # The demo through the CLI (`rotorflow plot`), the others in one interpreter
        # (matplotlib is imported once: the test stays short).
        p = subprocess.run([exe, "plot", folders["demo"]], capture_output=True, text=True)
        if p.returncode != 0:
            fail(f"demo: rotorflow plot exited {p.returncode}\n{p.stdout}\n{p.stderr}")
        print(f"demo: {p.stdout.strip()}")
        rest = [d for n, d in folders.items() if n != "demo" and os.path.isdir(d)]
        script = ("import sys\nfrom rotorflow.plot import plot\n"
                  "for d in sys.argv[1:]:\n    print(d, len(plot(d)), 'plots')\n")
        env = dict(os.environ, PYTHONPATH=os.path.join(source, "python"))
        p = subprocess.run([py, "-c", script] + rest, capture_output=True, text=True, env=env)
        print(p.stdout.strip())
        if p.returncode != 0 or "warning" in p.stderr:
            fail(f"rotorflow.plot.plot: exit {p.returncode}\n{p.stderr}")
        for name, files in PLOTS.items():
            for f in files:
                if not png_ok(os.path.join(folders[name], "plots", f)):
                    fail(f"{name}: plots/{f} missing or not a PNG")
        # An airfoil table with a time-averaged point (too slow to run here): the
        # table plots and the point's CL history with its averaging interval.
        table = os.path.join(work, "table_averaged")
        shutil.rmtree(table, ignore_errors=True)
        os.makedirs(os.path.join(table, "points", "M0.80_a20.00", "unsteady"))
        cols = ("mach,alpha_deg,cl,cd,cm,status,iterations,residual_drop,steady_check,rerun,averaged,unsteady_steps,"
                "dt,average_t_start,average_time,average_chords,average_periods,cl_std,wall_seconds,folder")
        with open(os.path.join(table, "table.csv"), "w") as f:
            f.write(cols + "\n0.8,10,0.9,0.05,-0.01,converged,500,8,-,-,0,0,0,0,0,0,0,0,1,M0.80_a10.00\n"
                    "0.8,20,1.1,0.2,-0.05,averaged,3000,3,oscillating,averaged,1,400,0.1,20,20,16,3,0.05,9,M0.80_a20.00\n")
        with open(os.path.join(table, "points", "M0.80_a20.00", "unsteady", "loads.csv"), "w") as f:
            f.write("s,time,cl,cd,cm,cn,alpha_deg\n")
            for k in range(400):
                t = 0.1 * (k + 1)
                f.write(f"{1.6 * t},{t},{1.1 + 0.05 * __import__('math').sin(t)},0.2,-0.05,1.1,20\n")
        p = subprocess.run([exe, "plot", table], capture_output=True, text=True)
        for f in ("plots/cl_alpha.png", "plots/cd_alpha.png", "plots/cm_alpha.png",
                  "points/M0.80_a20.00/unsteady/cl_history.png"):
            if p.returncode != 0 or not png_ok(os.path.join(table, f)):
                fail(f"table_averaged: {f} missing (exit {p.returncode})\n{p.stderr}")
        # sections.csv of a steady 3-D blade (DESIGN.md §5: r_R,x_c,surface,cp), which
        # no case kind of this tree writes yet: Cp per station.
        blade = os.path.join(work, "blade_sections")
        shutil.rmtree(blade, ignore_errors=True)
        os.makedirs(blade)
        with open(os.path.join(blade, "sections.csv"), "w") as f:
            f.write("r_R,x_c,surface,cp\n")
            for r in (0.5, 0.68, 0.8, 0.89, 0.96):
                for k in range(41):
                    x = (1 - __import__("math").cos(__import__("math").pi * k / 40)) / 2
                    f.write(f"{r},{x},upper,{-r * (1 - x) ** 0.5 + 0.2 * x}\n")
                    f.write(f"{r},{x},lower,{0.3 * r * (1 - x) - 0.1}\n")
        p = subprocess.run([exe, "plot", blade], capture_output=True, text=True)
        if p.returncode != 0 or not png_ok(os.path.join(blade, "plots", "sections_cp.png")):
            fail(f"blade_sections: sections_cp.png missing (exit {p.returncode})\n{p.stderr}")
        # The reference overlay on Cp.
        ref = os.path.join(work, "reference_cp.dat")
        with open(ref, "w") as f:
            f.write("# x/c Cp\n0.0 1.0\n0.5 -0.5\n1.0 0.2\n")
        p = subprocess.run([exe, "plot", os.path.join(work, "demo"), "--reference", ref], capture_output=True, text=True)
        if p.returncode != 0 or not png_ok(os.path.join(work, "demo", "plots", "cp.png")):
            fail(f"plot --reference: exit {p.returncode}\n{p.stderr}")
        # A run where no interpreter has matplotlib: one line, and the run succeeds.
        env = dict(os.environ, ROTORFLOW_PYTHON="/nonexistent/python3")
        out, p = run(exe, source, work, "wing_no_matplotlib", "cases/wing_elliptic_weissinger.info", [], env=env)
        lines = [l for l in p.stdout.splitlines() if l.startswith("plots: not made")]
        if len(lines) != 1 or "python3-matplotlib" not in lines[0]:
            fail(f"no matplotlib: expected one 'plots: not made' line naming python3-matplotlib, got:\n{p.stdout}")
        p = subprocess.run([exe, "plot", out], capture_output=True, text=True, env=env)
        if p.returncode != 1 or "matplotlib" not in p.stderr:
            fail(f"rotorflow plot without matplotlib: exit {p.returncode}, {p.stderr!r}")
    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
