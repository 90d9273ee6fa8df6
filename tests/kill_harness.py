#!/usr/bin/python3
"""Random-kill harness: kills advat train, experiment, crossplay and exploit with SIGKILL at
seeded random moments, reruns each until it completes, and compares what it wrote with an
uninterrupted one-worker run of the same command.

After every kill: no file is half-written (every CSV parses, with whole lines and the header's
field count), and the rerun that continues must succeed, so a last.ckpt left behind always
loads. At the end, against the uninterrupted run:
  - crossplay: every file byte for byte (cells, crossplay.csv, payoff.csv);
  - experiment, exploit: every trial finished before a kill is unchanged by the reruns, every
    trial trained in one sitting and every table equal the uninterrupted run (wall-time
    columns aside); when a trial was continued from last.ckpt, the tables' rows and
    columns are compared and its metrics rows up to the checkpoint it continued from;
  - train: the same: a continued run is not bit-identical by design (docs/scenarios.md,
    "Resuming": fresh worker episode streams), so metrics.csv must hold the uninterrupted
    run's rows up to the first checkpoint continued from, then one row per validation
    update, as many as the uninterrupted run.

Short form (CI, ctest label `kill`): --kills 2. Long form: --kills 30 (docs/testing.md).
Usage: tests/kill_harness.py --advat build/advat [--kills N] [--seed S] [--only train,...]
"""

import argparse
import csv
import fcntl
import io
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
def wall_time(name):
    return name == "wall_seconds" or name.startswith("seconds_to_")


class Failure(Exception):
    pass


def read_rows(path):
    with open(path, newline="") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        raise Failure(f"{path}: last line is not whole")
    rows = list(csv.reader(io.StringIO(text)))
    if rows:
        width = len(rows[0])
        for i, r in enumerate(rows[1:], start=2):
            if len(r) != width:
                raise Failure(f"{path}:{i}: {len(r)} fields, header has {width}")
    return rows


def deterministic(path):
    """A CSV without wall-time columns and rows keyed by a wall-time metric."""
    rows = read_rows(path)
    if not rows:
        return rows
    h = rows[0]
    metric = h.index("metric") if "metric" in h else None
    out = []
    for r in rows:
        if metric is not None and wall_time(r[metric]):
            continue
        out.append([v for c, v in enumerate(r) if not wall_time(h[c])])
    return out


def files_under(d):
    out = {}
    for root, _, names in os.walk(d):
        for n in names:
            p = os.path.join(root, n)
            out[os.path.relpath(p, d)] = p
    return out


def locks_free(d, seconds=10):
    """Every owner.lock under d is free within `seconds`: no process of the killed one (a
    sweep's child training) outlived it."""
    for rel, p in files_under(d).items():
        if os.path.basename(rel) != "owner.lock":
            continue
        with open(p) as f:
            deadline = time.monotonic() + seconds
            while True:
                try:
                    fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    fcntl.flock(f, fcntl.LOCK_UN)
                    break
                except BlockingIOError:
                    if time.monotonic() > deadline:
                        raise Failure(f"{p} is still held {seconds} s after the kill")
                    time.sleep(0.05)


def check_whole(d):
    """No CSV half-written: whole lines, each with the header's field count."""
    for rel, p in files_under(d).items():
        if rel.endswith(".csv"):
            read_rows(p)


class Job:
    """One command: args(out) is the argv of a (re)run into out; kills land within `budget` s."""

    def __init__(self, name, args, budget_seconds):
        self.name, self.args, self.budget = name, args, budget_seconds


def run(argv, log, timeout=1800):
    with open(log, "ab") as f:
        return subprocess.run(argv, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                              cwd=SRC, timeout=timeout).returncode


def killed_runs(job, out, kills, rng, log):
    """Starts job into out and SIGKILLs it at random moments, `kills` times (or until it
    finishes first), then reruns it to completion. Returns how many kills landed, the
    snapshots of out after each kill (relpath -> bytes) and whether a rerun continued a
    training from its last.ckpt."""
    landed = 0
    snapshots = []
    resumed = False
    attempts = 0
    while landed < kills and attempts < kills * 4:
        attempts += 1
        argv = job.args(out)
        resumed = resumed or "--resume" in argv
        with open(log, "ab") as f:
            f.write(("$ " + " ".join(argv) + "\n").encode())
            p = subprocess.Popen(argv, stdout=f, stderr=subprocess.STDOUT,
                                 stdin=subprocess.DEVNULL, cwd=SRC)
        delay = rng.uniform(0.05, 0.6 * job.budget)  # a continued run is shorter
        try:
            code = p.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)  # the process only: its children die with it
            p.wait()
            landed += 1
            locks_free(out)  # its children, killed with it, are gone
            check_whole(out)
            snapshots.append({rel: open(p_, "rb").read() for rel, p_ in files_under(out).items()})
            continue
        if code != 0:
            raise Failure(f"{job.name}: a rerun after a kill failed with exit {code} (see {log})")
        break  # finished before the kill came
    argv = job.args(out)
    resumed = resumed or "--resume" in argv
    code = run(argv, log)
    if code != 0:
        raise Failure(f"{job.name}: the final rerun failed with exit {code} (see {log})")
    check_whole(out)
    return landed, snapshots, resumed


def continued(trial_dir):
    log = os.path.join(trial_dir, "train.log")
    return os.path.exists(log) and "train --resume" in open(log, errors="replace").read()


def rows_of(data):
    h, *rest = list(csv.reader(io.StringIO(data.decode())))
    keep = [c for c, name in enumerate(h) if not wall_time(name)]
    return [[r[c] for c in keep] for r in [h, *rest]]


def compare_metrics(name, got, ref, was_continued, before):
    """metrics.csv of a run against the uninterrupted one's; `before`: its bytes after each
    kill (absent ones skipped)."""
    g, r = deterministic(got), deterministic(ref)
    if not was_continued:
        if g != r:
            raise Failure(f"{name}: {got} differs from the uninterrupted run's")
        return
    if g[0] != r[0] or [row[0] for row in g] != [row[0] for row in r]:
        raise Failure(f"{name}: {got} validates at updates {[row[0] for row in g[1:]]}, "
                      f"the uninterrupted run at {[row[0] for row in r[1:]]}")
    for i, data in enumerate(before):
        kept = rows_of(data)
        if g[:len(kept)] != kept:
            raise Failure(f"{name}: a row of {got} written before kill {i + 1} changed")
        # Until the first continued sitting the run is the uninterrupted one.
        if i == 0 and r[:len(kept)] != kept:
            raise Failure(f"{name}: {got}'s rows before the first kill differ from the "
                          "uninterrupted run's")


def compare_tree(name, got, ref, keys, continued_trials, snapshots):
    """Tables and trials of an experiment-like output."""
    # Trials finished before a kill are unchanged by every rerun.
    final = {rel: open(p, "rb").read() for rel, p in files_under(got).items()}
    for snap in snapshots:
        done = {os.path.dirname(rel) for rel in snap if os.path.basename(rel) == "done"}
        for rel, data in snap.items():
            if os.path.dirname(rel) in done and final.get(rel) != data:
                raise Failure(f"{name}: {rel}, finished before a kill, changed in a rerun")
    for rel, ref_path in files_under(ref).items():
        if not rel.endswith(".csv"):
            continue
        got_path = os.path.join(got, rel)
        if not os.path.exists(got_path):
            raise Failure(f"{name}: {rel} is missing")
        trial = next((t for t in keys if rel.startswith(t + os.sep)), None)
        if trial is not None and os.path.basename(rel) == "metrics.csv":
            before = [s[rel] for s in snapshots if rel in s]
            compare_metrics(f"{name} {trial}", got_path, ref_path, trial in continued_trials,
                            before)
            continue
        if trial is not None and trial in continued_trials:
            continue  # its own evaluation follows from other weights
        if trial is None and continued_trials:
            # Tables over continued trials: the same rows and columns.
            g, r = deterministic(got_path), deterministic(ref_path)
            if len(g) != len(r) or (g and g[0] != r[0]) or [x[:1] for x in g] != [x[:1] for x in r]:
                raise Failure(f"{name}: {rel} has {len(g)} rows, the uninterrupted run {len(r)}")
            continue
        if deterministic(got_path) != deterministic(ref_path):
            raise Failure(f"{name}: {rel} differs from the uninterrupted run's")


def trials_of(out):
    return sorted(os.path.dirname(rel) for rel in files_under(out)
                  if os.path.basename(rel) == "command.yaml")


def small_commands(advat, work, experiment_budget, jobs):
    """The three short runs both harnesses (this one, full_disk_test.py) interrupt: a 2D quick
    training (continued with --resume once it has a last.ckpt), tests/e2e/tiny_sweep.yaml and a
    crossplay of scripted agents on two maps (its config written into `work`). Each is a
    function of the output directory giving the command line."""
    small = ["episode.max_steps=60", "validation.episodes=3", "validation.every=10",
             "test.episodes=3"]
    train = lambda out: ([advat, "train", "--resume", out, "--workers", "1"]
                         if os.path.exists(os.path.join(out, "last.ckpt")) else
                         [advat, "train", "configs/quick_2d.yaml", *small, "--budget", "60",
                          "--workers", "1", "--out", out])
    experiment = lambda out: [advat, "experiment", "tests/e2e/tiny_sweep.yaml", "--budget",
                              str(experiment_budget), "--workers", "1", "--jobs", str(jobs),
                              "--out", out]
    crossplay_cfg = os.path.join(work, "crossplay.yaml")
    with open(crossplay_cfg, "w") as f:
        f.write(f"episodes: 40\nseed: 3\nscenarios:\n"
                f"  - {{label: Block, scenario: {SRC}/scenarios/grid_block_nav.yaml}}\n"
                f"  - {{label: Maze, scenario: {SRC}/scenarios/grid_maze_nav.yaml}}\n"
                "trackers:\n  - {label: Oracle, policy: oracle}\n"
                "  - {label: Random, policy: random}\n  - {label: Ram, policy: rambler}\n"
                "targets:\n  - {label: Nav, policy: navigator}\n  - {label: Ram, policy: rambler}\n")
    crossplay = lambda out: [advat, "crossplay", crossplay_cfg, "--jobs", str(jobs), "--out", out]
    return train, experiment, crossplay


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--advat", required=True, help="the advat program")
    ap.add_argument("--kills", type=int, default=2, help="SIGKILLs per command")
    ap.add_argument("--seed", type=int, default=1, help="seed of the kill moments")
    ap.add_argument("--only", default="train,experiment,crossplay,exploit")
    ap.add_argument("--keep", action="store_true", help="keep the work directory")
    a = ap.parse_args()
    advat = os.path.abspath(a.advat)
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix="advat_kill_")
    log = os.path.join(work, "harness.log")

    tracker = os.path.join(work, "tracker")
    train, experiment, crossplay = small_commands(advat, work, experiment_budget=60, jobs=2)
    frozen = f"trackers=[{{label: Tiny, checkpoint: {tracker}/best.ckpt}}]"
    exploit = lambda out: [advat, "exploit", "tests/e2e/tiny_exploit.yaml", frozen, "--jobs", "2",
                           "--out", out]

    jobs = {"train": train, "experiment": experiment, "crossplay": crossplay, "exploit": exploit}
    failures = []
    try:
        if "exploit" in a.only:
            code = run([advat, "train", "configs/ram_2d.yaml", "--budget", "20", "--workers", "1",
                        "episode.max_steps=50", "validation.episodes=2", "validation.every=10",
                        "--out", tracker], log)
            if code != 0:
                raise Failure(f"the exploit's tracker did not train (see {log})")
        for name in a.only.split(","):
            args = jobs[name]
            ref, out = os.path.join(work, name + "_ref"), os.path.join(work, name + "_killed")
            t0 = time.monotonic()
            if run(args(ref), log) != 0:
                raise Failure(f"{name}: the uninterrupted run failed (see {log})")
            seconds = time.monotonic() - t0
            job = Job(name, args, seconds)
            try:
                landed, snaps, resumed = killed_runs(job, out, a.kills, rng, log)
                if name == "crossplay":
                    g = {r: open(p, "rb").read() for r, p in files_under(out).items()
                         if not r.endswith("owner.lock")}
                    r_ = {r: open(p, "rb").read() for r, p in files_under(ref).items()
                          if not r.endswith("owner.lock")}
                    if g != r_:
                        diff = sorted(k for k in set(g) | set(r_) if g.get(k) != r_.get(k))
                        raise Failure(f"crossplay: differs from the uninterrupted run in {diff}")
                elif name == "train":
                    compare_metrics("train", os.path.join(out, "metrics.csv"),
                                    os.path.join(ref, "metrics.csv"), resumed,
                                    [s["metrics.csv"] for s in snaps if "metrics.csv" in s])
                    for rel in ("test/eval.csv", "test/summary.csv"):
                        if not resumed and (deterministic(os.path.join(out, rel))
                                            != deterministic(os.path.join(ref, rel))):
                            raise Failure(f"train: {rel} differs from the uninterrupted run's")
                else:
                    trials = trials_of(ref)
                    cont = {t for t in trials if continued(os.path.join(out, t))}
                    compare_tree(name, out, ref, trials, cont, snaps)
                print(f"{name}: {landed} kill(s), reruns complete, outputs match "
                      f"({seconds:.1f} s uninterrupted)")
            except Failure as e:
                failures.append(str(e))
                print(f"{name}: FAILED: {e}")
    finally:
        if not a.keep and not failures:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print(f"work directory kept: {work}")
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
