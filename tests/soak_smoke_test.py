"""bench/soak.py works (docs/testing.md, "Memory over a long run"): both modes for a few
seconds with a short sampling interval, then their rss.csv, rss.png, printed summary and exit
code are checked against each other and against `soak.py summary` of the same CSV. Times nothing and judges no memory figure.

    /usr/bin/python3 tests/soak_smoke_test.py --advat build/advat --python-path build/python
"""

import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOAK = os.path.join(ROOT, "bench", "soak.py")


def check(condition, message):
    if not condition:
        print(f"soak_smoke_test: FAILED: {message}", file=sys.stderr)
        sys.exit(1)


def run_soak(args, out):
    r = subprocess.run([sys.executable, SOAK, *args, "--out", out], capture_output=True,
                       text=True, timeout=120, env=dict(os.environ, MPLBACKEND="Agg"))
    print(r.stdout, r.stderr, sep="", end="")
    return r


def check_outputs(r, out, progress_column, judged_until=None, judge_again=False):
    """The CSV parses, time runs forward, RSS is plausible, and the printed verdict is the
    exit code's and matches the CSV's numbers (those up to judged_until seconds)."""
    check(r.returncode in (0, 1), f"exit {r.returncode} (0 PASS or 1 FAIL expected)")
    with open(os.path.join(out, "rss.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    check(len(rows) >= 3, f"{len(rows)} samples in rss.csv, expected at least 3")
    check(progress_column in rows[0], f"rss.csv has no {progress_column} column")
    times = [float(r["elapsed_s"]) for r in rows]
    check(times == sorted(times) and times[-1] > times[0], f"elapsed_s not increasing: {times}")
    rss = [float(r["rss_mib"]) for r in rows]
    check(all(4 < x < 65536 for x in rss), f"implausible rss_mib {rss}")
    # VmHWM is the top process's own peak, rss_mib the whole tree's: comparable when alone.
    check(all(float(r["hwm_mib"]) >= float(r["rss_mib"]) for r in rows
              if r.get("processes", "1") == "1"), "VmHWM below VmRSS")
    check(os.path.getsize(os.path.join(out, "rss.png")) > 1000, "rss.png missing or empty")
    if judged_until is not None:
        judged = [x for t, x in zip(times, rss) if t <= judged_until]
        times, rss = times[:len(judged)], judged
    m = re.search(r"growth after warm-up: ([+-][0-9.]+)% \(baseline ([+-][0-9.]+)%\) -> (PASS|FAIL)", r.stdout)
    check(m is not None, "no growth line in the output")
    check((m.group(3) == "PASS") == (r.returncode == 0), "verdict and exit code disagree")
    check((m.group(3) == "PASS") == (float(m.group(1)) < 1 and float(m.group(2)) < 1),
          "the verdict is not growth and baseline growth both under 1%")
    m_end = re.search(r"^end: ([0-9.]+) MiB \(max over .*last sample, t = ([0-9.]+) s: ([0-9.]+) "
                      r"MiB", r.stdout, re.M)
    check(m_end and abs(float(m_end.group(2)) - times[-1]) < 0.051
          and abs(float(m_end.group(3)) - rss[-1]) < 0.051,
          "the printed last sample is not the CSV's last row")
    check(max(rss) + 0.05 >= float(m_end.group(1)) >= rss[-1] - 0.05,
          "the printed end RSS is not the largest of a window ending at the last row")
    if judge_again:  # from the CSV alone, the verdict and growth must come out the same
        again = run_soak(["summary"] + (["--until", str(judged_until)] if judged_until else []),
                         out)
        m_again = re.search(r"growth after warm-up: ([+-][0-9.]+)% \(baseline ([+-][0-9.]+)%\) -> (PASS|FAIL)", again.stdout)
        check(m_again and m_again.groups() == m.groups() and again.returncode == r.returncode,
              "soak.py summary judges the CSV differently from the run")
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--advat", required=True)
    p.add_argument("--python-path", required=True)
    a = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="soak_smoke_") as work:
        out = os.path.join(work, "vec")
        r = run_soak(["vector-env", "--steps", "100000", "--num-envs", "16", "--threads", "1",
                      "--interval", "0.05", "--python-path", a.python_path], out)
        rows = check_outputs(r, out, "joint_steps")
        steps = [int(x["joint_steps"]) for x in rows]
        check(steps == sorted(steps) and steps[0] == 0 and steps[-1] == 100000,
              f"joint_steps should rise from 0 to 100000: {steps}")

        out = os.path.join(work, "train")
        r = run_soak(["train", "--config", os.path.join(ROOT, "configs", "advat_2d.yaml"),
                      "--minutes", "0.04", "--workers", "1", "--interval", "0.3",
                      "--advat", a.advat], out)
        rows = check_outputs(r, out, "global_updates", judged_until=0.04 * 60, judge_again=True)
        check(os.path.isfile(os.path.join(out, "run", "last.ckpt")),
              "the training left no last.ckpt (did it stop at its time limit?)")
        check("exit 4" in r.stdout, "advat train did not end by its time limit (exit 4)")
        updates = [int(x["global_updates"]) for x in rows if x["global_updates"]]
        check(updates and updates == sorted(updates) and updates[-1] > 0,
              f"no rising global_updates from the progress lines: {updates}")
    print("soak_smoke_test: ok")


if __name__ == "__main__":
    main()
