"""The pictures a CFD / rotor engineer looks at first, from a run's output folder
(DESIGN.md §5), written to OUT_DIR/plots/*.png. Each plot is made only when the
file it is drawn from exists:

  history.csv        convergence.png (residual per equation, log axis), forces.png
                     (unsteady runs: residual at the first / last subiteration per step)
  subiterations.csv  subiterations.png (Newton subiteration residuals)
  surface.csv        cp.png (Cp against x/c, negative up; experiment overlay with
                     --reference), cf.png for viscous runs
  loads.csv          loads.png (CL, CD, CM against s); loops.png (CL and CM against
                     alpha) when the angle of attack varies
  airloads.csv       airloads_M2cn.png, airloads_M2cm.png, airloads_M2cc.png (per
                     station against azimuth), airloads_map.png (radius-azimuth map)
  sections.csv       sections_cp.png (Cp per station) or spanwise_loading.png (wing)
  response.csv       tip_response.png
  hub_loads.csv      hub_loads.png
  sectional_loads.csv root_moments.png (force summation and curvature method)
  trim.csv           trim_convergence.png (residuals, controls)
  coupling.csv       coupling_convergence.png;  wake_history.csv  wake_convergence.png
  wake.csv           wake_geometry.png (top, side and rear views)
  tip_vortex.csv     tip_vortex.png (with the measured trajectory of tip_vortex_vs_data.csv)
  fan_plot.csv       fan_plot.png;  mode_shapes.csv  mode_shapes.png
  fit.csv            indicial_fit.png
  table.csv          cl_alpha.png, cd_alpha.png, cm_alpha.png; each averaged point's
                     points/<point>/unsteady/cl_history.png

Usage: python3 -m rotorflow.plot OUT_DIR [--reference FILE] [--quiet]
Exit codes: 0 done, 2 bad usage, 3 matplotlib missing (the caller says so).
"""
import argparse
import json
import math
import os
import sys

from rotorflow import read_csv

NO_MATPLOTLIB = 3


def _stations(values, wanted=(0.675, 0.775, 0.865, 0.92, 0.965), most=6):
    """At most `most` stations of `values`: the flight-test stations (DESIGN.md
    §4) when the data has stations near them, else spread over the span."""
    vals = sorted(set(values))
    if len(vals) <= most:
        return vals
    near = sorted({min(vals, key=lambda v: abs(v - w)) for w in wanted})
    if all(min(abs(n - w) for n in near) < 0.02 for w in wanted):
        return near
    step = (len(vals) - 1) / (most - 1)
    return sorted({vals[round(i * step)] for i in range(most)})


class Plotter:
    def __init__(self, out_dir, reference=None, quiet=False):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np

        self.plt, self.np = plt, np
        self.out = out_dir
        self.dir = os.path.join(out_dir, "plots")
        self.reference = reference
        self.quiet = quiet
        self.written = []
        self.failed = False
        self.name = os.path.basename(os.path.normpath(out_dir))
        try:
            with open(os.path.join(out_dir, "summary.json")) as f:
                self.name = json.load(f).get("case", self.name)
        except (OSError, ValueError):
            pass
        plt.rcParams.update({"figure.dpi": 110, "savefig.dpi": 110, "axes.grid": True, "grid.alpha": 0.35,
                             "font.size": 10, "legend.fontsize": 8, "legend.framealpha": 0.85})

    # -- helpers ---------------------------------------------------------------
    def csv(self, name, folder=None):
        path = os.path.join(folder or self.out, name)
        if not os.path.isfile(path):
            return None
        t = read_csv(path)
        if not t or not any(len(v) for v in t.values()):
            return None
        return {k: (self.np.asarray(v, dtype=float) if all(isinstance(x, float) for x in v) else v)
                for k, v in t.items()}

    def figure(self, rows=1, cols=1, size=(7.5, 4.6), **kw):
        fig, ax = self.plt.subplots(rows, cols, figsize=size, squeeze=False, **kw)
        return fig, ax

    def save(self, fig, name, title, folder=None):
        fig.suptitle(f"{self.name}: {title}", fontsize=11)
        fig.tight_layout()
        d = folder or self.dir
        os.makedirs(d, exist_ok=True)
        path = os.path.join(d, name)
        fig.savefig(path)
        self.plt.close(fig)
        self.written.append(os.path.relpath(path, self.out))

    @staticmethod
    def has(t, *cols):
        return t is not None and all(c in t for c in cols)

    def periodic(self, psi, *ys):
        """Azimuth series closed at 360 deg (the value at 0 repeated), as a
        periodic rotor quantity is drawn."""
        np = self.np
        order = np.argsort(psi)
        psi = np.asarray(psi)[order]
        ys = [np.asarray(y)[order] for y in ys]
        if len(psi) > 1 and abs(psi[0]) < 1e-9 and psi[-1] < 360 - 1e-9:
            psi = np.append(psi, 360.0)
            ys = [np.append(y, y[0]) for y in ys]
        return (psi, *ys)

    def positive(self, y):
        y = self.np.asarray(y, dtype=float)
        return self.np.where(y > 0, y, self.np.nan)

    # -- flow ------------------------------------------------------------------
    def history(self):
        t = self.csv("history.csv")
        if self.has(t, "iteration", "residual"):
            fig, ax = self.figure()
            a = ax[0][0]
            names = [("res_rho", "continuity"), ("res_rhou", "x-momentum"), ("res_rhov", "y-momentum"),
                     ("res_rhow", "z-momentum"), ("res_e", "energy")]
            drawn = False
            for c, label in names:
                if c in t and self.np.nanmax(t[c]) > 0:
                    a.semilogy(t["iteration"], self.positive(t[c]), label=label, lw=1.2)
                    drawn = True
            if not drawn:
                a.semilogy(t["iteration"], self.positive(t["residual"]), label="residual", lw=1.2)
            if "max_res_rho" in t:
                a.semilogy(t["iteration"], self.positive(t["max_res_rho"]), "k:", lw=0.8, label="max |continuity|")
            a.set_xlabel("iteration")
            a.set_ylabel("residual R/V (RMS)")
            a.legend(loc="upper right")
            self.save(fig, "convergence.png", "residual convergence per equation")
            forces = [c for c in ("cl", "cd", "cm") if c in t]
            if forces:
                fig, ax = self.figure(len(forces), 1, size=(7.5, 2.0 + 1.5 * len(forces)), sharex=True)
                for a, c in zip(ax[:, 0], forces):
                    a.plot(t["iteration"], t[c], lw=1.2)
                    a.set_ylabel(c.upper() if c != "cm" else "CM (c/4)")
                    last = t[c][-1]
                    a.axhline(last, color="grey", lw=0.6, ls="--")
                    a.text(0.99, 0.06, f"last {last:.6g}", transform=a.transAxes, ha="right", va="bottom",
                           fontsize=8, color="dimgrey")
                ax[-1][0].set_xlabel("iteration")
                self.save(fig, "forces.png", "force coefficient history")
        elif self.has(t, "step", "residual_first", "residual_last"):
            fig, ax = self.figure()
            a = ax[0][0]
            a.semilogy(t["step"], self.positive(t["residual_first"]), label="first subiteration", lw=1.2)
            a.semilogy(t["step"], self.positive(t["residual_last"]), label="after the last subiteration", lw=1.2)
            a.set_xlabel("time step")
            a.set_ylabel("density residual R*/V (RMS)")
            if "subiterations" in t:
                b = a.twinx()
                b.plot(t["step"], t["subiterations"], color="grey", lw=0.7, alpha=0.7, label="subiterations")
                b.set_ylabel("subiterations", color="grey")
                b.grid(False)
            a.legend(loc="upper right")
            self.save(fig, "convergence.png", "dual-time convergence per step")

    def subiterations(self):
        t = self.csv("subiterations.csv")
        if not self.has(t, "step", "subiteration"):
            return
        fig, ax = self.figure()
        a = ax[0][0]
        k = self.np.arange(len(t["step"]))
        for c, label in [("res_rho", "continuity"), ("res_rhou", "x-momentum"), ("res_rhov", "y-momentum"),
                         ("res_e", "energy"), ("res_turb", "turbulence")]:
            if c in t and self.np.nanmax(t[c]) > 0:
                a.semilogy(k, self.positive(t[c]), lw=0.8, label=label)
        a.set_xlabel("subiteration (all steps in sequence)")
        a.set_ylabel("residual R*/V (RMS)")
        a.legend(loc="upper right")
        self.save(fig, "subiterations.png", "Newton subiteration residuals")

    def _reference_points(self):
        """x/c, Cp pairs of a reference file: comma or white space separated,
        any header or comment lines skipped."""
        xs, cps = [], []
        with open(self.reference) as f:
            for line in f:
                parts = line.replace(",", " ").split()
                try:
                    x, cp = float(parts[0]), float(parts[1])
                except (ValueError, IndexError):
                    continue
                xs.append(x)
                cps.append(cp)
        return xs, cps

    def surface(self):
        t = self.csv("surface.csv")
        if not self.has(t, "x", "cp"):
            return
        np = self.np
        x, y, cp = t["x"], t.get("y", np.zeros_like(t["x"])), t["cp"]
        three_d = "z" in t and np.nanmax(np.abs(t["z"])) > 0
        fig, ax = self.figure()
        a = ax[0][0]
        if three_d:
            a.plot(x, cp, ".", ms=2, label="CFD (all wall faces)")
        else:
            # Split at the leading edge (the face of minimum x); upper = larger mean y.
            k = int(np.argmin(x))
            s1, s2 = slice(0, k + 1), slice(k, len(x))
            upper, lower = (s1, s2) if np.mean(y[s1]) > np.mean(y[s2]) else (s2, s1)
            a.plot(x[upper], cp[upper], "-", lw=1.3, color="C0", label="upper surface")
            a.plot(x[lower], cp[lower], "-", lw=1.3, color="C1", label="lower surface")
        if self.reference:
            rx, rc = self._reference_points()
            a.plot(rx, rc, "o", mfc="none", mec="k", ms=4, label=f"reference ({os.path.basename(self.reference)})")
        a.invert_yaxis()
        a.set_xlabel("x/c")
        a.set_ylabel("Cp")
        a.legend(loc="lower right" if not three_d else "best")
        self.save(fig, "cp.png", "surface pressure")
        if "cf" in t and np.nanmax(np.abs(t["cf"])) > 0:
            fig, ax = self.figure()
            ax[0][0].plot(x, t["cf"], ".", ms=2)
            ax[0][0].set_xlabel("x/c")
            ax[0][0].set_ylabel("Cf")
            self.save(fig, "cf.png", "skin friction")

    def loads(self):
        t = self.csv("loads.csv")
        if not self.has(t, "s"):
            return
        cols = [c for c in ("cl", "cd", "cm", "cn") if c in t]
        fig, ax = self.figure(len(cols), 1, size=(7.5, 1.8 + 1.4 * len(cols)), sharex=True)
        for a, c in zip(ax[:, 0], cols):
            a.plot(t["s"], t[c], lw=1.1)
            a.set_ylabel(c.upper())
        ax[-1][0].set_xlabel("s (semichords travelled)")
        self.save(fig, "loads.png", "unsteady loads")
        if "alpha_deg" in t and self.np.ptp(t["alpha_deg"]) > 1e-6:
            fig, ax = self.figure(1, 2, size=(9, 4.2))
            for a, c, label in ((ax[0][0], "cl", "CL"), (ax[0][1], "cm", "CM")):
                if c not in t:
                    continue
                a.plot(t["alpha_deg"], t[c], lw=1.0)
                a.plot(t["alpha_deg"][0], t[c][0], "o", ms=4, color="C3", label="start")
                a.set_xlabel("alpha (deg)")
                a.set_ylabel(label)
                a.legend()
            self.save(fig, "loops.png", "unsteady loops (CL, CM against alpha)")

    def sections(self):
        t = self.csv("sections.csv")
        if self.has(t, "eta", "cl_over_CL"):
            fig, ax = self.figure()
            a = ax[0][0]
            a.plot(t["eta"], t["cl_over_CL"], "o-", ms=3, label="cl / CL (section lift coefficient)")
            if "chord" in t:
                # The span load c cl / (c_mean CL): elliptic for minimum induced drag.
                a.plot(t["eta"], t["chord"] * t["cl_over_CL"], "s-", ms=3, label="c cl / (c_mean CL) (span load)")
            a.set_xlabel("eta = 2y/b")
            a.set_ylabel("normalised loading")
            a.set_ylim(bottom=0)
            a.legend(loc="lower center")
            self.save(fig, "spanwise_loading.png", "spanwise loading")
        elif self.has(t, "r_R", "x_c", "cp"):
            stations = _stations(list(t["r_R"]))
            n = len(stations)
            cols = min(n, 3)
            rows = math.ceil(n / cols)
            fig, ax = self.figure(rows, cols, size=(3.4 * cols, 3.0 * rows))
            surf = t.get("surface", ["upper"] * len(t["r_R"]))
            for i, r in enumerate(stations):
                a = ax[i // cols][i % cols]
                for side, color in (("upper", "C0"), ("lower", "C1")):
                    idx = [k for k in range(len(t["r_R"])) if abs(t["r_R"][k] - r) < 1e-9 and
                           (surf[k] == side or (isinstance(surf[k], float) and (surf[k] == 0) == (side == "upper")))]
                    if idx:
                        order = sorted(idx, key=lambda k: t["x_c"][k])
                        a.plot([t["x_c"][k] for k in order], [t["cp"][k] for k in order], "-", color=color,
                               lw=1.1, label=side)
                a.invert_yaxis()
                a.set_title(f"r/R = {r:.3g}", fontsize=9)
                a.set_xlabel("x/c")
                a.set_ylabel("Cp")
                a.legend(fontsize=7)
            for j in range(n, rows * cols):
                ax[j // cols][j % cols].set_visible(False)
            self.save(fig, "sections_cp.png", "Cp per station")

    # -- rotor -----------------------------------------------------------------
    def airloads(self):
        t = self.csv("airloads.csv")
        if not self.has(t, "r_R", "psi_deg"):
            return
        np = self.np
        labels = {"M2cn": "M² Cn", "M2cm": "M² Cm (c/4)", "M2cc": "M² Cc"}
        stations = _stations(list(t["r_R"]))
        for q in ("M2cn", "M2cm", "M2cc"):
            if q not in t:
                continue
            fig, ax = self.figure()
            a = ax[0][0]
            for r in stations:
                m = np.abs(t["r_R"] - r) < 1e-9
                # A time-accurate run writes every step of several revolutions:
                # the rows are in time order, so the last value per azimuth is
                # the last revolution's.
                last = {}
                for p_deg, v in zip(t["psi_deg"][m], t[q][m]):
                    last[round(float(p_deg), 6)] = v
                psi, y = self.periodic(np.array(list(last.keys())), np.array(list(last.values())))
                a.plot(psi, y, lw=1.2, label=f"r/R = {r:.3g}")
            a.set_xlim(0, 360)
            a.set_xticks(range(0, 361, 45))
            a.set_xlabel("azimuth ψ (deg)")
            a.set_ylabel(labels[q])
            a.legend(loc="best")
            self.save(fig, f"airloads_{q}.png", f"sectional airloads {labels[q]} against azimuth")
        if "M2cn" in t:
            r_vals = np.unique(t["r_R"])
            p_vals = np.unique(t["psi_deg"])
            if len(r_vals) >= 2 and len(p_vals) >= 3:
                grid = np.full((len(p_vals), len(r_vals)), np.nan)
                ir = np.searchsorted(r_vals, t["r_R"])
                ip = np.searchsorted(p_vals, t["psi_deg"])
                grid[ip, ir] = t["M2cn"]
                # Close the disc: psi = 360 repeats psi = 0.
                if p_vals[0] == 0 and p_vals[-1] < 360:
                    p_vals = np.append(p_vals, 360.0)
                    grid = np.vstack([grid, grid[:1]])
                fig = self.plt.figure(figsize=(6.2, 5.6))
                a = fig.add_subplot(projection="polar")
                # DESIGN.md §7: psi = 0 aft (bottom of the page, flight upwards), counter-clockwise.
                a.set_theta_zero_location("S")
                a.set_theta_direction(1)
                c = a.contourf(np.radians(p_vals), r_vals, grid.T, levels=24, cmap="viridis")
                fig.colorbar(c, ax=a, pad=0.1, label="M² Cn")
                a.set_rlim(0, 1)
                a.set_rticks([0.25, 0.5, 0.75, 1.0])
                a.set_xticks(np.radians(range(0, 360, 45)))
                a.set_xticklabels([f"ψ={d}°" if d % 90 == 0 else f"{d}°" for d in range(0, 360, 45)], fontsize=8)
                self.save(fig, "airloads_map.png", "M² Cn over the rotor disc (r/R, ψ; flight up)")

    def response(self):
        t = self.csv("response.csv")
        if self.has(t, "psi_deg", "tip_flap_m"):
            cols = [("tip_flap_m", "flap w (m)"), ("tip_lag_m", "lag v (m)"), ("tip_torsion_deg", "torsion (deg)")]
            psi = t["psi_deg"]
        elif self.has(t, "r_m", "psi_deg", "w_m"):
            tip = self.np.max(t["r_m"])
            m = self.np.abs(t["r_m"] - tip) < 1e-12
            t = {k: v[m] for k, v in t.items()}
            psi = t["psi_deg"]
            cols = [("w_m", "flap w (m)"), ("v_m", "lag v (m)"), ("phi_rad", "torsion (rad)")]
        else:
            return
        cols = [(c, l) for c, l in cols if c in t]
        fig, ax = self.figure(len(cols), 1, size=(7.5, 2 + 1.5 * len(cols)), sharex=True)
        for a, (c, label) in zip(ax[:, 0], cols):
            a.plot(*self.periodic(psi, t[c]), lw=1.2)
            a.set_ylabel(label)
        ax[-1][0].set_xlim(0, 360)
        ax[-1][0].set_xticks(range(0, 361, 45))
        ax[-1][0].set_xlabel("azimuth ψ (deg)")
        self.save(fig, "tip_response.png", "blade tip response")

    def hub_loads(self):
        t = self.csv("hub_loads.csv")
        if not self.has(t, "psi_deg", "Fz_N"):
            return
        fig, ax = self.figure(2, 1, size=(7.5, 5.5), sharex=True)
        for c in ("Fx_N", "Fy_N", "Fz_N"):
            if c in t:
                ax[0][0].plot(*self.periodic(t["psi_deg"], t[c] - self.np.mean(t[c])), lw=1.2,
                              label=f"{c[:2]} (mean {self.np.mean(t[c]):.4g} N)")
        for c in ("Mx_Nm", "My_Nm", "Mz_Nm"):
            if c in t:
                ax[1][0].plot(*self.periodic(t["psi_deg"], t[c] - self.np.mean(t[c])), lw=1.2,
                              label=f"{c[:2]} (mean {self.np.mean(t[c]):.4g} N m)")
        ax[0][0].set_ylabel("force - mean (N)")
        ax[1][0].set_ylabel("moment - mean (N m)")
        ax[1][0].set_xlabel("azimuth ψ (deg)")
        ax[1][0].set_xlim(0, 360)
        ax[1][0].set_xticks(range(0, 361, 45))
        for a in ax[:, 0]:
            a.legend(loc="best")
        self.save(fig, "hub_loads.png", "fixed-frame hub loads (vibratory part)")

    def root_moments(self):
        t = self.csv("sectional_loads.csv")
        if not self.has(t, "r_m", "psi_deg", "flap_moment_Nm"):
            return
        np = self.np
        root = np.min(t["r_m"])
        m = np.abs(t["r_m"] - root) < 1e-12
        fig, ax = self.figure()
        a = ax[0][0]
        for c, cc, label, color in (("flap_moment_Nm", "flap_moment_curvature_Nm", "flap", "C0"),
                                    ("lag_moment_Nm", "lag_moment_curvature_Nm", "lag", "C1"),
                                    ("torsion_Nm", "torsion_curvature_Nm", "torsion", "C2")):
            if c in t:
                a.plot(*self.periodic(t["psi_deg"][m], t[c][m]), "-", color=color, lw=1.2,
                       label=f"{label}, force summation")
            if cc in t:
                a.plot(t["psi_deg"][m], t[cc][m], "o", color=color, ms=2.5, label=f"{label}, curvature")
        a.set_xlabel("azimuth ψ (deg)")
        a.set_ylabel("moment (N m)")
        a.set_xlim(0, 360)
        a.set_xticks(range(0, 361, 45))
        a.legend(loc="best")
        self.save(fig, "root_moments.png", f"root moments of one blade (r = {root:.3g} m)")

    def trim(self):
        t = self.csv("trim.csv")
        if not self.has(t, "iteration"):
            return
        fig, ax = self.figure(2, 1, size=(7.5, 6), sharex=True)
        for c, label in (("trim_residual", "trim (Eq. 3.7)"), ("response_residual", "response (Eq. 3.6)"),
                         ("inflow_residual", "inflow")):
            if c in t and self.np.nanmax(t[c]) > 0:
                ax[0][0].semilogy(t["iteration"], self.positive(t[c]), "o-", ms=3, lw=1.2, label=label)
        ax[0][0].set_ylabel("residual")
        ax[0][0].legend(loc="best")
        for c in ("theta0_deg", "theta1c_deg", "theta1s_deg", "alpha_s_deg", "phi_s_deg"):
            if c in t and self.np.ptp(t[c]) + abs(t[c][-1]) > 0:
                ax[1][0].plot(t["iteration"], t[c], "o-", ms=3, lw=1.2, label=c.replace("_deg", ""))
        ax[1][0].set_ylabel("control (deg)")
        ax[1][0].set_xlabel("coupling / trim iteration")
        ax[1][0].legend(loc="best")
        self.save(fig, "trim_convergence.png", "trim and coupling convergence")

    def coupling(self):
        t = self.csv("coupling.csv")
        if self.has(t, "iteration", "ct"):
            fig, ax = self.figure(2, 1, size=(7.5, 5.5), sharex=True)
            ax[0][0].plot(t["iteration"], t["ct"], "o-", ms=3)
            ax[0][0].set_ylabel("C_T")
            if "wake_rms_change_R" in t:
                ax[1][0].semilogy(t["iteration"], self.positive(t["wake_rms_change_R"]), "o-", ms=3)
                ax[1][0].set_ylabel("wake RMS change / R")
            ax[1][0].set_xlabel("coupling iteration")
            self.save(fig, "coupling_convergence.png", "airload-wake coupling convergence")
        w = self.csv("wake_history.csv")
        if self.has(w, "coupling_iteration", "iteration", "rms_change_R"):
            fig, ax = self.figure()
            for c in sorted(set(w["coupling_iteration"])):
                m = w["coupling_iteration"] == c
                ax[0][0].semilogy(w["iteration"][m], self.positive(w["rms_change_R"][m]), lw=1.1,
                                  label=f"coupling {int(c)}")
            ax[0][0].set_xlabel("wake (PIPC) iteration")
            ax[0][0].set_ylabel("RMS change of the free nodes / R")
            ax[0][0].legend(loc="best", ncol=2)
            self.save(fig, "wake_convergence.png", "free-wake convergence")

    def wake(self):
        t = self.csv("wake.csv")
        if not self.has(t, "blade", "filament", "age_deg", "x", "y", "z"):
            return
        np = self.np
        first = t["age_deg"] == np.min(t["age_deg"])
        radius = np.max(np.hypot(t["x"][first], t["y"][first])) or 1.0
        fig, ax = self.figure(1, 3, size=(13, 4.6))
        views = ((0, "y", "x", "top view (flight up)", "y/R (advancing side)", "x/R (forward)"),
                 (1, "x", "z", "side view", "x/R (forward)", "z/R (up)"),
                 (2, "y", "z", "rear view", "y/R (advancing side)", "z/R (up)"))
        for b in sorted(set(t["blade"])):
            for f in sorted(set(t["filament"])):
                m = (t["blade"] == b) & (t["filament"] == f)
                order = np.argsort(t["age_deg"][m])
                style = "-" if f == 0 else ":"
                for i, h, v, *_ in views:
                    ax[0][i].plot(t[h][m][order] / radius, t[v][m][order] / radius, style, lw=0.9,
                                  color=f"C{int(b) % 10}",
                                  label=(f"blade {int(b)}" if f == 0 and i == 0 else None))
        for i, h, v, title, xl, yl in views:
            ax[0][i].set_title(title, fontsize=9)
            ax[0][i].set_xlabel(xl)
            ax[0][i].set_ylabel(yl)
            ax[0][i].set_aspect("equal", adjustable="datalim")
        ax[0][0].legend(loc="best", fontsize=7)
        self.save(fig, "wake_geometry.png", "wake geometry (solid: tip vortex, dotted: root)")

    def tip_vortex(self):
        t = self.csv("tip_vortex.csv")
        if not self.has(t, "age_deg", "r_R", "z_R_below"):
            return
        fig, ax = self.figure(2, 1, size=(7.5, 5.5), sharex=True)
        ax[0][0].plot(t["age_deg"], t["r_R"], lw=1.3, label="computed")
        ax[1][0].plot(t["age_deg"], t["z_R_below"], lw=1.3, label="computed")
        d = self.csv("tip_vortex_vs_data.csv")
        if self.has(d, "quantity", "age_deg", "measured"):
            for q, a in ((0, ax[0][0]), (1, ax[1][0])):
                m = d["quantity"] == q
                a.plot(d["age_deg"][m], d["measured"][m], "o", mfc="none", mec="k", ms=4, label="measured")
        ax[0][0].set_ylabel("r/R")
        ax[1][0].set_ylabel("z/R below the rotor")
        ax[1][0].invert_yaxis()
        ax[1][0].set_xlabel("wake age (deg)")
        for a in ax[:, 0]:
            a.legend(loc="best")
        self.save(fig, "tip_vortex.png", "tip vortex trajectory")

    # -- structure -------------------------------------------------------------
    def fan_plot(self):
        t = self.csv("fan_plot.csv")
        if not self.has(t, "omega_rad_s", "frequency_hz", "mode"):
            return
        np = self.np
        fig, ax = self.figure(size=(7, 5.5))
        a = ax[0][0]
        speed = t["omega_rad_s"] / (2 * math.pi)
        for mode in sorted(set(t["mode"])):
            m = t["mode"] == mode
            label = t["label"][int(np.flatnonzero(m)[-1])] if "label" in t else f"mode {int(mode)}"
            a.plot(speed[m], t["frequency_hz"][m], "o-", ms=3, lw=1.3, label=str(label))
        top = np.max(speed)
        for n in range(1, 9):
            a.plot([0, top], [0, n * top], color="grey", lw=0.6, ls="--")
            if n * top <= np.max(t["frequency_hz"]) * 1.05:
                a.annotate(f"{n}/rev", xy=(top, n * top), fontsize=7, color="grey", ha="right", va="bottom")
        if "omega_ratio" in t:
            nominal = speed[np.argmin(np.abs(t["omega_ratio"] - 1))]
            a.axvline(nominal, color="k", lw=0.8, ls=":", label="nominal speed")
        a.set_ylim(0, np.max(t["frequency_hz"]) * 1.08)
        a.set_xlim(0, top * 1.02)
        a.set_xlabel("rotor speed (Hz)")
        a.set_ylabel("natural frequency (Hz)")
        a.legend(loc="upper left")
        self.save(fig, "fan_plot.png", "fan plot")

    def mode_shapes(self):
        t = self.csv("mode_shapes.csv")
        if not self.has(t, "mode", "r_m", "w", "v", "phi"):
            return
        fig, ax = self.figure(1, 3, size=(12, 4))
        for mode in sorted(set(t["mode"])):
            m = t["mode"] == mode
            label = t["label"][int(self.np.flatnonzero(m)[0])] if "label" in t else f"mode {int(mode)}"
            for a, c in zip(ax[0], ("w", "v", "phi")):
                a.plot(t["r_m"][m], t[c][m], lw=1.2, label=str(label))
        for a, title in zip(ax[0], ("flap w", "lag v", "torsion phi")):
            a.set_title(title, fontsize=9)
            a.set_xlabel("r (m)")
        ax[0][0].legend(loc="best")
        self.save(fig, "mode_shapes.png", "mode shapes (mass-normalised)")

    def indicial_fit(self):
        t = self.csv("fit.csv")
        if not self.has(t, "s", "data", "fit"):
            return
        fig, ax = self.figure(2, 1, size=(7.5, 5.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
        ax[0][0].plot(t["s"], t["data"], "k.", ms=2, label="data")
        ax[0][0].plot(t["s"], t["fit"], "C3-", lw=1.2, label="fitted series")
        ax[0][0].set_ylabel("response")
        ax[0][0].legend(loc="best")
        if "error" in t:
            ax[1][0].plot(t["s"], t["error"], lw=1.0)
            ax[1][0].set_ylabel("fit - data")
        ax[1][0].set_xlabel("s (semichords)")
        self.save(fig, "indicial_fit.png", "indicial response and its exponential fit")

    # -- airfoil tables --------------------------------------------------------
    def table(self):
        t = self.csv("table.csv")
        if not self.has(t, "mach", "alpha_deg", "cl", "status"):
            return
        np = self.np
        has_value = np.array([s in ("converged", "max_iterations", "averaged") for s in t["status"]])
        averaged = np.array([s == "averaged" for s in t["status"]])
        for c, label, name in (("cl", "CL", "cl_alpha.png"), ("cd", "CD", "cd_alpha.png"),
                               ("cm", "CM (c/4)", "cm_alpha.png")):
            if c not in t:
                continue
            fig, ax = self.figure()
            a = ax[0][0]
            for mach in sorted(set(t["mach"])):
                m = (t["mach"] == mach) & has_value
                order = np.argsort(t["alpha_deg"][m])
                a.plot(t["alpha_deg"][m][order], t[c][m][order], "o-", ms=3, lw=1.2, label=f"M {mach:g}")
            if averaged.any():
                a.plot(t["alpha_deg"][averaged], t[c][averaged], "s", mfc="none", mec="k", ms=7,
                       label="time-averaged")
            a.set_xlabel("alpha (deg)")
            a.set_ylabel(label)
            a.legend(loc="best")
            self.save(fig, name, f"{label} against alpha")
        # Each averaged point: the lift history of its rerun with the averaging interval (thesis Fig. 3.4).
        for k in np.flatnonzero(averaged):
            folder = os.path.join(self.out, "points", str(t["folder"][k]), "unsteady")
            loads = self.csv("loads.csv", folder)
            if not self.has(loads, "time", "cl"):
                continue
            t0 = t["average_t_start"][k]
            t1 = t0 + t["average_time"][k]
            mean = t["cl"][k]  # the table's average (whole CL periods in the interval)
            fig, ax = self.figure()
            a = ax[0][0]
            a.plot(loads["time"], loads["cl"], lw=1.0, label="CL")
            a.axvspan(t0, t1, color="C2", alpha=0.12, label="averaging interval")
            a.plot([t0, t1], [mean, mean], "C3-", lw=1.5,
                   label=f"mean {t['cl'][k]:.5f} ({int(t['average_periods'][k])} periods)")
            a.set_xlabel("t (c / a_inf)")
            a.set_ylabel("CL")
            a.legend(loc="best")
            self.name, keep = f"M {t['mach'][k]:g}, alpha {t['alpha_deg'][k]:g} deg", self.name
            self.save(fig, "cl_history.png", "time-accurate CL", folder=folder)
            self.name = keep

    def all(self):
        for step in (self.history, self.subiterations, self.surface, self.loads, self.sections, self.airloads,
                     self.response, self.hub_loads, self.root_moments, self.trim, self.coupling, self.wake,
                     self.tip_vortex, self.fan_plot, self.mode_shapes, self.indicial_fit, self.table):
            try:
                step()
            except Exception as e:  # one bad file never stops the other pictures
                self.plt.close("all")
                print(f"warning: plot {step.__name__}: {type(e).__name__}: {e}", file=sys.stderr)
                self.failed = True
        return self.written


def plot(out_dir, reference=None, quiet=True):
    """Makes every plot the files of `out_dir` allow; returns the files written
    (relative to out_dir)."""
    p = Plotter(out_dir, reference, quiet)
    return p.all()


def main(argv=None):
    ap = argparse.ArgumentParser(prog="rotorflow plot", description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("--reference", help="experiment / reference Cp file (x/c, Cp columns), drawn on cp.png")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
    except ImportError:
        return NO_MATPLOTLIB
    if not os.path.isdir(a.out_dir):
        print(f"error: plot: no such output folder {a.out_dir}", file=sys.stderr)
        return 2
    p = Plotter(a.out_dir, a.reference, a.quiet)
    files = p.all()
    if not a.quiet:
        shown = ", ".join(os.path.basename(f) for f in files[:8]) + (", ..." if len(files) > 8 else "")
        print(f"plots: {len(files)} in {os.path.join(a.out_dir, 'plots')}" + (f" ({shown})" if files else ""))
    return 1 if p.failed else 0


if __name__ == "__main__":
    sys.exit(main())
