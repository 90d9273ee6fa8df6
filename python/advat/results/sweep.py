"""The experiment directory of `advat experiment` with seeds: its tables (trials.csv,
arms.csv, paired.csv, evaluation.csv, curves.csv, summary.csv) and every trial's
metrics.csv; learning curves with one band per arm across seeds, the per-arm statistics and
Table 1 with intervals; the evaluation as bars (Table 1, figure 4).

Every interval drawn is one advat wrote into a table (the bands: curves.csv); nothing here
resamples, so a plot shows the bits of the tables.
"""

import os
import re

from advat import results as ar

TABLES = {"trials": "trials.csv", "arms": "arms.csv", "paired": "paired.csv",
          "evaluation": "evaluation.csv", "curves": "curves.csv"}
SCHEMAS = {
    "trials.csv": (["trial", "arm", "run", "seed", "validations", "global_updates", "env_steps",
                    "wall_seconds", "best_val_ar", "best_val_el", "final_val_ar", "final_val_el",
                    "auc_val_ar"],
                   ["validations", "global_updates", "env_steps", "wall_seconds", "best_val_ar",
                    "best_val_el", "final_val_ar", "final_val_el", "auc_val_ar"]),
    "arms.csv": (["arm", "metric", "n", "mean", "ci_lo", "ci_hi", "level", "bootstrap_samples",
                  "bootstrap_seed"],
                 ["n", "mean", "ci_lo", "ci_hi", "level", "bootstrap_samples", "bootstrap_seed"]),
    "paired.csv": (["arm_a", "arm_b", "metric", "n", "mean_diff", "ci_lo", "ci_hi", "resolved",
                    "level", "bootstrap_samples", "bootstrap_seed"],
                   ["n", "mean_diff", "ci_lo", "ci_hi", "resolved", "level", "bootstrap_samples",
                    "bootstrap_seed"]),
    "evaluation.csv": (["map", "target", "arm", "metric", "n", "mean", "ci_lo", "ci_hi", "over",
                        "level", "bootstrap_samples", "bootstrap_seed"],
                       ["n", "mean", "ci_lo", "ci_hi", "level", "bootstrap_samples",
                        "bootstrap_seed"]),
    "curves.csv": (["arm", "global_updates", "env_steps", "n", "val_ar_mean", "ci_lo", "ci_hi",
                    "level", "bootstrap_samples", "bootstrap_seed"],
                   ["global_updates", "env_steps", "n", "val_ar_mean", "ci_lo", "ci_hi", "level",
                    "bootstrap_samples", "bootstrap_seed"]),
}
HEADLINE = ["auc_val_ar", "best_val_ar", "final_val_ar"]
_SETTING = re.compile(r"^(ar|el)\[(.*)/(.*)\]$")


def is_experiment(run_dir):
    return all(os.path.isfile(os.path.join(run_dir, f)) for f in ("trials.csv", "arms.csv"))


def load_tables(run_dir):
    """{name: table} of the experiment's own CSVs, and {trial: metrics table}."""
    tables = {}
    for name, fname in TABLES.items():
        path = os.path.join(run_dir, fname)
        if os.path.isfile(path):
            required, numeric = SCHEMAS[fname]
            tables[name] = ar.read_csv(path, required, numeric)
    curves = {}
    for trial in tables["trials"]["trial"]:
        path = os.path.join(run_dir, str(trial), "metrics.csv")
        if not os.path.isfile(path):
            raise ar.ResultsError(f"{path}: missing (trials.csv lists trial {trial})")
        curves[str(trial)] = ar.read_known(path)
    return tables, curves


def arms(run):
    """Arm names in trials.csv order."""
    out = []
    for a in run.tables["trials"]["arm"]:
        if str(a) not in out:
            out.append(str(a))
    return out


def arm_stat(run, arm, metric):
    """The arms.csv row of (arm, metric) as a dict, or None."""
    for r in ar.rows(run.tables["arms"]):
        if str(r["arm"]) == arm and r["metric"] == metric:
            return r
    return None


def settings(run):
    """(map, target) of every Table 1 setting, in trials.csv column order."""
    out = []
    for col in run.tables["trials"]:
        m = _SETTING.match(col)
        if m and m.group(1) == "ar":
            out.append((m.group(2), m.group(3)))
    return out


def bootstrap_options(run):
    a = run.tables["arms"]
    if not ar.n_rows(a):
        return 10000, 1, 0.95
    return int(a["bootstrap_samples"][0]), int(a["bootstrap_seed"][0]), float(a["level"][0])


def _trials(run, arm):
    """The arm's trial names in trials.csv order."""
    return [str(t) for t, a in zip(run.tables["trials"]["trial"], run.tables["trials"]["arm"])
            if str(a) == arm]


def trial_curves(run, arm):
    """(env steps, validation AR) of each of the arm's trials, from its metrics.csv."""
    return [(run.curves[t]["env_steps"], run.curves[t]["val_ar_mean"]) for t in _trials(run, arm)]


def arm_curve(run, arm):
    """The arm's validation AR over its seeds: (env steps, mean, lower, upper) at the global
    updates every trial of the arm has. With curves.csv, all four are its columns (lower and
    upper nan where it has no interval: one trial); an experiment from before curves.csv
    gets the mean over its trials' metrics.csv and lower = upper = None."""
    if "curves" in run.tables:
        rs = sorted((r for r in ar.rows(run.tables["curves"]) if str(r["arm"]) == arm),
                    key=lambda r: r["global_updates"])
        return ([r["env_steps"] for r in rs], [r["val_ar_mean"] for r in rs],
                [r["ci_lo"] for r in rs], [r["ci_hi"] for r in rs])
    per = [run.curves[t] for t in _trials(run, arm)]
    common = set(per[0]["global_updates"])
    for m in per[1:]:
        common &= set(m["global_updates"])
    updates = sorted(u for u in common if not ar.isnan(u))
    at = [{u: i for i, u in enumerate(m["global_updates"])} for m in per]

    def mean(column, u):
        return sum(m[column][a[u]] for m, a in zip(per, at)) / len(per)

    return ([mean("env_steps", u) for u in updates], [mean("val_ar_mean", u) for u in updates],
            None, None)


def curve_band_text(run):
    """What the learning-curve bands are, from curves.csv's columns, for titles."""
    c = run.tables.get("curves")
    if c is None:
        return "no bands (no curves.csv: an experiment from before it)"
    if not ar.n_rows(c):
        return "no bands (curves.csv has no rows)"
    return (f"band {100 * float(c['level'][0]):.0f}% percentile bootstrap interval over seeds "
            f"(curves.csv: B = {int(c['bootstrap_samples'][0])}, "
            f"seed {int(c['bootstrap_seed'][0])})")


def _errorbar(ax, xs, rows, color, label):
    pts = [(x, r) for x, r in zip(xs, rows) if r is not None and not ar.isnan(r["mean"])]
    if not pts:
        return
    px = [p[0] for p in pts]
    my = [p[1]["mean"] for p in pts]
    lo = [0 if ar.isnan(p[1]["ci_lo"]) else p[1]["mean"] - p[1]["ci_lo"] for p in pts]
    hi = [0 if ar.isnan(p[1]["ci_hi"]) else p[1]["ci_hi"] - p[1]["mean"] for p in pts]
    ax.errorbar(px, my, yerr=[lo, hi], fmt="o", color=color, capsize=4, label=label)


def plot_experiment(run):
    """Top: validation AR vs env steps, one line and band per arm across its seeds (thin
    lines: single trials). Bottom: per-arm AUC / best / final validation AR, each a mean
    with its bootstrap interval over seeds, and Table 1's AR per setting with evaluation.csv's
    interval (over seeds, or over an arm's one trial's episodes; arms.csv's in an experiment
    from before evaluation.csv)."""
    from matplotlib import colormaps

    names = arms(run)
    ar._require_rows(run.tables["trials"], os.path.join(run.path, "trials.csv"))
    colors = colormaps["tab10"]
    fig = ar._new_figure(12, 9)
    grid = fig.add_gridspec(2, 2, height_ratios=[1.3, 1])
    ax = fig.add_subplot(grid[0, :])
    for i, arm in enumerate(names):
        c = colors(i % 10)
        trials = trial_curves(run, arm)
        for tx, ty in trials:
            ax.plot(*ar._finite_xy(tx, ty), "-", color=c, alpha=0.5, linewidth=0.7)
        x, mean, lo, hi = arm_curve(run, arm)
        if lo is not None and any(not ar.isnan(v) for v in lo):
            ax.fill_between(x, lo, hi, color=c, alpha=0.2, linewidth=0)
        seeds = "1 seed" if len(trials) == 1 else f"{len(trials)} seeds"
        ax.plot(x, mean, "-o", color=c, markersize=3, label=f"{arm} ({seeds})")
    ax.set_xlabel("env steps")
    ax.set_ylabel("validation AR (greedy tracker)")
    ax.set_title(f"Validation AR per arm: mean over seeds, {curve_band_text(run)}; thin lines: "
                 "single trials", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)

    ax = fig.add_subplot(grid[1, 0])
    width = 0.8 / max(1, len(names))
    for i, arm in enumerate(names):
        xs = [k + (i - (len(names) - 1) / 2) * width for k in range(len(HEADLINE))]
        _errorbar(ax, xs, [arm_stat(run, arm, m) for m in HEADLINE], colors(i % 10), arm)
    ax.set_xticks(range(len(HEADLINE)))
    ax.set_xticklabels(["area under curve\n(mean val. AR)", "best val. AR", "final val. AR"])
    ax.set_ylabel("AR")
    ax.set_title("Validation curve statistics per arm")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(loc="best", fontsize=8)

    ax = fig.add_subplot(grid[1, 1])
    st = settings(run)
    for i, arm in enumerate(names):
        xs = [k + (i - (len(names) - 1) / 2) * width for k in range(len(st))]
        rows = [evaluation_row(run, arm, m, t, "ar") if "evaluation" in run.tables
                else arm_stat(run, arm, f"ar[{m}/{t}]") for m, t in st]
        _errorbar(ax, xs, rows, colors(i % 10), arm)
    ax.set_xticks(range(len(st)))
    # Map and target on two lines; the axis label says they are targets, so long target
    # names (AD-VAT) do not run into their neighbours.
    ax.set_xticklabels([f"{m}\n{t}" for m, t in st], fontsize=9)
    ax.set_xlabel("map / target")
    ax.set_ylabel("AR")
    ax.set_title("Table 1: evaluation AR of each arm's best trackers")
    ax.grid(alpha=0.3, axis="y")
    n = ar.n_rows(run.tables["trials"])
    fig.suptitle(f"Experiment {run.name}: {n} trial{'s' * (n != 1)}, {len(names)} "
                 f"arm{'s' * (len(names) != 1)}", fontsize=13)
    return fig


def evaluation_row(run, arm, m, t, metric):
    """The evaluation.csv row of `metric` ('ar' or 'el') of the arm's best trackers in
    setting (m, t) as a dict, or None."""
    for r in ar.rows(run.tables.get("evaluation", {})):
        if (str(r["arm"]), str(r["map"]), str(r["target"]), r["metric"]) == (arm, m, t, metric):
            return r
    return None


def plot_evaluation(run):
    """Table 1 / figure 4 as bars: AR (top) and EL (bottom) of each arm's best trackers in
    every evaluation setting, one bar per arm, with evaluation.csv's intervals (over seeds
    when the arm has several trials, else over its one trial's evaluation episodes)."""
    from matplotlib import colormaps

    if "evaluation" not in run.tables:
        raise ar.ResultsError(f"{run.path} has no evaluation.csv (written by advat experiment)")
    ar._require_rows(run.tables["evaluation"], os.path.join(run.path, "evaluation.csv"))
    names = arms(run)
    st = settings(run)
    colors = colormaps["tab10"]
    width = 0.8 / max(1, len(names))
    fig = ar._new_figure(max(8.0, 1.2 + 0.55 * len(st) * max(2, len(names))), 8.5)
    axes = fig.subplots(2, 1, sharex=True)
    kinds = set()
    for metric, ax, ylabel in (("ar", axes[0], "AR (summed tracker reward)"),
                               ("el", axes[1], "EL (steps)")):
        for i, arm in enumerate(names):
            xs, ms, lo, hi = [], [], [], []
            for k, (m, t) in enumerate(st):
                r = evaluation_row(run, arm, m, t, metric)
                if r is None or ar.isnan(r["mean"]):
                    continue
                mean, a, b = r["mean"], r["ci_lo"], r["ci_hi"]
                kinds.add(r["over"])
                xs.append(k + (i - (len(names) - 1) / 2) * width)
                ms.append(mean)
                lo.append(0 if ar.isnan(a) else mean - a)
                hi.append(0 if ar.isnan(b) else b - mean)
            ax.bar(xs, ms, width * 0.9, yerr=[lo, hi], capsize=3, color=colors(i % 10),
                   edgecolor="black", linewidth=0.5, error_kw={"linewidth": 1},
                   label=arm)
            if len(st) * len(names) <= 24:
                for x, mean, down, up in zip(xs, ms, lo, hi):
                    above = mean >= 0  # the value beyond the interval's far end
                    ax.annotate(f"{mean:.0f}", (x, mean + up if above else mean - down),
                                textcoords="offset points", xytext=(0, 2 if above else -2),
                                ha="center", va="bottom" if above else "top", fontsize=7)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3, axis="y")
        ax.axhline(0, color="black", linewidth=0.6)
    axes[1].set_xticks(range(len(st)))
    axes[1].set_xticklabels([f"{m}\n{t}" for m, t in st], fontsize=9)
    axes[1].set_xlabel("map / target")
    axes[0].legend(title="tracker trained by", loc="upper left", bbox_to_anchor=(1.01, 1),
                   fontsize=8)
    e = run.tables["evaluation"]
    over = " and ".join(k if k == "seeds" else "an arm's one trial's episodes"
                        for k in ("seeds", "episodes") if k in kinds)
    fig.suptitle(f"Experiment {run.name}: evaluation of each arm's best trackers, mean and\n"
                 f"{100 * float(e['level'][0]):.0f}% percentile bootstrap interval over {over} "
                 f"(B = {int(e['bootstrap_samples'][0])}, seed {int(e['bootstrap_seed'][0])})",
                 fontsize=11)
    return fig


def _iv(r, digits=1):
    if r is None or ar.isnan(r["mean"]):
        return "-"
    if ar.isnan(r["ci_lo"]):
        return f"{r['mean']:.{digits}f} (n={r['n']})"
    return f"{r['mean']:.{digits}f} [{r['ci_lo']:.{digits}f}, {r['ci_hi']:.{digits}f}]"


def summary_text(run):
    """Per-arm statistics, Table 1 with intervals and the paired differences, as text."""
    samples, seed, level = bootstrap_options(run)
    names = arms(run)
    out = [f"mean [{100 * level:.0f}% percentile bootstrap interval over seeds, B = {samples}, "
           f"seed {seed}]", f"{'arm':<24}" + "".join(f"{m:>24}" for m in HEADLINE)]
    for arm in names:
        out.append(f"{arm:<24}" + "".join(f"{_iv(arm_stat(run, arm, m)):>24}" for m in HEADLINE))
    out.append("")
    out.append(f"{'Table 1 AR':<24}" + "".join(f"{a:>24}" for a in names))
    for m, t in settings(run):
        out.append(f"{m + ' / ' + t:<24}" +
                   "".join(f"{_iv(arm_stat(run, a, f'ar[{m}/{t}]'), 0):>24}" for a in names))
    if "paired" in run.tables:
        headline = HEADLINE + [f"ar[{m}/{t}]" for m, t in settings(run)]
        res, unres = [], []
        for r in ar.rows(run.tables["paired"]):
            if r["metric"] not in headline:
                continue
            line = (f"  {r['arm_a']} - {r['arm_b']}  {r['metric']}: {r['mean_diff']:+.1f} "
                    + ("" if ar.isnan(r["ci_lo"]) else f"[{r['ci_lo']:+.1f}, {r['ci_hi']:+.1f}]")
                    + f", {r['n']} seeds")
            (res if r["resolved"] == 1 else unres).append(line)
        out += ["", "paired differences, resolved (interval excludes 0):"] + (res or ["  none"])
        out += ["not resolved:"] + (unres or ["  none"])
    return "\n".join(out)

