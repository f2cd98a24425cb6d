#!/usr/bin/env python3
"""Plots of the coupling study (docs/COUPLING.md) from the sweeps of studies/ (their sweep.csv,
records and case folders under SWEEPS, default out/) and the runs of scripts/study_coupling.py.

    bubble-cosim sweep studies/sphere_mstar_implicit.toml   # and shima_zc_mstar, shima_bbar
    OUT=out/study python scripts/study_plots.py     # needs matplotlib (a venv of your own)

Writes docs/img/implicit_iterations.png (C) and docs/img/shima_zc.png, docs/img/shima_bbar.png (D).
The explicit limits marked in the first are read from the explicit runs (smallest M* that ran to the
collapse, see study_coupling.stable).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_coupling as sc  # noqa: E402

IMG = os.path.join(sc.ROOT, "docs", "img")


def metas(prefix):
    out = []
    for n in sc.names():
        if n.startswith(prefix):
            m = sc.load(n)
            if m:
                out.append((n, m))
    return out


def explicit_limit():
    """Per explicit variant: (largest unstable, smallest stable) M* measured."""
    lim = {}
    for key, label, _, _ in sc.explicit_variants():
        st, un = [], []
        for n, m in metas(f"sphere_{key}_M"):
            ms = float(n.split("_M")[1])
            (st if sc.stable(m) else un).append(ms)
        if st:
            hi = min(st)
            lo = max([u for u in un if u < hi], default=None)
            lim[label] = (lo, hi)
    return lim


def implicit_plot():
    fig, ax = plt.subplots(figsize=(10.5, 4.8))
    for key, label, _, _ in sc.implicit_variants():
        pts = []
        for n, m in metas(f"sphere_{key}_M"):
            s = m.get("summary")
            if not s or m.get("t_last", 0.0) < 1.0:  # ran to (or just before) the collapse
                continue
            pts.append((float(n.split("_M")[1]), s["mean_iterations_per_step"], s["max_iterations_per_step"]))
        pts.sort()
        if not pts:
            continue
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label + " (mean)")
        ax.plot([p[0] for p in pts], [p[2] for p in pts], "x--", color=line.get_color(), alpha=0.6,
                label=label + " (max)")
    lim = explicit_limit()
    for i, (label, (lo, hi)) in enumerate(lim.items()):
        ax.axvline(hi, color=f"C{i + 3}", ls=":", lw=1.5, label=f"explicit limit: {label} ({lo:g} < M* <= {hi:g})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(0.4, 1100)
    ax.set_xlabel("M*")
    ax.set_ylabel("coupling iterations per step")
    ax.set_title("compliant_sphere, implicit schemes (coarse: 20 bubble / 30 shell panels, 30 x 1 el.)",
                 fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "implicit_iterations.png"), dpi=120)


def shima_plot(integ="full", fname="shima_zc.png", extra=None):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, z0 in enumerate(sc.SHIMA_Z0):
        pts = []
        for n, m in metas(f"shima_{integ}_z{z0}_tr"):
            s = m.get("summary")
            if not s or s.get("collapse_height") is None:
                continue
            tr = float(n.split("_tr")[1])
            pts.append((sc.mstar_shima(tr), s["collapse_height"], s.get("collapse_projected")))
        pts.sort()
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=f"C{i}", label=f"Z0 = {z0} ({integ})")
            pr = [p for p in pts if p[2]]
            if pr:
                ax.plot([p[0] for p in pr], [p[1] for p in pr], "o", mfc="none", ms=10, color=f"C{i}")
        if extra:
            pts = []
            for n, m in metas(f"shima_{extra}_z{z0}_tr"):
                s = m.get("summary")
                if not s or s.get("collapse_height") is None:
                    continue
                pts.append((sc.mstar_shima(float(n.split("_tr")[1])), s["collapse_height"]))
            pts.sort()
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "s--", color=f"C{i}",
                        label=f"Z0 = {z0} ({extra})")
        r = sc.load(f"shima_rigid_z{z0}")
        if r and r.get("summary", {}).get("collapse_height") is not None:
            ax.axhline(r["summary"]["collapse_height"], color=f"C{i}", ls=":",
                       label=f"rigid wall, Z0 = {z0}")
    ax.set_xlabel("M* = (rho_r t_r + rho_f t_f) / (rho_l Rmax)")
    ax.set_ylabel("collapse height z_c / Rmax")
    ax.set_title("shima_composite (circled: projected from the last valid state)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, fname), dpi=120)


def bbar_plot(z0=1.43):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for integ, mk in (("full", "o-"), ("bbar", "s--")):
        pts = []
        for tr in sc.SHIMA_TR:
            m = sc.load(f"shima_{integ}_z{z0}_tr{tr}")
            s = (m or {}).get("summary")
            if s and s.get("collapse_height") is not None:
                pts.append((sc.mstar_shima(tr), s["collapse_height"], s["structure_peak_vn_north"],
                            s["structure_peak_un_north"]))
        if not pts:
            continue
        x = [p[0] for p in pts]
        a1.plot(x, [p[1] for p in pts], mk, label=f"z_c, {integ}")
        a2.plot(x, [p[2] for p in pts], mk, color="C2", label=f"peak |vn| axis, {integ}")
        a2.plot(x, [p[3] for p in pts], mk, color="C3", label=f"peak |un - preload| axis, {integ}")
    for a in (a1, a2):
        a.set_xlabel("M*")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    a1.set_ylabel("z_c / Rmax")
    a2.set_ylabel("wall response on the axis")
    fig.suptitle(f"shima_composite, Z0 = {z0}: full 2x2 integration against B-bar", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "shima_bbar.png"), dpi=120)


if __name__ == "__main__":
    os.makedirs(IMG, exist_ok=True)
    implicit_plot()
    shima_plot()
    bbar_plot()
    print(json.dumps(explicit_limit(), indent=1))
