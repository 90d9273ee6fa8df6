"""advat.results: reads the CSV files of advat's run directories (train, eval, trace,
experiment, population, psro) and draws their plots; advat.results.export writes a plot and a
notebook per directory (`advat export RUN_DIR`). Pure Python: it needs matplotlib, not the
compiled advat extension, so plots work wherever the CSV files are.

Plain Python structures only (the csv module, no pandas): a table is a dict of column name
-> list, numbers converted, '' and 'nan' read as float('nan'). Plots are matplotlib Figures
drawn with the Agg canvas, so importing this module never changes the global backend (a
notebook keeps its inline backend). matplotlib is imported on first plot, so reading and
error reporting stay fast.
"""

import csv
import math
import os
import sys


TRACKER_COLOR = "#1e5adc"  # the colours of `advat render`: tracker blue, target red
TARGET_COLOR = "#e63c1e"
DPI = 100


class ResultsError(Exception):
    """A problem with the user's run directory or its files; the message is one line."""


def print_written(prog, write):
    """The end of a command-line tool: runs write(), prints the paths it returns one per line
    and gives exit status 0; a ResultsError (the user's: a missing directory, not a run
    directory, a malformed CSV) becomes one line on stderr and exit status 2, as the program's
    user errors; a missing plotting library, one line and exit status 1."""
    try:
        for path in write():
            print(path)
    except ResultsError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:  # matplotlib or nbformat: what to install, not a traceback
        if (e.name or "").split(".")[0] not in ("matplotlib", "nbformat", "numpy"):
            raise
        print(f"{prog}: error: the plots need matplotlib and nbformat (Debian: "
              f"python3-matplotlib python3-nbformat; bash .ci/install-deps): {e}",
              file=sys.stderr)
        return 1
    return 0


# Columns each file must have, and which of them are numbers. Extra columns are accepted
# (converted to numbers when every value is one), so older readers survive new columns.
_EVAL_KEYS = ["scenario", "world", "map_kind", "tracker", "target"]
SCHEMAS = {
    "metrics.csv": (
        ["global_updates", "env_steps", "wall_seconds", "train_tracker_return",
         "train_target_return", "train_episodes", "val_ar_mean", "val_ar_std", "val_el_mean",
         "val_el_std", "val_success_rate", "target_trp_loss", "best"],
        None,  # every column is a number
    ),
    "eval.csv": (
        _EVAL_KEYS + ["seed", "episode", "ar", "el", "terminated", "truncated", "success"],
        ["seed", "episode", "ar", "el", "terminated", "truncated", "success"],
    ),
    "summary.csv": (
        _EVAL_KEYS + ["episodes", "ar_mean", "ar_std", "el_mean", "el_std", "success_rate"],
        ["episodes", "ar_mean", "ar_std", "el_mean", "el_std", "success_rate"],
    ),
    "steps.csv": (
        ["t", "tracker_x", "tracker_y", "target_x", "target_y", "tracker_action",
         "target_action", "rho", "theta", "in_view", "r_tracker", "r_target", "lost_steps",
         "terminated", "truncated"],
        None,
    ),
}

# Plot name (png / ipynb file stem) for each kind of directory.
PLOT_NAMES = {"train": "learning_curve", "eval": "summary", "trace": "trace",
              "experiment": "learning_curves", "population": "population", "psro": "psro"}


# ---------------------------------------------------------------------------------------
# Reading


def parse_number(text):
    """float of a CSV field ('' and 'nan' -> nan); int when it is an integer literal."""
    s = text.strip()
    if s == "" or s.lower() == "nan":
        return float("nan")
    try:
        return int(s)
    except ValueError:
        return float(s)  # raises ValueError for non-numbers


def _is_number(text):
    try:
        parse_number(text)
        return True
    except ValueError:
        return False


def read_csv(path, required=None, numeric=None):
    """Reads a CSV file into {column: list}.

    required: columns that must be in the header. numeric: columns that must hold numbers
    (None: all required columns). Other columns become numbers when every value is one.
    Raises ResultsError "path line N: ..." for a malformed file.
    """
    try:
        f = open(path, newline="", encoding="utf-8")
    except OSError as e:
        raise ResultsError(f"cannot read {path}: {e.strerror}") from None
    with f:
        reader = csv.reader(f)
        try:
            header = next(reader, None)
            if header is None or header == [] or all(h.strip() == "" for h in header):
                raise ResultsError(f"{path} line 1: empty file, expected a header line"
                                   + (f" with columns {', '.join(required)}" if required else ""))
            header = [h.strip() for h in header]
            dup = sorted({h for h in header if header.count(h) > 1})
            if dup:
                raise ResultsError(f"{path} line 1: duplicate column(s) {', '.join(dup)}")
            missing = [c for c in (required or []) if c not in header]
            if missing:
                raise ResultsError(f"{path} line 1: missing column(s) {', '.join(missing)}; "
                                   f"expected {', '.join(required)}")
            rows, lines = [], []
            for row in reader:
                if row == []:
                    continue  # a blank line (e.g. a trailing newline pair)
                if len(row) != len(header):
                    raise ResultsError(f"{path} line {reader.line_num}: expected {len(header)} "
                                       f"fields, got {len(row)}")
                rows.append(row)
                lines.append(reader.line_num)
        except csv.Error as e:
            raise ResultsError(f"{path} line {reader.line_num}: {e}") from None
        except UnicodeDecodeError:
            raise ResultsError(f"{path}: not UTF-8 text") from None

    must_be_numbers = set(required or []) if numeric is None else set(numeric)
    table = {}
    for j, name in enumerate(header):
        values = [r[j] for r in rows]
        if name in must_be_numbers:
            conv = []
            for v, line in zip(values, lines):
                try:
                    conv.append(parse_number(v))
                except ValueError:
                    raise ResultsError(f"{path} line {line}: column '{name}' holds '{v}', "
                                       "expected a number") from None
            table[name] = conv
        elif values and all(_is_number(v) for v in values):
            table[name] = [parse_number(v) for v in values]
        else:
            table[name] = values
    return table



def read_tables(run_dir, tables, schemas):
    """{name: read_csv(run_dir/file)} for every name: file of `tables`, each file checked
    against its (required, numeric) columns in `schemas`."""
    out = {}
    for name, fname in tables.items():
        required, numeric = schemas[fname]
        out[name] = read_csv(os.path.join(run_dir, fname), required, numeric)
    return out

def read_known(path):
    """Reads one of advat's result files, checking it against its schema (by file name)."""
    required, numeric = SCHEMAS[os.path.basename(path)]
    return read_csv(path, required, numeric)


def n_rows(table):
    return len(next(iter(table.values()))) if table else 0


def rows(table):
    """The table as a list of {column: value} dicts."""
    names = list(table)
    return [dict(zip(names, vals)) for vals in zip(*(table[n] for n in names))]


def isnan(v):
    return isinstance(v, float) and math.isnan(v)


def yaml_value(text, dotted):
    """The scalar at `dotted` (e.g. 'reward.rho_max') in block-style YAML as advat writes it,
    as a number when it is one, else a string; None when absent. Not a YAML parser: lists and
    flow style are skipped, which is all advat's resolved files need here."""
    stack = []  # (indent, key) of the open mappings
    for line in text.splitlines():
        body = line.lstrip()
        if not body or body.startswith("#") or body.startswith("-"):
            continue
        indent = len(line) - len(body)
        key, sep, value = body.partition(":")
        if not sep:
            continue
        while stack and stack[-1][0] >= indent:
            stack.pop()
        value = value.strip()
        path = ".".join([k for _, k in stack] + [key.strip()])
        if value == "":
            stack.append((indent, key.strip()))
        elif path == dotted:
            value = value.strip("\"'")
            return parse_number(value) if _is_number(value) and value != "" else value
    return None


# ---------------------------------------------------------------------------------------
# Run directories


def detect_kind(run_dir):
    """'experiment', 'train', 'eval' or 'trace' from the files present; ResultsError
    otherwise."""
    if not os.path.exists(run_dir):
        raise ResultsError(f"run directory {run_dir} does not exist")
    if not os.path.isdir(run_dir):
        raise ResultsError(f"{run_dir} is not a directory")
    has = lambda name: os.path.isfile(os.path.join(run_dir, name))
    if has("nash_over_time.csv") and has("payoff.csv"):
        return "population"
    if has("psro.csv") and has("meta_strategies.csv"):
        return "psro"
    if has("trials.csv") and has("arms.csv"):
        return "experiment"
    if has("metrics.csv"):
        return "train"
    if has("steps.csv"):
        return "trace"
    if has("summary.csv") or has("eval.csv"):
        return "eval"
    found = sorted(os.listdir(run_dir))
    raise ResultsError(
        f"{run_dir} is not an advat run directory: expected metrics.csv (advat train), "
        f"summary.csv or eval.csv (advat eval), or steps.csv (advat trace); found "
        + (", ".join(found[:8]) + (", ..." if len(found) > 8 else "") if found else "nothing"))


class Run:
    """One run directory: its kind, its tables and the YAML files that describe it.

    tables: 'metrics' (train), 'eval' and 'summary' (eval; train runs: their test results),
    'steps' (trace). configs: {file name: text} of command.yaml and resolved*.yaml.
    """

    def __init__(self, path, kind, tables, configs, curves=None):
        self.path, self.kind, self.tables, self.configs = path, kind, tables, configs
        self.curves = curves or {}  # experiment: {trial: its metrics table}

    @property
    def name(self):
        """The directory's name; a train run's test/ folder is named 'run/test'."""
        path = os.path.normpath(self.path)
        parent = os.path.dirname(path)
        if os.path.isfile(os.path.join(parent, "metrics.csv")):
            return os.path.basename(parent) + "/" + os.path.basename(path)
        return os.path.basename(path)

    def config_value(self, dotted):
        """A value from the resolved config; train runs nest the scenario under 'scenario'."""
        for fname, text in self.configs.items():
            if fname.startswith("resolved"):
                for key in (dotted, "scenario." + dotted):
                    v = yaml_value(text, key)
                    if v is not None:
                        return v
        return None

    def describe(self):
        parts = [f"{self.kind} run {self.path}"]
        for name, t in self.tables.items():
            parts.append(f"{name}: {n_rows(t)} rows")
        return "; ".join(parts)


def _summary_from_eval(ev):
    """summary.csv's rows recomputed from eval.csv (for a run that stopped before writing
    summary.csv): mean and population std per setting, as advat computes them."""
    groups = {}
    for r in rows(ev):
        groups.setdefault(tuple(r[k] for k in _EVAL_KEYS), []).append(r)
    out = {c: [] for c in SCHEMAS["summary.csv"][0]}
    for key, rs in groups.items():
        for k, v in zip(_EVAL_KEYS, key):
            out[k].append(v)
        out["episodes"].append(len(rs))
        for col, m, s in (("ar", "ar_mean", "ar_std"), ("el", "el_mean", "el_std")):
            mean, std = mean_std([r[col] for r in rs])
            out[m].append(mean)
            out[s].append(std)
        out["success_rate"].append(mean_std([r["success"] for r in rs])[0])
    return out


def mean_std(xs):
    xs = [x for x in xs if not isnan(x)]
    if not xs:
        return float("nan"), float("nan")
    m = sum(xs) / len(xs)
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / len(xs))


def _load_eval_tables(d, tables, prefix=""):
    if os.path.isfile(os.path.join(d, "eval.csv")):
        tables[prefix + "eval"] = read_known(os.path.join(d, "eval.csv"))
    if os.path.isfile(os.path.join(d, "summary.csv")):
        tables[prefix + "summary"] = read_known(os.path.join(d, "summary.csv"))
    elif prefix + "eval" in tables:
        tables[prefix + "summary"] = _summary_from_eval(tables[prefix + "eval"])


def load_run(run_dir):
    """Reads a train, eval or trace directory into a Run."""
    kind = detect_kind(run_dir)
    tables, curves = {}, {}
    if kind == "population":
        from . import population

        tables = population.load_tables(run_dir)
    elif kind == "psro":
        from . import psro

        tables = psro.load_tables(run_dir)
    elif kind == "experiment":
        from . import sweep

        tables, curves = sweep.load_tables(run_dir)
        _load_eval_tables(run_dir, tables)
    elif kind == "train":
        tables["metrics"] = read_known(os.path.join(run_dir, "metrics.csv"))
        test_dir = os.path.join(run_dir, "test")
        if os.path.isdir(test_dir):
            _load_eval_tables(test_dir, tables, prefix="test_")
    elif kind == "eval":
        _load_eval_tables(run_dir, tables)
    else:
        tables["steps"] = read_known(os.path.join(run_dir, "steps.csv"))
    configs = {}
    for fname in sorted(os.listdir(run_dir)):
        if fname == "command.yaml" or (fname.startswith("resolved") and fname.endswith(".yaml")):
            with open(os.path.join(run_dir, fname), encoding="utf-8", errors="replace") as f:
                configs[fname] = f.read()
    # command.yaml first: it says how the run was started.
    configs = dict(sorted(configs.items(), key=lambda kv: kv[0] != "command.yaml"))
    return Run(os.path.abspath(run_dir), kind, tables, configs, curves)


# ---------------------------------------------------------------------------------------
# Plots


def _new_figure(w, h):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _require_rows(table, what):
    if n_rows(table) == 0:
        raise ResultsError(f"{what} has no data rows yet")


def _finite_xy(xs, ys):
    pts = [(x, y) for x, y in zip(xs, ys) if not isnan(x) and not isnan(y)]
    return [p[0] for p in pts], [p[1] for p in pts]


def _band(ax, x, mean, std, color, label):
    pts = [(a, m, s) for a, m, s in zip(x, mean, std) if not (isnan(a) or isnan(m))]
    if not pts:
        return False
    xs = [p[0] for p in pts]
    ms = [p[1] for p in pts]
    ss = [0.0 if isnan(p[2]) else p[2] for p in pts]
    ax.fill_between(xs, [m - s for m, s in zip(ms, ss)], [m + s for m, s in zip(ms, ss)],
                    color=color, alpha=0.2, linewidth=0, label=f"{label} ± std")
    ax.plot(xs, ms, "-o", color=color, markersize=3, label=f"{label} mean")
    return True


def plot_learning_curve(run):
    """Validation AR (mean ± std), EL and success rate, train returns of both agents and,
    when the target learns, its TRP loss, all vs env steps; the best validation marked."""
    m = run.tables["metrics"]
    _require_rows(m, os.path.join(run.path, "metrics.csv"))
    x = m["env_steps"]
    has_trp = any(not isnan(v) for v in m["target_trp_loss"])
    # Runs from before advat recorded them have no entropy / value-loss columns.
    has_diag = any(not isnan(v) for v in m.get("tracker_entropy", []))
    n = 3 + has_trp + has_diag
    fig = _new_figure(10, 2.9 * n + 0.6)
    axes = fig.subplots(n, 1, sharex=True)

    ax = axes[0]
    drew = _band(ax, x, m["val_ar_mean"], m["val_ar_std"], TRACKER_COLOR, "validation AR")
    best = [i for i, b in enumerate(m["best"]) if b == 1 and not isnan(m["val_ar_mean"][i])]
    if best:
        if len(best) > 1:
            ax.plot([x[i] for i in best[:-1]], [m["val_ar_mean"][i] for i in best[:-1]], "^",
                    color="#2a9d3f", markersize=7, linestyle="none", label="earlier best")
        i = best[-1]
        ax.plot([x[i]], [m["val_ar_mean"][i]], "*", color="#f2b705", markersize=18,
                markeredgecolor="black", linestyle="none",
                label=f"best (tested): AR {m['val_ar_mean'][i]:.1f} at {x[i]:,} steps")
        for a in axes:
            a.axvline(x[i], color="#f2b705", linestyle=":", linewidth=1.5)
    if not drew:
        ax.text(0.5, 0.5, "no validation yet", transform=ax.transAxes, ha="center")
    ax.set_ylabel("AR (summed tracker reward)")
    ax.set_title("Validation: accumulated reward (AR)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)

    ax = axes[1]
    _band(ax, x, m["val_el_mean"], m["val_el_std"], "#6a3d9a", "validation EL")
    max_steps = run.config_value("validation.scenario.episode.max_steps")
    if max_steps is None:
        max_steps = run.config_value("episode.max_steps")
    if isinstance(max_steps, (int, float)):
        ax.axhline(max_steps, color="gray", linestyle="--", linewidth=1,
                   label=f"max length {max_steps:g}")
    ax.set_ylabel("EL (steps)")
    ax.set_title("Validation: episode length (EL) and success rate")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    sx, sy = _finite_xy(x, m["val_success_rate"])
    ax2.plot(sx, sy, "s--", color="#2a9d3f", markersize=4, label="success rate")
    ax2.set_ylim(-0.05, 1.05)
    ax2.set_ylabel("success rate (episodes reaching max length)")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="best", fontsize=8)

    ax = axes[2]
    for col, color, who in (("train_tracker_return", TRACKER_COLOR, "tracker"),
                            ("train_target_return", TARGET_COLOR, "target")):
        px, py = _finite_xy(x, m[col])
        ax.plot(px, py, "-o", color=color, markersize=3, label=f"{who}")
    ax.axhline(0, color="gray", linewidth=0.8)
    ax.set_ylabel("return per episode")
    ax.set_title("Training episodes: mean return of each agent since the previous row")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)

    if has_trp:
        ax = axes[3]
        px, py = _finite_xy(x, m["target_trp_loss"])
        ax.plot(px, py, "-o", color=TARGET_COLOR, markersize=3, label="TRP loss")
        ax.set_ylabel("TRP loss (L1)")
        ax.set_title("Target's tracker-reward predictor (TRP) loss")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)

    if has_diag:
        # A policy collapsing early (entropy near 0) and one still near uniform (entropy
        # near ln(actions)) both show a flat greedy validation; this tells them apart.
        ax = axes[-1]
        vax = ax.twinx()
        for who, color in (("tracker", TRACKER_COLOR), ("target", TARGET_COLOR)):
            px, py = _finite_xy(x, m.get(f"{who}_entropy", []))
            if px:
                ax.plot(px, py, "-o", color=color, markersize=3, label=f"{who} entropy")
            px, py = _finite_xy(x, m.get(f"{who}_value_loss", []))
            if px:
                vax.plot(px, py, "--", color=color, linewidth=1, label=f"{who} value loss")
        ax.set_ylabel("policy entropy (nats per step)")
        vax.set_ylabel("value loss per step (dashed)")
        ax.set_title("Learners: policy entropy and critic loss since the previous row")
        ax.grid(alpha=0.3)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = vax.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, loc="best", fontsize=8)

    axes[-1].set_xlabel("env steps")
    last = n_rows(m) - 1
    fig.suptitle(f"Learning curve: {run.name}  ({m['global_updates'][last]:,} global updates, "
                 f"{m['env_steps'][last]:,} env steps, {_duration(m['wall_seconds'][last])})",
                 fontsize=13)
    return fig


def _duration(seconds):
    if isnan(seconds) or seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.1f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"


def _setting_label(r):
    return f"{r['scenario']}\n{r['map_kind']} map\n{r['target']} target"


def _fmt_stat(mean, std, sep="±"):
    """'mean±std' with one decimal for small magnitudes, none for large; never '-0'."""
    if isnan(mean):
        return "-"
    digits = 0 if max(abs(mean), 0 if isnan(std) else std) >= 20 else 1
    m = round(mean, digits) + 0.0  # + 0.0 turns -0.0 into 0.0
    return f"{m:.{digits}f}" + ("" if isnan(std) else f"{sep}{std:.{digits}f}")


def plot_summary(run, which="summary"):
    """Bar chart of AR and EL (mean, std error bars) per setting, one bar per tracker, as in
    the paper's Table 1; an 'average' group pools every episode of each tracker (needs
    eval.csv). which: 'summary' (eval runs) or 'test_summary' (a train run's test)."""
    if which not in run.tables:
        raise ResultsError(f"{run.path} has no {which.replace('_', '/')}.csv")
    table = run.tables[which]
    _require_rows(table, os.path.join(run.path, which.replace("_", "/") + ".csv"))
    summary = rows(table)
    settings, trackers = [], []
    for r in summary:
        key = (r["scenario"], r["map_kind"], r["target"])
        if key not in settings:
            settings.append(key)
        if r["tracker"] not in trackers:
            trackers.append(r["tracker"])
    cell = {((r["scenario"], r["map_kind"], r["target"]), r["tracker"]): r for r in summary}
    labels = [_setting_label(dict(zip(("scenario", "map_kind", "target"), k))) for k in settings]

    ev_name = which.replace("summary", "eval")
    if len(settings) > 1 and ev_name in run.tables and n_rows(run.tables[ev_name]):
        pooled = rows(run.tables[ev_name])
        for tr in trackers:
            eps = [r for r in pooled if r["tracker"] == tr]
            if eps:
                ar_m, ar_s = mean_std([r["ar"] for r in eps])
                el_m, el_s = mean_std([r["el"] for r in eps])
                cell[("average", tr)] = {"ar_mean": ar_m, "ar_std": ar_s, "el_mean": el_m,
                                         "el_std": el_s, "episodes": len(eps),
                                         "success_rate": mean_std([r["success"] for r in eps])[0]}
        settings.append("average")
        labels.append("average\n(all episodes)")

    palette = [TRACKER_COLOR, "#2a9d3f", "#f28e2b", "#6a3d9a", "#8c564b", "#17becf", "#7f7f7f"]
    n_bars = len(settings) * len(trackers)
    width = 0.8 / len(trackers)
    fig = _new_figure(max(7.0, 2.0 + 1.8 * len(settings) * max(1.0, 0.6 * len(trackers))), 8.5)
    axes = fig.subplots(2, 1, sharex=True)
    annotate = n_bars <= 16
    for metric, ax, ylabel in (("ar", axes[0], "AR (summed tracker reward)"),
                               ("el", axes[1], "EL (steps)")):
        lo, hi = 0.0, 0.0
        for j, tr in enumerate(trackers):
            xs, ms, ss, texts = [], [], [], []
            for i, s in enumerate(settings):
                r = cell.get((s, tr))
                if r is None:
                    continue
                mean, std = r[metric + "_mean"], r[metric + "_std"]
                std = 0.0 if isnan(std) else std
                xs.append(i + (j - (len(trackers) - 1) / 2) * width)
                ms.append(mean)
                ss.append(std)
                t = _fmt_stat(mean, std)
                if metric == "el" and not isnan(r["success_rate"]):
                    t += f"\n{100 * r['success_rate']:.0f}% success"
                texts.append(t)
            bars = ax.bar(xs, ms, width * 0.9, yerr=ss, capsize=4,
                          color=palette[j % len(palette)], edgecolor="black", linewidth=0.5,
                          error_kw={"linewidth": 1}, label=f"tracker: {tr}")
            if settings[-1] == "average" and cell.get(("average", tr)) is not None:
                bars[-1].set_hatch("//")  # the pooled group is not a setting of its own
            for x0, mean, std, t in zip(xs, ms, ss, texts):
                if isnan(mean):
                    continue
                lo, hi = min(lo, mean - std), max(hi, mean + std)
                if annotate:
                    up = mean >= 0
                    ax.annotate(t, (x0, mean + std if up else mean - std),
                                xytext=(0, 3 if up else -3), textcoords="offset points",
                                ha="center", va="bottom" if up else "top", fontsize=8)
        span = (hi - lo) or 1.0
        ax.set_ylim(lo - (0.18 * span if lo < 0 else 0), hi + 0.18 * span)
        ax.axhline(0, color="black", linewidth=0.8)
        ax.set_ylabel(ylabel)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    max_steps = run.config_value("episode.max_steps")
    if isinstance(max_steps, (int, float)) and max_steps <= axes[1].get_ylim()[1]:
        axes[1].axhline(max_steps, color="gray", linestyle="--", linewidth=1)
        axes[1].annotate(f"max length {max_steps:g}", (1.0, max_steps), xycoords=("axes fraction",
                         "data"), xytext=(4, 0), textcoords="offset points", va="center",
                         fontsize=8, color="gray")
    axes[0].set_title("Accumulated reward (AR), mean ± std")
    axes[1].set_title("Episode length (EL), mean ± std\n(success: % of episodes reaching the max "
                      "length)", fontsize=11)
    axes[1].set_xticks(range(len(settings)))
    axes[1].set_xticklabels(labels, fontsize=9)
    eps = sorted({int(r["episodes"]) for r in summary if not isnan(r["episodes"])})
    ep_text = "/".join(str(e) for e in eps) if eps else "?"
    in_train = which.startswith("test") or run.name.endswith("/test")
    what = "test of the best tracker" if in_train else "evaluation"
    fig.suptitle(f"{run.name}: {what}, {ep_text} episodes per setting", fontsize=13)
    return fig


def _map_extent(run):
    """The grid map's [lo, hi] coordinate range (border included) when the run says."""
    if run.config_value("world.name") != "gridworld":
        return None
    size = run.config_value("world.size")
    if not isinstance(size, int):
        return None
    side = size + 2 if run.config_value("world.map") != "maze" else (size // 2) * 2 + 1
    return -0.5, side - 0.5


def _trace_view(s, lo, hi):
    """Plot limits: the whole map, or a square around the trajectories when they cover less
    than 40% of it (a short episode is otherwise a dot)."""
    xs = [v for v in s["tracker_x"] + s["target_x"] if not isnan(v)]
    ys = [v for v in s["tracker_y"] + s["target_y"] if not isnan(v)]
    span = max(max(xs) - min(xs), max(ys) - min(ys)) if xs and ys else hi - lo
    if span >= 0.4 * (hi - lo):
        return lo - 1, hi + 1, lo - 1, hi + 1
    half = span / 2 + max(3.0, 0.15 * span)
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    return cx - half, cx + half, cy - half, cy + half


def position_unit(run):
    name = run.config_value("world.name")
    return {"gridworld": "cells", "odeworld": "m"}.get(name, "world units")


def plot_trace(run):
    """Both trajectories on the x-y plane (y down: row 0 at the top, as in the grid picture),
    and rho and both rewards over time."""
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.ticker import MaxNLocator

    s = run.tables["steps"]
    _require_rows(s, os.path.join(run.path, "steps.csv"))
    unit = position_unit(run)
    fig = _new_figure(14, 6.8)
    gs = fig.add_gridspec(2, 2, width_ratios=[1, 1.25])
    ax = fig.add_subplot(gs[:, 0])
    extent = _map_extent(run)
    if extent:
        lo, hi = extent
        ax.add_patch(Rectangle((lo, lo), hi - lo, hi - lo, fill=False, edgecolor="gray",
                               linewidth=1.5, label="map edge (outside of the wall border)"))
        view = _trace_view(s, lo, hi)
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
    # Target first and wider so the tracker's path, often right beside it, stays visible.
    for role, color, lw in (("target", TARGET_COLOR, 3.5), ("tracker", TRACKER_COLOR, 1.5)):
        xs, ys = _finite_xy(s[role + "_x"], s[role + "_y"])
        if not xs:
            continue
        ax.plot(xs, ys, "-", color=color, linewidth=lw, alpha=0.75, label=role)
        ax.plot(xs[0], ys[0], "o", color=color, markersize=10, markeredgecolor="black")
        ax.plot(xs[-1], ys[-1], "X", color=color, markersize=11, markeredgecolor="black")
    ax.plot([], [], "o", color="white", markeredgecolor="black", label="first step")
    ax.plot([], [], "X", color="white", markeredgecolor="black", label="last step")
    ax.set_aspect("equal", adjustable="datalim" if not extent else "box")
    ax.invert_yaxis()
    if unit == "cells":
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.xaxis.tick_top()
    ax.xaxis.set_label_position("top")
    ax.set_xlabel(f"x ({unit})")
    ax.set_ylabel(f"y ({unit}; row 0 at the top)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.02), ncol=3, fontsize=8)

    t = s["t"]
    ax_rho = fig.add_subplot(gs[0, 1])
    px, py = _finite_xy(t, s["rho"])
    ax_rho.plot(px, py, color="black", linewidth=1.2, label="rho (distance)")
    out = [ti for ti, v in zip(t, s["in_view"]) if v == 0]
    for ti in out:
        ax_rho.axvspan(ti - 0.5, ti + 0.5, color=TARGET_COLOR, alpha=0.15, linewidth=0)
    rho_max = run.config_value("reward.rho_max")
    if isinstance(rho_max, (int, float)):
        ax_rho.axhline(rho_max, color="gray", linestyle="--", linewidth=1,
                       label=f"rho_max {rho_max:g}")
    handles, _ = ax_rho.get_legend_handles_labels()
    if out:  # one legend entry for all the spans
        handles.append(Patch(color=TARGET_COLOR, alpha=0.15, label="target not in view"))
    ax_rho.set_ylim(bottom=0)
    ax_rho.set_ylabel(f"rho ({unit})")
    ax_rho.set_title("Distance from the tracker to the target")
    ax_rho.grid(alpha=0.3)
    ax_rho.legend(handles=handles, loc="best", fontsize=8)

    ax_r = fig.add_subplot(gs[1, 1], sharex=ax_rho)
    for col, color, who in (("r_tracker", TRACKER_COLOR, "tracker"),
                            ("r_target", TARGET_COLOR, "target")):
        px, py = _finite_xy(t, s[col])
        ax_r.plot(px, py, color=color, linewidth=1.2, label=f"{who} (sum {sum(py):.1f})")
    ax_r.axhline(0, color="gray", linewidth=0.8)
    ax_r.set_xlabel("t (steps)")
    ax_r.set_ylabel("reward per step")
    ax_r.set_title("Rewards")
    ax_r.grid(alpha=0.3)
    ax_r.legend(loc="best", fontsize=8)

    info = trace_info(run)
    fig.suptitle(f"Trace: {run.name}  ({info['steps']} steps, AR {info['ar']:.1f}, "
                 f"{info['ending']})", fontsize=13)
    return fig


def rerun_command(run, relative_to=None):
    """The advat command line that reproduces an eval run from its resolved files, or None
    when the directory does not record enough (seed and episode count must be uniform).
    With relative_to, the files' paths are relative to that directory."""
    if run.kind != "eval" or "eval" not in run.tables:
        return None
    files = [f for f in run.configs if f.startswith("resolved")]
    seeds = set(run.tables["eval"]["seed"])
    episodes = set(run.tables["summary"]["episodes"])
    if not files or len(seeds) != 1 or len(episodes) != 1:
        return None
    paths = [os.path.join(run.path, f) for f in files]
    if relative_to is not None:
        paths = [os.path.relpath(p, relative_to) for p in paths]
    paths = " ".join(paths)
    return f"advat eval {paths} --episodes {episodes.pop()} --seed {seeds.pop()} --out OUT_DIR"


def trace_info(run):
    s = run.tables["steps"]
    n = n_rows(s)
    ending = "unfinished"
    if n and s["terminated"][-1] == 1:
        ending = "terminated (target lost)"
    elif n and s["truncated"][-1] == 1:
        ending = "truncated (max length)"
    seen = [v for v in s["in_view"] if not isnan(v)]
    rho = [v for v in s["rho"] if not isnan(v)]
    return {"steps": n, "ar": sum(v for v in s["r_tracker"] if not isnan(v)),
            "target_return": sum(v for v in s["r_target"] if not isnan(v)), "ending": ending,
            "in_view": sum(seen) / len(seen) if seen else float("nan"),
            "rho_mean": sum(rho) / len(rho) if rho else float("nan")}


def plot(run):
    """The main plot of the run's kind."""
    if run.kind == "experiment":
        from . import sweep

        return sweep.plot_experiment(run)
    if run.kind == "population":
        from . import population

        return population.plot_population(run)
    if run.kind == "psro":
        from . import psro

        return psro.plot_psro(run)
    return {"train": plot_learning_curve, "eval": plot_summary, "trace": plot_trace}[run.kind](run)


def save(fig, path):
    """Writes the figure as PNG at 100 dpi; ResultsError when the file cannot be written."""
    try:
        fig.savefig(path, dpi=DPI)
    except OSError as e:
        raise ResultsError(f"cannot write {path}: {e.strerror or e}") from None
    return path


def show(fig):
    """Displays the figure inside IPython/Jupyter; outside it, says what was drawn."""
    try:
        from IPython.display import Image, display
        import io
    except ImportError:
        print(f"(figure drawn: {fig._suptitle.get_text() if fig._suptitle else 'untitled'}; "
              "use advat.results.save(fig, path) to write it)")
        return
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI)
    display(Image(buf.getvalue()))


# ---------------------------------------------------------------------------------------
# Text tables


def _pm(mean, std):
    return _fmt_stat(mean, std, " ± ")


def summary_table_text(table):
    """A Table-1-like text table of summary.csv rows (as `advat eval` prints)."""
    lines = [f"{'scenario':<24} {'map':<7} {'target':<14} {'tracker':<16} {'AR':>12} "
             f"{'EL':>12} {'success':>8} {'episodes':>8}"]
    for r in rows(table):
        lines.append(f"{r['scenario']:<24} {r['map_kind']:<7} {r['target']:<14} "
                     f"{r['tracker']:<16} {_pm(r['ar_mean'], r['ar_std']):>12} "
                     f"{_pm(r['el_mean'], r['el_std']):>12} {r['success_rate']:>8.2f} "
                     f"{r['episodes']:>8}")
    return "\n".join(lines)


def summary_text(run):
    """The run's summary as text: the test table (train, eval) or the episode (trace)."""
    if run.kind == "trace":
        i = trace_info(run)
        return (f"{i['steps']} steps, {i['ending']}; AR {i['ar']:.1f}, target return "
                f"{i['target_return']:.1f}; target in view {100 * i['in_view']:.0f}% of the "
                f"steps, mean rho {i['rho_mean']:.2f} {position_unit(run)}")
    if run.kind == "eval":
        return summary_table_text(run.tables["summary"])
    if run.kind == "experiment":
        from . import sweep

        return sweep.summary_text(run)
    if run.kind == "population":
        from . import population

        return population.summary_text(run)
    if run.kind == "psro":
        from . import psro

        return psro.summary_text(run)
    m = run.tables["metrics"]
    out = []
    best = [i for i, b in enumerate(m["best"]) if b == 1]
    if best:
        i = best[-1]
        out.append("best validation (the tested model): "
                   f"AR {_pm(m['val_ar_mean'][i], m['val_ar_std'][i])}, "
                   f"EL {_pm(m['val_el_mean'][i], m['val_el_std'][i])}, success "
                   f"{m['val_success_rate'][i]:.2f} at {m['env_steps'][i]:,} env steps "
                   f"({m['global_updates'][i]:,} global updates)")
    else:
        out.append("no best validation recorded")
    if "test_summary" in run.tables:
        out.append("test of the best tracker:")
        out.append(summary_table_text(run.tables["test_summary"]))
    else:
        out.append("no test results (test/summary.csv) in this run")
    return "\n".join(out)
