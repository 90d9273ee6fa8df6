#!/usr/bin/env python3
"""Ties docs/results.md to the data under docs/data/, so the text cannot drift from the data.

Two checks, both run by ctest (tests/results/CMakeLists.txt):

1. Every data folder is remade by the project's own report code: a folder docs/data/<section>/
   lists its runs (parts) in parts.txt (combine order, one line for a run in one piece); they
   are combined again with `advat combine` into a temporary folder, `advat paired` is run on the
   result when every arm has one trial, and every CSV table of the folder must come out
   byte-identical.
2. Every markdown table of docs/results.md is preceded by a marker comment naming its data,
       <!-- data: data/figure4_150k/evaluation.csv -->
   or saying plainly that it has none in the repository,
       <!-- data: none (why) -->
   and every number of a table with data equals its CSV rounded as the table prints it.
   evaluation.csv tables have columns "AR <arm>" / "EL <arm>" and cells "mean [lo, hi]" (a row
   "average" holds each column's mean over the table's settings, as a plain number);
   evaluation_paired.csv tables have columns "<arm a> - <arm b>" and cells "+d [+lo, +hi]",
   bold exactly where the interval excludes 0.
   An `advat tune` trials.csv table has rows "p0007 (best)" (a point; "(start)" marks the
   first, "(best)" the search's best), a column per tuned field (its value to 3 decimals) and
   the objective as "mean [lo, hi]" to one decimal.
   An `advat exploit` exploit.csv table has rows "map | tracker | mean [lo, hi] | worst (...)":
   the tracker's AR against its own best responses and its worst cell overall, one decimal.

Usage: check_results.py ADVAT_BINARY REPOSITORY_ROOT [--text-only]
  (--text-only: the second check alone, for the drift self-test's text mutations)
"""

import csv
import filecmp
import os
import re
import subprocess
import sys
import tempfile

# trials.csv of `advat tune` (docs/csv.md): every other column is a tuned field.
TUNE_COLUMNS = {"point", "objective", "ci_lo", "ci_hi", "n", "seconds", "best"}
MARKER = re.compile(r"^<!--\s*data:\s*(.*?)\s*-->$")
NUMBER = r"([+-]?\d+(?:\.\d+)?)"
CELL = re.compile(rf"^(\*\*)?{NUMBER} \[{NUMBER}, {NUMBER}\](\*\*)?$")


def key(name):
    """Table rows name maps as prose does ("DR room"), CSVs as scenario labels ("DR-Room")."""
    return re.sub(r"[^a-z0-9]", "", name.lower())


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def tables(lines):
    """Yields (line number of the header, marker text or None, header cells, body rows)."""
    i = 0
    while i < len(lines):
        if i + 1 < len(lines) and lines[i].startswith("|") and lines[i + 1].startswith("|---"):
            marker = None
            j = i - 1
            while j >= 0 and not lines[j].strip():
                j -= 1
            if j >= 0:
                m = MARKER.match(lines[j].strip())
                marker = m.group(1) if m else None
            header = [c.strip() for c in lines[i].strip().strip("|").split("|")]
            body = []
            k = i + 2
            while k < len(lines) and lines[k].startswith("|"):
                body.append((k + 1, [c.strip() for c in lines[k].strip().strip("|").split("|")]))
                k += 1
            yield i + 1, marker, header, body
            i = k
        else:
            i += 1


def rounded(x):
    s = f"{float(x):.0f}"
    return "0" if s == "-0" else s


def signed(x):
    s = rounded(x)
    return s if s.startswith("-") or s == "0" else "+" + s


def check_evaluation(rows, header, body, where):
    by = {(key(r["map"]), key(r["target"]), r["arm"], r["metric"]): r for r in rows}
    errors = []
    settings = [(key(c[0]), key(c[1])) for _, c in body if key(c[0]) != "average"]
    for line, cells in body:
        if key(cells[0]) == "average":  # the mean of the column's settings, as a plain number
            for name, cell in zip(header[2:], cells[2:]):
                metric, arm = name.split(" ", 1)
                got = [by.get(s + (arm, metric.lower())) for s in settings]
                if None in got or not got:
                    errors.append(f"{where}:{line}: average {name}: a setting has no row")
                    continue
                want = rounded(sum(float(r["mean"]) for r in got) / len(got))
                if cell != want:
                    errors.append(f"{where}:{line}: average {name} says '{cell}', the data "
                                  f"gives '{want}'")
            continue
        for name, cell in zip(header[2:], cells[2:]):
            metric, arm = name.split(" ", 1)
            r = by.get((key(cells[0]), key(cells[1]), arm, metric.lower()))
            if r is None:
                errors.append(f"{where}:{line}: no row for {cells[0]}/{cells[1]} {name}")
                continue
            want = f"{rounded(r['mean'])} [{rounded(r['ci_lo'])}, {rounded(r['ci_hi'])}]"
            if cell != want:
                errors.append(f"{where}:{line}: {cells[0]}/{cells[1]} {name} says '{cell}', "
                              f"the data gives '{want}'")
    return errors


def check_paired(rows, header, body, where):
    by = {(key(r["map"]), key(r["target"]), r["arm_a"], r["arm_b"], r["metric"]): r for r in rows}
    errors = []
    for line, cells in body:
        for name, cell in zip(header[2:], cells[2:]):
            a, b = name.split(" - ")
            k = (key(cells[0]), key(cells[1]))
            sign = 1.0
            r = by.get(k + (a, b, "ar"))
            if r is None:
                r, sign = by.get(k + (b, a, "ar")), -1.0
            if r is None:
                errors.append(f"{where}:{line}: no paired row for {cells[0]}/{cells[1]} {name}")
                continue
            lo, hi = sorted((sign * float(r["ci_lo"]), sign * float(r["ci_hi"])))
            want = f"{signed(sign * float(r['mean_diff']))} [{signed(lo)}, {signed(hi)}]"
            if r["resolved"] == "1":
                want = f"**{want}**"
            if cell != want:
                errors.append(f"{where}:{line}: {cells[0]}/{cells[1]} {name} says '{cell}', "
                              f"the data gives '{want}'")
    return errors


def check_exploit(rows, header, body, where):
    """exploit.csv of `advat exploit`: rows "map | frozen agent | br mean [lo, hi] | worst (why)",
    the agent named by a cell starting with its label ("Ram-trained" for Ram), one decimal."""
    errors = []
    for line, cells in body:
        found = [r for r in rows if key(r["scenario"]) == key(cells[0])
                 and key(cells[1]).startswith(key(r["agent"]))]
        found.sort(key=lambda r: -len(r["agent"]))  # "AD-VAT 2" before "AD-VAT"
        if not found:
            errors.append(f"{where}:{line}: no exploit.csv row for {cells[0]}/{cells[1]}")
            continue
        r = found[0]
        want = [f"{float(r['br_ar_mean']):.1f} [{float(r['br_ar_low']):.1f}, "
                f"{float(r['br_ar_high']):.1f}]", f"{float(r['overall_worst_ar']):.1f}"]
        got = [cells[2], cells[3].split(" ", 1)[0]]
        for name, g, w in zip(header[2:4], got, want):
            if g != w:
                errors.append(f"{where}:{line}: {cells[0]}/{cells[1]} {name} says '{g}', the "
                              f"data gives '{w}'")
    return errors


def decimals3(x):
    return f"{float(x):.3f}".rstrip("0").rstrip(".")


def check_tune(rows, header, body, where, fields):
    """fields: the table's field columns in order, as trials.csv names them."""
    by = {r["point"]: r for r in rows}
    best = [r["point"] for r in rows if r["best"] == "1"][-1:]
    errors = []
    for line, cells in body:
        point, *notes = cells[0].split(" ", 1)
        r = by.get(point)
        if r is None:
            errors.append(f"{where}:{line}: no point {point} in the data")
            continue
        want_notes = [n for n, holds in (("start", point == rows[0]["point"]),
                                         ("best", [point] == best)) if holds]
        if notes != ([f"({', '.join(want_notes)})"] if want_notes else []):
            errors.append(f"{where}:{line}: {cells[0]} should be marked "
                          f"{want_notes or 'neither start nor best'}")
        for name, field, cell in zip(header[1:], fields, cells[1:]):
            if cell != decimals3(r[field]):
                errors.append(f"{where}:{line}: {point} {name} says '{cell}', the data gives "
                              f"'{decimals3(r[field])}'")
        want = f"{float(r['objective']):.1f} [{float(r['ci_lo']):.1f}, {float(r['ci_hi']):.1f}]"
        if cells[-1] != want:
            errors.append(f"{where}:{line}: {point} {header[-1]} says '{cells[-1]}', the data "
                          f"gives '{want}'")
    return errors


def check_text(root):
    where = "docs/results.md"
    with open(os.path.join(root, "docs", where.split("/")[1])) as f:
        lines = f.read().splitlines()
    errors, backed, unbacked = [], 0, 0
    for line, marker, header, body in tables(lines):
        if marker is None:
            errors.append(f"{where}:{line}: table without a '<!-- data: ... -->' marker above it")
            continue
        if marker.startswith("none"):
            unbacked += 1
            continue
        path = os.path.join(root, "docs", marker)
        if not os.path.isfile(path):
            errors.append(f"{where}:{line}: marker names {marker}, which does not exist")
            continue
        rows = read_csv(path)
        columns = rows[0].keys() if rows else []
        if "point" in columns and "objective" in columns:
            fields = [c for c in columns if c not in TUNE_COLUMNS]
            if len(fields) != len(header) - 2:
                errors.append(f"{where}:{line}: {marker} tunes {fields}, the table shows "
                              f"{header[1:-1]}")
            else:
                errors += check_tune(rows, header, body, where, fields)
        elif "br_ar_mean" in columns:
            errors += check_exploit(rows, header, body, where)
        elif "arm_a" in columns:
            errors += check_paired(rows, header, body, where)
        elif "arm" in columns:
            errors += check_evaluation(rows, header, body, where)
        else:
            errors.append(f"{where}:{line}: {marker} is not shaped as evaluation.csv, "
                          "evaluation_paired.csv, a tune trials.csv or exploit.csv")
        backed += 1
    print(f"{where}: {backed} tables checked against their data, {unbacked} marked without data")
    return errors


def one_trial_per_arm(out):
    """`advat paired` compares arms of one trial each by their episodes."""
    arms = [r["arm"] for r in read_csv(os.path.join(out, "trials.csv"))]
    return len(arms) == len(set(arms))


def check_remake(advat, root):
    errors = []
    data = os.path.join(root, "docs", "data")
    for section in sorted(os.listdir(data)):
        folder = os.path.join(data, section)
        if not os.path.isdir(folder):
            continue
        listed = os.path.join(folder, "parts.txt")
        if not os.path.isfile(listed):
            continue
        with open(listed) as f:
            parts = [os.path.join(folder, p.strip()) for p in f if p.strip()]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, section)
            commands = [[advat, "combine", out] + parts, [advat, "paired", out]]
            for command in commands:
                if command[1] == "paired" and not one_trial_per_arm(out):
                    continue  # arms with seeds: combine's tables compare them over seeds
                run = subprocess.run(command, capture_output=True, text=True)
                if run.returncode != 0:
                    errors.append(f"{' '.join(command)} failed: {run.stderr.strip()}")
                    break
            else:
                tables_ = [f for f in sorted(os.listdir(folder)) if f.endswith(".csv")]
                for name in tables_:
                    made = os.path.join(out, name)
                    if not os.path.isfile(made):
                        errors.append(f"docs/data/{section}/{name}: not remade by advat combine/paired")
                    elif not filecmp.cmp(made, os.path.join(folder, name), shallow=False):
                        errors.append(f"docs/data/{section}/{name}: differs from what advat "
                                      f"combine/paired make of its parts")
                print(f"docs/data/{section}: {len(tables_)} tables remade from {len(parts)} parts")
    return errors


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[3:] not in ([], ["--text-only"]):
        sys.exit(__doc__)
    advat, root = sys.argv[1], sys.argv[2]
    errors = ([] if sys.argv[3:] else check_remake(advat, root)) + check_text(root)
    for e in errors:
        print(e, file=sys.stderr)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
