#!/usr/bin/python3
"""Full disk and read-only output: advat train, experiment and crossplay with --out on a small
tmpfs that fills up mid-run, and on a read-only one.

Full disk (a ballast file leaves too little space for the run): the command must exit non-zero
with its last stderr line naming a file under --out; what it finished before must be intact
(every CSV whole rows only, no temporary file left, a finished trial's files unchanged by the
rerun and its tables equal to an uninterrupted run's); after the ballast is deleted the rerun
rule of the command (train --resume from last.ckpt, the same experiment or crossplay command)
completes and matches an uninterrupted one-worker run (wall-time columns aside; a training
continued from last.ckpt as tests/kill_harness.py compares it).
Read-only --out (a tmpfs remounted ro): one line on stderr naming --out, exit non-zero.

Mounting needs root (CAP_SYS_ADMIN); without it the test is skipped with exit code 77.
Usage: tests/full_disk_test.py --advat build/advat [--keep] [--only train,experiment,crossplay]
"""

import argparse
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
import time

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = 77
MiB = 1 << 20

spec = importlib.util.spec_from_file_location("kill_harness",
                                              os.path.join(SRC, "tests", "kill_harness.py"))
kh = importlib.util.module_from_spec(spec)
spec.loader.exec_module(kh)
Failure = kh.Failure


def mount_tmpfs(where, size):
    os.makedirs(where, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", where],
                       capture_output=True, text=True)
    return r.returncode == 0, r.stderr.strip()


def umount(where):
    subprocess.run(["umount", where], capture_output=True)


def free_bytes(where):
    st = os.statvfs(where)
    return st.f_bavail * st.f_frsize


def fill(where, leave):
    """A ballast file that leaves `leave` bytes free on the file system at `where`."""
    path = os.path.join(where, "ballast")
    with open(path, "wb") as f:
        f.write(b"\0" * max(0, free_bytes(where) - leave))
    return path


def run(argv, timeout=600):
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL, cwd=SRC, timeout=timeout)
    return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")


def last_line(text):
    lines = [l for l in text.replace("\r", "\n").split("\n") if l.strip()]
    return lines[-1] if lines else ""


def check_stopped(name, code, err, out):
    """Exit non-zero, the last stderr line an error naming a file under out."""
    line = last_line(err)
    if code == 0:
        raise Failure(f"{name}: exit 0 on a full disk")
    if not line.startswith("advat: error: ") or out + os.sep not in line:
        raise Failure(f"{name}: the last stderr line does not name a file under {out}: {line!r}")
    return line


def check_intact(name, out):
    for rel, p in kh.files_under(out).items():
        if ".tmp" in os.path.basename(rel):
            raise Failure(f"{name}: temporary file {rel} left behind")
        if rel.endswith(".csv"):
            kh.read_rows(p)  # whole lines, each with the header's field count


def snapshot(out):
    return {rel: open(p, "rb").read() for rel, p in kh.files_under(out).items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--advat", required=True, help="the advat program")
    ap.add_argument("--keep", action="store_true", help="keep the work directory")
    ap.add_argument("--only", default="train,experiment,crossplay")
    a = ap.parse_args()
    advat = os.path.abspath(a.advat)
    work = tempfile.mkdtemp(prefix="advat_full_disk_")
    probe = os.path.join(work, "probe")
    ok, why = mount_tmpfs(probe, "1m")
    if not ok:
        shutil.rmtree(work, ignore_errors=True)
        why = " ".join(why.split()) or "not root?"
        print(f"SKIP: cannot mount a tmpfs ({why}); the full-disk test needs root")
        return SKIP
    umount(probe)

    train, experiment, crossplay = kh.small_commands(advat, work, experiment_budget=20, jobs=1)
    # Free space left by the ballast: a checkpoint of quick_2d is 12.8 MB and is written
    # beside the old one, so the training stops at its second validation (best.ckpt and
    # last.ckpt of the first fit, a third copy does not); the sweep finishes its first trial
    # and stops in the second; crossplay (about 200 KB of small files) stops in a cell's
    # episodes.csv or its done file.
    # The tmpfs must hold the whole output once the ballast is gone (the sweep's 4 trials
    # are 103 MB).
    jobs = [("train", train, "64m", 30 * MiB), ("experiment", experiment, "160m", 45 * MiB),
            ("crossplay", crossplay, "4m", 96 * 1024)]
    jobs = [j for j in jobs if j[0] in a.only.split(",")]

    failures = []
    mounts = []
    try:
        for name, args, size, leave in jobs:
            t0 = time.monotonic()
            ref = os.path.join(work, name + "_ref")
            code, _, err = run(args(ref))
            if code != 0:
                raise Failure(f"{name}: the uninterrupted run failed: {last_line(err)}")
            disk = os.path.join(work, name + "_disk")
            ok, why = mount_tmpfs(disk, size)
            if not ok:
                raise Failure(f"cannot mount a tmpfs at {disk}: {why}")
            mounts.append(disk)
            try:
                ballast = fill(disk, leave)
                out = os.path.join(disk, "out")
                code, _, err = run(args(out))
                line = check_stopped(name, code, err, out)
                check_intact(name, out)
                before = snapshot(out)
                os.remove(ballast)
                resumed = "--resume" in args(out)
                code, _, err = run(args(out))
                if code != 0:
                    raise Failure(f"{name}: the rerun after freeing space failed: {last_line(err)}")
                check_intact(name, out)
                if name == "train":
                    kh.compare_metrics("train", os.path.join(out, "metrics.csv"),
                                       os.path.join(ref, "metrics.csv"), resumed,
                                       [before["metrics.csv"]] if "metrics.csv" in before else [])
                    if not resumed:
                        for rel in ("test/eval.csv", "test/summary.csv"):
                            if kh.deterministic(os.path.join(out, rel)) != kh.deterministic(
                                    os.path.join(ref, rel)):
                                raise Failure(f"train: {rel} differs from the uninterrupted run's")
                elif name == "crossplay":
                    g = {r: d for r, d in snapshot(out).items() if not r.endswith("owner.lock")}
                    r_ = {r: d for r, d in snapshot(ref).items() if not r.endswith("owner.lock")}
                    if g != r_:
                        diff = sorted(k for k in set(g) | set(r_) if g.get(k) != r_.get(k))
                        raise Failure(f"crossplay: differs from the uninterrupted run in {diff}")
                else:
                    trials = kh.trials_of(ref)
                    done = [t for t in trials if os.path.exists(os.path.join(out, t, "done"))]
                    if not done:
                        raise Failure("experiment: no trial was finished before the disk filled; "
                                      "the ballast leaves too little space")
                    cont = {t for t in trials if kh.continued(os.path.join(out, t))}
                    kh.compare_tree(name, out, ref, trials, cont, [before])
                print(f"{name}: stopped with '{line}', rerun complete, outputs match "
                      f"({time.monotonic() - t0:.1f} s)")
            except Failure as e:
                failures.append(str(e))
                print(f"{name}: FAILED: {e}")

        # Read-only --out: existing directories on a tmpfs remounted read-only.
        ro = os.path.join(work, "readonly")
        ok, why = mount_tmpfs(ro, "1m")
        if not ok:
            raise Failure(f"cannot mount a tmpfs at {ro}: {why}")
        mounts.append(ro)
        for name, *_ in jobs:
            os.makedirs(os.path.join(ro, name))
        subprocess.run(["mount", "-o", "remount,ro", ro], check=True)
        for name, args, *_ in jobs:
            for out in (os.path.join(ro, name), os.path.join(ro, name, "new")):
                code, _, err = run(args(out))
                lines = [l for l in err.splitlines() if l.strip()]
                if code == 0 or len(lines) != 1 or not lines[0].startswith("advat: error: ") or \
                        out not in lines[0]:
                    failures.append(f"{name}: read-only --out {out}: exit {code}, stderr {err!r}")
                    print(f"{name}: FAILED on a read-only --out: {err!r}")
                else:
                    print(f"{name}: read-only --out: '{lines[0]}'")
    except Failure as e:
        failures.append(str(e))
        print(f"FAILED: {e}")
    finally:
        keep = a.keep or failures
        for m in mounts:
            if keep:  # what the tmpfs held, for a look after the unmount
                shutil.copytree(m, m + "_kept", symlinks=True, dirs_exist_ok=True)
            umount(m)
        if not keep:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print(f"work directory kept: {work}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
