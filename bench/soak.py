"""Memory over a long run (issue 30, item 5): samples the resident set size every --interval
seconds, either of an `advat train` child and its descendants (`train`) or of this process
while it steps advat.vector_env with random actions (`vector-env`), writes OUT/rss.csv and
OUT/rss.png, and judges the growth after warm-up against 1%.

    /usr/bin/python3 bench/soak.py train --config configs/advat_2d.yaml --minutes 30 --out DIR
        [--advat build/advat] [--workers 2] [--interval 10] [--warmup 0.2] [OVERRIDE=VALUE ...]
    /usr/bin/python3 bench/soak.py vector-env --steps 1e8 --num-envs 256 --out DIR
        [--threads T] [--scenario scenarios/grid_block_ram.yaml] [--python-path build/python]
    /usr/bin/python3 bench/soak.py summary --out DIR     # judge DIR/rss.csv again, redraw rss.png

Warm-up is the first --warmup fraction of the run by time (default 0.2: 6 of 30 minutes).
Growth is (E - W) / W, W the largest RSS sample in the --window (default 0.1 of the run) right
after warm-up, E the largest in the run's last window: RSS rises and falls with every
validation, so single samples would measure the phase of that cycle. The same with the least
sample of each window is the baseline's growth. The verdict is PASS when both are under
--limit percent (default 1). Exit 0 PASS, 1 FAIL, 2 a usage error,
3 the training child failed or had to be stopped. Not a ctest: tests/soak_smoke_test.py only
checks that the modes run and write what they should.
"""

import argparse
import csv
import os
import re
import signal
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MIB = 1024.0 * 1024.0


def fail(message):
    print(f"soak.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def status_kib(pid, fields=("VmRSS", "VmHWM")):
    """{field: kB} from /proc/PID/status; None when the process is gone (or a zombie,
    which has no VmRSS line)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            text = f.read()
    except OSError:
        return None
    found = {}
    for line in text.splitlines():
        name, _, rest = line.partition(":")
        if name in fields:
            found[name] = int(rest.split()[0])
    return found if "VmRSS" in found else None


def descendants(pid):
    """pid and every live process below it, from the ppid field of /proc/*/stat (works
    without CONFIG_PROC_CHILDREN)."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        # comm may hold spaces and parentheses: the fields after it start past the last ')'.
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    tree, todo = [], [pid]
    while todo:
        p = todo.pop()
        tree.append(p)
        todo.extend(children.get(p, []))
    return tree


def sample_tree(pid):
    """(rss_mib summed over the tree, hwm_mib of pid itself, processes) or None when pid is gone."""
    top = status_kib(pid)
    if top is None:
        return None
    rss_kib, count = top["VmRSS"], 1
    for p in descendants(pid)[1:]:
        s = status_kib(p)
        if s is not None:
            rss_kib += s["VmRSS"]
            count += 1
    return rss_kib / 1024.0, top.get("VmHWM", 0) / 1024.0, count


def last_line_matching(path, pattern, tail_bytes=8192):
    """The last match of `pattern` in the file's last tail_bytes (cheap on a growing log)."""
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - tail_bytes))
            text = f.read().decode(errors="replace")
    except OSError:
        return None
    matches = pattern.findall(text)
    return matches[-1] if matches else None


# TrainingSession::progress_line, every learner.progress_seconds (2 s) on stderr.
PROGRESS = re.compile(r"updates\s+(\d+)/\d+ .*?env steps\s+(\d+)")


def until(rows, seconds):
    """The samples taken up to `seconds`."""
    return [r for r in rows if r["elapsed_s"] <= seconds]


def summarise(rows, warmup_fraction, window_fraction, limit_percent):
    """Growth of rss_mib after warm-up over rows (dicts with elapsed_s, rss_mib): the largest
    sample of the window just after warm-up against the largest of the run's last window.
    Windows, not single samples: RSS rises and falls with each validation, and one sample at
    each end would measure where in that cycle it fell."""
    if len(rows) < 2:
        fail(f"only {len(rows)} RSS sample(s): the run was shorter than two intervals")
    total = rows[-1]["elapsed_s"]
    warm_at, width = warmup_fraction * total, window_fraction * total
    first_after = next(r for r in rows if r["elapsed_s"] >= warm_at)
    warm_window = [r for r in rows if warm_at <= r["elapsed_s"] <= warm_at + width] or [first_after]
    end_window = [r for r in rows if r["elapsed_s"] >= total - width] or [rows[-1]]
    warm = max(warm_window, key=lambda r: r["rss_mib"])
    end = max(end_window, key=lambda r: r["rss_mib"])
    after = [r for r in rows if r["elapsed_s"] >= warm_at]
    peak = max(after, key=lambda r: r["rss_mib"])
    # A least-squares slope after warm-up says whether the ends differ by a trend or by noise.
    n = len(after)
    mean_t = sum(r["elapsed_s"] for r in after) / n
    mean_r = sum(r["rss_mib"] for r in after) / n
    var_t = sum((r["elapsed_s"] - mean_t) ** 2 for r in after)
    slope = (sum((r["elapsed_s"] - mean_t) * (r["rss_mib"] - mean_r) for r in after) / var_t
             * 3600.0 if var_t > 0 else 0.0)
    growth = 100.0 * (end["rss_mib"] - warm["rss_mib"]) / warm["rss_mib"]
    # The least of each window is the baseline between validations, where a leak shows first.
    base_warm = min(r["rss_mib"] for r in warm_window)
    base_end = min(r["rss_mib"] for r in end_window)
    base_growth = 100.0 * (base_end - base_warm) / base_warm
    return {"warm_at": warm_at, "width": width, "warm": warm, "end": end, "peak": peak,
            "first_after": first_after, "last": rows[-1], "growth": growth,
            "base_warm": base_warm, "base_end": base_end, "base_growth": base_growth,
            "peak_growth": 100.0 * (peak["rss_mib"] - warm["rss_mib"]) / warm["rss_mib"],
            "slope_mib_per_hour": slope,
            "passed": growth < limit_percent and base_growth < limit_percent}


def report(rows, summary, warmup_fraction, limit_percent, what, left_out=0):
    s = summary
    total, w0, width = s["last"]["elapsed_s"], s["warm_at"], s["width"]
    print(f"soak: {what}")
    if left_out:
        print(f"judged: the samples up to t = {total:.0f} s; {left_out} later one(s), the "
              f"shutdown after the time limit, are in rss.csv and the plot only")
    print(f"samples: {len(rows)} over {total / 60:.1f} min; warm-up: the first "
          f"{warmup_fraction:.0%} of the run (to t = {w0:.0f} s); each end is the largest RSS "
          f"in a window of {width:.0f} s")
    print(f"after warm-up: {s['warm']['rss_mib']:.1f} MiB (max over t = {w0:.0f}-{w0 + width:.0f}"
          f" s; the sample at {s['first_after']['elapsed_s']:.0f} s: "
          f"{s['first_after']['rss_mib']:.1f} MiB)")
    print(f"end: {s['end']['rss_mib']:.1f} MiB (max over t = {total - width:.0f}-{total:.0f} s; "
          f"last sample, t = {total:.1f} s: {s['last']['rss_mib']:.1f} MiB, VmHWM "
          f"{s['last']['hwm_mib']:.1f} MiB)")
    print(f"max after warm-up: {s['peak']['rss_mib']:.1f} MiB at t = {s['peak']['elapsed_s']:.0f} s "
          f"({s['peak_growth']:+.2f}%)")
    print(f"baseline (least RSS of each window): {s['base_warm']:.1f} -> {s['base_end']:.1f} MiB "
          f"({s['base_growth']:+.2f}%)")
    print(f"slope after warm-up: {s['slope_mib_per_hour']:+.2f} MiB/h")
    # The curve at every tenth of the run, for quoting.
    curve = []
    for k in range(11):
        t = k / 10 * total
        r = min(rows, key=lambda r: abs(r["elapsed_s"] - t))
        curve.append(f"{r['elapsed_s'] / 60:.1f} {r['rss_mib']:.1f}")
    print("curve (min MiB): " + ", ".join(curve))
    verdict = "PASS" if s["passed"] else "FAIL"
    print(f"growth after warm-up: {s['growth']:+.2f}% (baseline {s['base_growth']:+.2f}%) -> "
          f"{verdict} (limit {limit_percent:g}% for both)")


class SampleLog:
    """rss.csv, each row flushed as it is taken, so a soak that is killed keeps its curve."""

    def __init__(self, out, columns):
        self.rows, self.columns = [], columns
        self.file = open(os.path.join(out, "rss.csv"), "w", newline="")
        self.writer = csv.DictWriter(self.file, fieldnames=columns, lineterminator="\n")
        self.writer.writeheader()
        self.file.flush()

    def add(self, row):
        # Kept as written, so that `summary` of the CSV judges exactly the same numbers.
        row = {k: round(v, 3) if isinstance(v, float) else v for k, v in row.items()}
        self.rows.append(row)
        self.writer.writerow({k: "" if row.get(k) is None else row[k] for k in self.columns})
        self.file.flush()

    def close(self):
        self.file.close()
        return self.rows


def read_samples(out):
    """rss.csv back (elapsed_s, rss_mib, hwm_mib as numbers; the rest as written)."""
    path = os.path.join(out, "rss.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    try:
        for r in rows:
            for k in ("elapsed_s", "rss_mib", "hwm_mib"):
                r[k] = float(r[k])
    except (KeyError, TypeError, ValueError):
        fail(f"{path}: not an rss.csv of soak.py (elapsed_s, rss_mib, hwm_mib numbers)")
    return rows


def draw(out, rows, summary, warmup_fraction, limit_percent, title):
    os.environ.setdefault("MPLBACKEND", "Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    minutes = [r["elapsed_s"] / 60 for r in rows]
    ax.plot(minutes, [r["rss_mib"] for r in rows], label="VmRSS", color="tab:blue")
    ax.plot(minutes, [r["hwm_mib"] for r in rows], label="VmHWM (top process)", color="tab:gray",
            linestyle=":")
    warm = summary["warm"]
    ax.axvline(summary["warm_at"] / 60, color="tab:orange", linestyle="--",
               label=f"warm-up end ({warmup_fraction:.0%})")
    ax.axhline(warm["rss_mib"] * (1 + limit_percent / 100), color="tab:red", linestyle="--",
               linewidth=0.8, label=f"+{limit_percent:g}% of warm-up end")
    ax.set_xlabel("minutes")
    ax.set_ylabel("MiB")
    verdict = "PASS" if summary["passed"] else "FAIL"
    ax.set_title(f"{title}: growth {summary['growth']:+.2f}% after warm-up, baseline "
                 f"{summary['base_growth']:+.2f}% ({verdict})")
    ax.legend(loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rss.png"), dpi=100)
    plt.close(fig)


def run_train(a):
    if not os.access(a.advat, os.X_OK):
        fail(f"{a.advat}: no advat program there (build it, or give --advat)")
    if not os.path.isfile(a.config):
        fail(f"{a.config}: no such training config")
    os.makedirs(a.out, exist_ok=True)
    log_path = os.path.join(a.out, "train.log")
    command = [a.advat, "train", a.config, *a.overrides, "--out", os.path.join(a.out, "run"),
               "--time-limit", f"{a.minutes:g}"]
    if a.workers:
        command += ["--workers", str(a.workers)]
    with open(log_path, "w") as log:
        log.write(" ".join(command) + "\n")
        log.flush()
        child = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    # The training stops itself at --time-limit (plus the rollout it is in and a checkpoint);
    # past that and a grace period it is stopped by SIGTERM and the run is reported as such.
    deadline = time.monotonic() + a.minutes * 60 + a.grace
    started = time.monotonic()
    log_rows = SampleLog(a.out, ["elapsed_s", "rss_mib", "hwm_mib", "processes",
                                 "global_updates", "env_steps"])
    terminated = False
    while True:
        # Wait first: a sample at once would catch the forked child before its exec.
        try:
            child.wait(timeout=a.interval)
            break
        except subprocess.TimeoutExpired:
            pass
        except KeyboardInterrupt:  # the child got the Ctrl-C too and stops cleanly
            pass
        sample = sample_tree(child.pid)
        if sample is None or child.poll() is not None:
            break
        progress = last_line_matching(log_path, PROGRESS)
        log_rows.add({"elapsed_s": time.monotonic() - started, "rss_mib": sample[0],
                      "hwm_mib": sample[1], "processes": sample[2],
                      "global_updates": int(progress[0]) if progress else None,
                      "env_steps": int(progress[1]) if progress else None})
        if time.monotonic() > deadline and not terminated:
            child.send_signal(signal.SIGTERM)
            terminated = True
    code = child.wait()
    rows = log_rows.close()
    # Exit 4: stopped by --time-limit, the normal end here; 0: the budget ended first.
    if code not in (0, 4):
        print(f"soak.py: advat train exited with {code} (see {log_path})", file=sys.stderr)
    progress = last_line_matching(log_path, PROGRESS)
    what = (f"advat train {a.config} --workers {a.workers or 'config default'}, "
            f"{a.minutes:g} min limit, exit {code}{' after SIGTERM' if terminated else ''}, "
            f"reached {progress[0] if progress else '?'} updates, "
            f"{progress[1] if progress else '?'} env steps")
    # Past the time limit the workers have stopped and last.ckpt is being written: that is
    # the shutdown, not the run, and is drawn but not judged.
    judged = until(rows, a.minutes * 60)
    summary = summarise(judged, a.warmup, a.window, a.limit)
    draw(a.out, rows, summary, a.warmup, a.limit, os.path.basename(a.config))
    report(judged, summary, a.warmup, a.limit, what, len(rows) - len(judged))
    if code not in (0, 4) or terminated:
        return 3
    return 0 if summary["passed"] else 1


def run_vector_env(a):
    if a.python_path and os.path.isdir(a.python_path):
        sys.path.insert(0, a.python_path)
    try:
        import numpy as np

        import advat
    except ImportError as e:
        fail(f"cannot import advat ({e}); build the _advat target or give --python-path")
    steps = int(float(a.steps))
    if steps < 1 or a.num_envs < 1:
        fail(f"--steps {a.steps} and --num-envs {a.num_envs} must be at least 1")
    os.makedirs(a.out, exist_ok=True)
    vec = advat.vector_env(a.scenario, a.num_envs, a.threads)
    vec.reset(seed=1)
    actions = {agent: vec.action_space(agent).n for agent in ("tracker", "target")}
    rng = np.random.default_rng(1)
    done = 0  # joint steps so far; read by the sampler thread
    log_rows, stop = SampleLog(a.out, ["elapsed_s", "rss_mib", "hwm_mib", "joint_steps"]), \
        threading.Event()
    started = time.monotonic()

    def sample():
        s = status_kib("self")
        log_rows.add({"elapsed_s": time.monotonic() - started, "rss_mib": s["VmRSS"] / 1024.0,
                      "hwm_mib": s["VmHWM"] / 1024.0, "joint_steps": done})

    def sampler():
        while not stop.wait(a.interval):
            sample()

    sample()
    thread = threading.Thread(target=sampler, daemon=True)
    thread.start()
    batch = (a.num_envs,)
    while done < steps:
        # Fresh random actions every call, as a Python policy would hand over new arrays.
        vec.step({"tracker": rng.integers(actions["tracker"], size=batch),
                  "target": rng.integers(actions["target"], size=batch)})
        done += a.num_envs
    stop.set()
    thread.join()
    sample()
    rows = log_rows.close()
    seconds = rows[-1]["elapsed_s"]
    what = (f"advat.vector_env({os.path.relpath(a.scenario, ROOT)}, num_envs={a.num_envs}, "
            f"threads={vec.threads}), random actions, {done:,} joint steps in {seconds:.0f} s "
            f"({done / seconds:,.0f}/s)")
    summary = summarise(rows, a.warmup, a.window, a.limit)
    draw(a.out, rows, summary, a.warmup, a.limit, f"vector_env, {a.num_envs} envs")
    report(rows, summary, a.warmup, a.limit, what)
    return 0 if summary["passed"] else 1


def run_summary(a):
    rows = read_samples(a.out)
    judged = until(rows, a.until) if a.until is not None else rows
    summary = summarise(judged, a.warmup, a.window, a.limit)
    title = a.title or os.path.basename(os.path.normpath(a.out))
    draw(a.out, rows, summary, a.warmup, a.limit, title)
    report(judged, summary, a.warmup, a.limit, f"{os.path.join(a.out, 'rss.csv')} again",
           len(rows) - len(judged))
    return 0 if summary["passed"] else 1


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="mode", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--out", required=True, help="directory for rss.csv, rss.png (and run/)")
    common.add_argument("--interval", type=float, default=10.0, help="seconds between samples")
    common.add_argument("--warmup", type=float, default=0.2,
                        help="fraction of the run counted as warm-up")
    common.add_argument("--window", type=float, default=0.1,
                        help="fraction of the run each end's largest RSS is taken over")
    common.add_argument("--limit", type=float, default=1.0, help="growth limit in percent")
    t = sub.add_parser("train", parents=[common], help="an advat train child")
    t.add_argument("--config", required=True)
    t.add_argument("--minutes", type=float, required=True, help="advat train --time-limit")
    t.add_argument("--workers", type=int, default=2, help="0: the config's learner.workers")
    t.add_argument("--advat", default=os.path.join(ROOT, "build", "advat"))
    t.add_argument("--grace", type=float, default=300.0,
                   help="seconds past the limit before SIGTERM")
    t.add_argument("overrides", nargs="*", help="key.path=value overrides for advat train")
    v = sub.add_parser("vector-env", parents=[common], help="advat.vector_env in this process")
    v.add_argument("--steps", default="1e8", help="joint steps (one env step of both agents)")
    v.add_argument("--num-envs", type=int, default=256)
    v.add_argument("--threads", type=int, default=None, help="default: advat's choice")
    v.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "grid_block_ram.yaml"))
    v.add_argument("--python-path", default=os.path.join(ROOT, "build", "python"),
                   help="put this first on sys.path (the build tree's package)")
    r = sub.add_parser("summary", parents=[common],
                       help="judge OUT/rss.csv again and redraw OUT/rss.png")
    r.add_argument("--title", default=None, help="of the plot (default: OUT's name)")
    r.add_argument("--until", type=float, default=None,
                   help="judge only the samples up to this many seconds (a train run: its "
                        "--minutes x 60, the rest is its shutdown; the train mode does that)")
    a = p.parse_args()
    if not 0 <= a.warmup < 1:
        fail(f"--warmup {a.warmup}: a fraction in [0, 1)")
    if a.interval <= 0:
        fail(f"--interval {a.interval}: must be positive")
    if not 0 < a.window <= 1 - a.warmup:
        fail(f"--window {a.window}: a fraction in (0, 1 - warmup]")
    return {"train": run_train, "vector-env": run_vector_env, "summary": run_summary}[a.mode](a)


if __name__ == "__main__":
    sys.exit(main())
