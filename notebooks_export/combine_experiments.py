#!/usr/bin/python3
"""Puts the parts of one experiment, each trained and evaluated on its own with
`advat experiment CONFIG --only RUN[,RUN...]`, into one experiment directory with the tables
and plots of the whole.

usage: /usr/bin/python3 notebooks_export/combine_experiments.py OUT PART [PART ...]

Every part must come from the same experiment config: the same evaluation settings, the same
evaluation episodes and seeds, the same bootstrap options, and no arm in two parts (an arm's
interval over seeds needs all its trials in one part). The tables hold the parts' rows in the
whole experiment's order (setting by setting, and within a setting the parts in the order
given; table.csv's columns side by side); paired.csv compares arms only within a part. Each trial's metrics.csv, command.yaml,
resolved.yaml and train.log are copied (not the checkpoints), with the top-level
resolved-*.yaml files. OUT gets parts.csv (which trial came from which part), and, as
`advat experiment` draws them, learning_curves.png, evaluation.png and experiment.ipynb,
whose paths are printed. `advat paired OUT` then compares the arms of one trial each on
the same test episodes, across parts too (evaluation_paired.csv).
"""

import argparse
import csv
import os
import shutil
import sys

# The source tree's pure-Python advat package (advat.results; no compiled extension needed).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))

from advat import results as ar  # noqa: E402
from advat.results import export, sweep  # noqa: E402

STACKED = ["trials.csv", "arms.csv", "paired.csv", "evaluation.csv", "summary.csv", "eval.csv"]
# Stacked when every part has it (experiments from before it have none).
OPTIONAL = ["curves.csv"]
TRIAL_FILES = ["metrics.csv", "command.yaml", "resolved.yaml", "train.log"]


def _read(path):
    """(header, rows) of a CSV file, the fields as written."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = [r for r in csv.reader(f) if r]
    except OSError as e:
        raise ar.ResultsError(f"cannot read {path}: {e.strerror}") from None
    if not rows:
        raise ar.ResultsError(f"{path} line 1: empty file, expected a header line")
    return rows[0], rows[1:]


def _write(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def _column(table, name, path):
    header, rows = table
    if name not in header:
        raise ar.ResultsError(f"{path} line 1: missing column {name}")
    c = header.index(name)
    return [r[c] for r in rows]


def _same(parts, what, key):
    """Raises unless key(part) is the same for every part."""
    first = key(parts[0])
    for p in parts[1:]:
        if key(p) != first:
            raise ar.ResultsError(f"{p['dir']} and {parts[0]['dir']} differ in {what}: they are "
                                  "not parts of one experiment")


def load_part(d):
    if not sweep.is_experiment(d):
        raise ar.ResultsError(f"{d}: not an experiment directory (no trials.csv and arms.csv; "
                              "is its evaluation finished?)")
    part = {"dir": d}
    for name in STACKED + ["table.csv"]:
        part[name] = _read(os.path.join(d, name))
    for name in OPTIONAL:
        if os.path.isfile(os.path.join(d, name)):
            part[name] = _read(os.path.join(d, name))
    part["trials"] = _column(part["trials.csv"], "trial", os.path.join(d, "trials.csv"))
    part["arms"] = list(dict.fromkeys(
        _column(part["trials.csv"], "arm", os.path.join(d, "trials.csv"))))
    return part


def _bootstrap(part, name):
    header, rows = part[name]
    cols = [header.index(c) for c in ("level", "bootstrap_samples", "bootstrap_seed")]
    return sorted({tuple(r[c] for c in cols) for r in rows})


def _episodes(part):
    """(episode, seed) of each evaluation episode of the part's first setting and trial."""
    header, rows = part["eval.csv"]
    s, e, k = (header.index(c) for c in ("scenario", "episode", "seed"))
    first = rows[0][s] if rows else None
    return [(r[e], r[k]) for r in rows if r[s] == first]


def check_parts(parts):
    for name in STACKED:
        _same(parts, f"the columns of {name}", lambda p: p[name][0])
    _same(parts, "the evaluation settings (table.csv's map and target)",
          lambda p: [r[:2] for r in p["table.csv"][1]])
    _same(parts, "the bootstrap options of arms.csv", lambda p: _bootstrap(p, "arms.csv"))
    _same(parts, "the bootstrap options of evaluation.csv",
          lambda p: _bootstrap(p, "evaluation.csv"))
    if all("curves.csv" in p for p in parts):
        _same(parts, "the columns of curves.csv", lambda p: p["curves.csv"][0])
        _same(parts, "the bootstrap options of curves.csv", lambda p: _bootstrap(p, "curves.csv"))
    _same(parts, "the evaluation episodes and their seeds (eval.csv)", _episodes)
    seen = {}
    for p in parts:
        for arm in p["arms"]:
            if arm in seen:
                raise ar.ResultsError(f"arm {arm} is in both {seen[arm]} and {p['dir']}: "
                                      "train each arm in one part")
            seen[arm] = p["dir"]


def _stacked(parts, name):
    """The parts' rows of `name` in the whole experiment's order: setting-major where the
    table has a row per setting (evaluation.csv, summary.csv, eval.csv), then part by part."""
    settings = [tuple(r[:2]) for r in parts[0]["table.csv"][1]]
    header = parts[0][name][0]

    def setting_of(p, row):
        if "map" in header and "target" in header:
            return settings.index((row[header.index("map")], row[header.index("target")]))
        if "scenario" in header:  # "<map>_<target>_<trial>"
            label = row[header.index("scenario")]
            for k, (m, t) in enumerate(settings):
                if any(label == f"{m}_{t}_{trial}" for trial in p["trials"]):
                    return k
            raise ar.ResultsError(f"{p['dir']}/{name}: scenario {label} is no setting of "
                                  "table.csv and trial of trials.csv")
        return 0

    keyed = [((setting_of(p, r), i, j), r) for i, p in enumerate(parts)
             for j, r in enumerate(p[name][1])]
    return [r for _, r in sorted(keyed, key=lambda kr: kr[0])]


def _table_side_by_side(parts):
    """table.csv: map, target, then every part's AR columns, then every part's EL columns."""
    def cols(p, prefix):
        h = p["table.csv"][0]
        return [i for i, c in enumerate(h) if c.startswith(prefix)]

    header = ["map", "target"]
    for prefix in ("ar_", "el_"):
        for p in parts:
            header += [p["table.csv"][0][i] for i in cols(p, prefix)]
    rows = []
    for k, first in enumerate(parts[0]["table.csv"][1]):
        row = first[:2]
        for prefix in ("ar_", "el_"):
            for p in parts:
                row += [p["table.csv"][1][k][i] for i in cols(p, prefix)]
        rows.append(row)
    return header, rows


def combine(out, part_dirs):
    """Writes the combined experiment into `out`; returns the paths of its plots and notebook."""
    parts = [load_part(d) for d in part_dirs]
    check_parts(parts)
    if os.path.exists(os.path.join(out, "trials.csv")):
        raise ar.ResultsError(f"{out} already holds an experiment (trials.csv); choose a new "
                              "directory")
    os.makedirs(out, exist_ok=True)
    for name in STACKED + [n for n in OPTIONAL if all(n in p for p in parts)]:
        _write(os.path.join(out, name), parts[0][name][0], _stacked(parts, name))
    _write(os.path.join(out, "table.csv"), *_table_side_by_side(parts))
    _write(os.path.join(out, "parts.csv"), ["trial", "part"],
           [[t, os.path.abspath(p["dir"])] for p in parts for t in p["trials"]])
    for p in parts:
        for t in p["trials"]:
            os.makedirs(os.path.join(out, t), exist_ok=True)
            for f in TRIAL_FILES:
                src = os.path.join(p["dir"], t, f)
                if os.path.isfile(src):
                    shutil.copyfile(src, os.path.join(out, t, f))
        for f in sorted(os.listdir(p["dir"])):
            if f.startswith("resolved-") and f.endswith(".yaml"):
                shutil.copyfile(os.path.join(p["dir"], f), os.path.join(out, f))
    return export.export(out, notebook=os.path.join(out, "experiment.ipynb"))


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="combine_experiments.py",
        description="Put the parts of one experiment (advat experiment ... --only RUN) into one "
                    "experiment directory with its tables and plots.")
    p.add_argument("out", metavar="OUT", help="new directory for the combined experiment")
    p.add_argument("parts", metavar="PART", nargs="+",
                   help="experiment directories of the parts, in the order their arms are shown")
    a = p.parse_args(argv)
    return ar.print_written("combine_experiments.py", lambda: combine(a.out, a.parts))


if __name__ == "__main__":
    sys.exit(main())
