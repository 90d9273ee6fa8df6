"""The directory of `advat psro`: Policy-Space Response Oracles on tracker and target
populations.

Tables: psro.csv (per iteration: populations, env steps of the best responses so far, the
meta value and NashConv with their bootstrap intervals over episodes) and
meta_strategies.csv (each strategy's probability in every iteration's meta-strategies).
Plot: NashConv (with its interval) and the meta value against env steps, and per role the
meta-strategy mass of each strategy over the iterations. The intervals are the ones
psro.csv holds: nothing is recomputed here.
"""

import os

from advat import results as ar

TABLES = {"psro": "psro.csv", "meta_strategies": "meta_strategies.csv"}
SCHEMAS = {
    "psro.csv": (["iteration", "trackers", "targets", "env_steps", "wall_seconds", "meta_value",
                  "meta_value_lo", "meta_value_hi", "br_tracker_value", "br_target_value",
                  "nash_conv", "nash_conv_lo", "nash_conv_hi"],
                 None),  # every column is a number
    "meta_strategies.csv": (["iteration", "role", "strategy", "probability"],
                            ["iteration", "probability"]),
}


def is_psro(run_dir):
    return all(os.path.isfile(os.path.join(run_dir, f)) for f in TABLES.values())


def load_tables(run_dir):
    return ar.read_tables(run_dir, TABLES, SCHEMAS)


def meta_mass(run, role):
    """(iterations, strategies, mass) with mass[s][i] the probability of strategy s in the
    meta-strategy of iterations[i]; nan before s joined the population."""
    t = run.tables["meta_strategies"]
    ar._require_rows(t, os.path.join(run.path, "meta_strategies.csv"))
    picked = [r for r in ar.rows(t) if r["role"] == role]
    iterations = sorted({int(r["iteration"]) for r in picked})
    strategies = []
    for r in picked:
        if str(r["strategy"]) not in strategies:
            strategies.append(str(r["strategy"]))
    mass = [[float("nan")] * len(iterations) for _ in strategies]
    for r in picked:
        mass[strategies.index(str(r["strategy"]))][iterations.index(int(r["iteration"]))] = \
            r["probability"]
    return iterations, strategies, mass


def _band(ax, x, mean, lo, hi, color, label):
    ax.plot(x, mean, "o-", color=color, label=label, linewidth=1.8, markersize=4)
    xs = [a for a, l, h in zip(x, lo, hi) if not (ar.isnan(l) or ar.isnan(h))]
    if xs:
        ax.fill_between(xs, [l for l, h in zip(lo, hi) if not (ar.isnan(l) or ar.isnan(h))],
                        [h for l, h in zip(lo, hi) if not (ar.isnan(l) or ar.isnan(h))],
                        color=color, alpha=0.2, linewidth=0, label=f"{label}: interval")


def _stacked(ax, iterations, strategies, mass, role):
    import matplotlib

    cmap = matplotlib.colormaps["tab10" if len(strategies) <= 10 else "tab20"]
    bottom = [0.0] * len(iterations)
    for s, (name, row) in enumerate(zip(strategies, mass)):
        h = [0.0 if ar.isnan(v) else v for v in row]
        ax.bar(iterations, h, bottom=bottom, color=cmap(s % cmap.N), edgecolor="white",
               linewidth=0.5, label=name, width=0.8)
        for i, (b, v) in enumerate(zip(bottom, h)):
            if v >= 0.08:
                ax.text(iterations[i], b + v / 2, name if len(strategies) <= 12 else "",
                        ha="center", va="center", fontsize=7)
        bottom = [b + v for b, v in zip(bottom, h)]
    ax.set_xticks(iterations)
    ax.set_ylim(0, 1)
    ax.set_xlabel("PSRO iteration")
    ax.set_ylabel("probability")
    ax.set_title(f"{role}s' meta-strategy per iteration", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)


def plot_psro(run):
    """Three panels: NashConv with its interval and the meta value with its interval
    against the best responses' env steps; the trackers' and the targets' meta-strategy
    mass per strategy over the iterations."""
    p = run.tables["psro"]
    ar._require_rows(p, os.path.join(run.path, "psro.csv"))
    fig = ar._new_figure(15.0, 4.8)
    axes = fig.subplots(1, 3, width_ratios=[1.3, 1, 1])
    ax = axes[0]
    steps = p["env_steps"]
    _band(ax, steps, p["nash_conv"], p["nash_conv_lo"], p["nash_conv_hi"], "#6a3d9a",
          "NashConv")
    _band(ax, steps, p["meta_value"], p["meta_value_lo"], p["meta_value_hi"], ar.TRACKER_COLOR,
          "meta value")
    ax.axhline(0, color="#888888", linewidth=0.8)
    for x, y, it in zip(steps, p["nash_conv"], p["iteration"]):
        ax.annotate(f"it {int(it)}", (x, y), textcoords="offset points", xytext=(0, 7),
                    ha="center", fontsize=7, color="#555555")
    ax.set_xlabel("env steps of every best response so far")
    ax.set_ylabel("tracker's AR (reward)")
    ax.set_title("NashConv and meta value (intervals over episodes)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    for ax, role in ((axes[1], "tracker"), (axes[2], "target")):
        _stacked(ax, *meta_mass(run, role), role)
    where = os.path.join(*os.path.normpath(run.path).split(os.sep)[-2:])
    last = ar.rows(p)[-1]
    fig.suptitle(f"{where}: PSRO, {int(last['iteration'])} iterations; last NashConv "
                 f"{last['nash_conv']:.2f} [{last['nash_conv_lo']:.2f}, "
                 f"{last['nash_conv_hi']:.2f}]", fontsize=11)
    return fig


def summary_text(run):
    out = ["PSRO per iteration (meta value and NashConv with their intervals over episodes):"]
    for r in ar.rows(run.tables["psro"]):
        out.append(f"  iteration {int(r['iteration'])}: {int(r['trackers'])} x "
                   f"{int(r['targets'])}, meta value {r['meta_value']:.2f} "
                   f"[{r['meta_value_lo']:.2f}, {r['meta_value_hi']:.2f}], NashConv "
                   f"{r['nash_conv']:.2f} [{r['nash_conv_lo']:.2f}, {r['nash_conv_hi']:.2f}], "
                   f"{r['env_steps']:,.0f} env steps")
    return "\n".join(out)
