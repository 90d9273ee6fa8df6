"""The directory of `advat population`: one AD-VAT run's snapshots against each other.

Tables: payoff.csv (every tracker snapshot x every target snapshot), nash_over_time.csv (the
zero-sum meta-Nash of the first k snapshots of each side) and cycling.csv (the paired test of
a later tracker against an earlier target). Plot: the payoff heatmap and, per role, the Nash
probability of each snapshot as k grows.
"""

import math
import os
import re

from advat import results as ar

TABLES = {"payoff": "payoff.csv", "nash_over_time": "nash_over_time.csv",
          "cycling": "cycling.csv"}
SCHEMAS = {
    "payoff.csv": (["tracker", "target", "scenario", "n", "ar_mean", "ar_se"],
                   ["n", "ar_mean", "ar_se"]),
    "nash_over_time.csv": (["k", "role", "strategy", "probability", "value", "gap"],
                           ["k", "probability", "value", "gap"]),
    "cycling.csv": (["tracker", "target", "tracker_ar", "contemporary_ar", "difference", "se",
                     "cycles"],
                    ["tracker_ar", "contemporary_ar", "difference", "se", "cycles"]),
}


def is_population(run_dir):
    return all(os.path.isfile(os.path.join(run_dir, f))
               for f in ("payoff.csv", "nash_over_time.csv", "cycling.csv"))


def load_tables(run_dir):
    return ar.read_tables(run_dir, TABLES, SCHEMAS)


def short_label(name):
    """'u0000000150' (a snapshot's file stem) -> '150'; other labels unchanged."""
    m = re.fullmatch(r"u0*(\d+)", str(name))
    return m.group(1) if m else str(name)


def _ordered(values):
    out = []
    for v in values:
        if str(v) not in out:
            out.append(str(v))
    return out


def payoff_matrix(run):
    """(trackers, targets, AR means as a list of rows), in the order of payoff.csv."""
    p = run.tables["payoff"]
    ar._require_rows(p, os.path.join(run.path, "payoff.csv"))
    trackers, targets = _ordered(p["tracker"]), _ordered(p["target"])
    m = [[float("nan")] * len(targets) for _ in trackers]
    for t, g, v in zip(p["tracker"], p["target"], p["ar_mean"]):
        m[trackers.index(str(t))][targets.index(str(g))] = v
    return trackers, targets, m


def nash_mass(run, role):
    """(ks, strategies, mass) with mass[s][k_index] the probability of strategy s in the
    equilibrium of the first k snapshots; nan where s is not among them."""
    t = run.tables["nash_over_time"]
    ar._require_rows(t, os.path.join(run.path, "nash_over_time.csv"))
    picked = [r for r in ar.rows(t) if r["role"] == role]
    ks = sorted({int(r["k"]) for r in picked})
    strategies = _ordered(r["strategy"] for r in picked)
    mass = [[float("nan")] * len(ks) for _ in strategies]
    for r in picked:
        mass[strategies.index(str(r["strategy"]))][ks.index(int(r["k"]))] = r["probability"]
    return ks, strategies, mass


def values(run):
    """{k: (value, gap)} of nash_over_time.csv."""
    out = {}
    for r in ar.rows(run.tables["nash_over_time"]):
        out[int(r["k"])] = (r["value"], r["gap"])
    return out


def verdict(run):
    c = run.tables["cycling"]
    n, hits = ar.n_rows(c), sum(1 for x in c["cycles"] if x == 1)
    if hits == 0:
        return f"no cycling detected: 0 of {n} pairs (later tracker vs earlier target)"
    return f"cycling: {hits} of {n} pairs (a later tracker loses to an earlier target)"


def _heatmap(fig, ax, matrix, xlabels, ylabels, cmap, title, cbar_label, annotate_fmt=None,
             vmin=None, vmax=None):
    import numpy as np

    data = np.ma.masked_invalid(np.array(matrix, dtype=float))
    cm = __import__("matplotlib").colormaps[cmap].copy()
    cm.set_bad("#eeeeee")
    im = ax.imshow(data, cmap=cm, aspect="auto", vmin=vmin, vmax=vmax, interpolation="nearest")
    step = max(1, math.ceil(max(len(xlabels), len(ylabels)) / 16))
    ax.set_xticks(range(0, len(xlabels), step), [xlabels[i] for i in range(0, len(xlabels), step)],
                  rotation=45 if len(xlabels) > 6 else 0, ha="right" if len(xlabels) > 6 else "center")
    ax.set_yticks(range(0, len(ylabels), step), [ylabels[i] for i in range(0, len(ylabels), step)])
    ax.set_title(title, fontsize=10)
    fig.colorbar(im, ax=ax, label=cbar_label, shrink=0.85)
    if annotate_fmt and len(xlabels) * len(ylabels) <= 100:
        lo, hi = np.nanmin(data), np.nanmax(data)
        for i in range(len(ylabels)):
            for j in range(len(xlabels)):
                v = matrix[i][j]
                if not ar.isnan(v):
                    dark = hi > lo and (v - lo) / (hi - lo) > 0.6
                    ax.text(j, i, annotate_fmt.format(v), ha="center", va="center", fontsize=8,
                            color="white" if dark else "black")
    return im


def _decimals(matrix):
    """Enough decimals to tell the cells of the matrix apart (0 for a range of 10 or more)."""
    finite = [v for row in matrix for v in row if not ar.isnan(v)]
    spread = max(finite) - min(finite) if finite else 0
    return 0 if spread >= 10 or spread == 0 else min(2, 1 - math.floor(math.log10(spread)))


def plot_population(run):
    """Three panels: AR of every tracker snapshot (rows) against every target snapshot
    (columns), cycling pairs boxed; the trackers' and the targets' Nash probability per
    snapshot (rows) for the game of the first k snapshots (columns)."""
    from matplotlib.patches import Rectangle

    trackers, targets, m = payoff_matrix(run)
    n = max(len(trackers), len(targets))
    fig = ar._new_figure(min(18.0, 9.0 + 0.9 * n), min(12.0, 4.0 + 0.35 * n))
    axes = fig.subplots(1, 3, width_ratios=[1.2, 1, 1])
    tl, gl = [short_label(t) for t in trackers], [short_label(g) for g in targets]
    _heatmap(fig, axes[0], m, gl, tl, "viridis",
             "AR: tracker snapshot (row) vs target snapshot (column)", "mean AR",
             "{:." + str(_decimals(m)) + "f}")
    axes[0].set_xlabel("target snapshot (global update)")
    axes[0].set_ylabel("tracker snapshot (global update)")
    for r in ar.rows(run.tables["cycling"]):
        if r["cycles"] == 1 and str(r["tracker"]) in trackers and str(r["target"]) in targets:
            i, j = trackers.index(str(r["tracker"])), targets.index(str(r["target"]))
            axes[0].add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="red",
                                        linewidth=2))
    for ax, role in ((axes[1], "tracker"), (axes[2], "target")):
        ks, strategies, mass = nash_mass(run, role)
        _heatmap(fig, ax, mass, [str(k) for k in ks], [short_label(s) for s in strategies],
                 "Blues", f"{role}s' Nash probability, game of the first k snapshots",
                 "probability", "{:.2f}", vmin=0, vmax=1)
        ax.set_xlabel("k (snapshots per side in the game)")
        ax.set_ylabel(f"{role} snapshot (global update)")
    where = os.path.join(*os.path.normpath(run.path).split(os.sep)[-2:])
    v = verdict(run)
    fig.suptitle(f"{where}: {v}" + (" (red boxes)" if v.startswith("cycling") else ""),
                 fontsize=11)
    return fig


def summary_text(run):
    out = ["zero-sum meta-Nash of the first k snapshots (value, gap, support):"]
    mass = {role: nash_mass(run, role) for role in ("tracker", "target")}
    for k, (v, gap) in sorted(values(run).items()):
        support = []
        for role in ("tracker", "target"):
            ks, strategies, p = mass[role]
            col = ks.index(k)
            support.append(", ".join(f"{short_label(s)} {p[i][col]:.2f}"
                                     for i, s in enumerate(strategies)
                                     if not ar.isnan(p[i][col]) and p[i][col] > 1e-6))
        out.append(f"  k={k}: value {v:.4g}, gap {gap:.2g}; tracker {support[0]} | target "
                   f"{support[1]}")
    out.append(verdict(run))
    return "\n".join(out)
