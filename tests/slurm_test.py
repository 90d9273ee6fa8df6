#!/usr/bin/python3
"""The Slurm recipe of docs/cluster.md on a real one-node cluster: munged, slurmctld and slurmd
started here as root, with everything (config, key, sockets, state, logs) in a temp dir.

(b) docs/slurm/submit.sh submits tests/e2e/tiny_sweep.yaml as a 2-task job array plus the
    dependent --merge job; the tables and every trial's metrics.csv (every CSV of the output)
    must equal a one-process run's, wall-time columns aside.
(c) The same into a fresh --out with longer trials: once array task 0's trial has written
    last.ckpt but not `done`, `scancel` that task; the trial must be unfinished, the merge job
    cancelled (its dependency can no longer be met), and submitting again must resume the trial
    from last.ckpt and complete the sweep. Compared with a one-process run as
    tests/kill_harness.py compares a killed sweep (a training continued from last.ckpt is not
    bit-identical by design: its rows before the cancel must be the uninterrupted run's, its
    validations fall at the same updates; every other trial byte-identical, the tables the same
    rows and columns).

It also checks that docs/cluster.md quotes docs/slurm/submit.sh and sweep.sbatch verbatim.
Skipped with exit code 77 (one line why) when not root, when the Slurm or munge programs are
missing, or when the daemons do not come up within 30 s (the tail of their logs is printed).
Usage: tests/slurm_test.py --advat build/advat [--keep]
"""

import argparse
import atexit
import ctypes
import importlib.util
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = 77
SWEEP = "tests/e2e/tiny_sweep.yaml"
SUBMIT = os.path.join(SRC, "docs", "slurm", "submit.sh")
FINISHED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
            "PREEMPTED", "BOOT_FAIL", "DEADLINE"}

spec = importlib.util.spec_from_file_location("kill_harness",
                                              os.path.join(SRC, "tests", "kill_harness.py"))
kh = importlib.util.module_from_spec(spec)
spec.loader.exec_module(kh)
Failure = kh.Failure


class Skip(Exception):
    pass


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def die_with_parent():
    """In a daemon's child: SIGKILL when this test's process ends, however it ends."""
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def tail(path, lines=15):
    if not os.path.exists(path):
        return f"  ({path}: none)"
    with open(path, errors="replace") as f:
        return "\n".join("  " + l for l in f.read().splitlines()[-lines:])


class Cluster:
    """munged, slurmctld and slurmd on this host, all files under `work`."""

    def __init__(self, work):
        self.work = work
        self.host = socket.gethostname().split(".")[0]
        self.daemons = []  # (name, Popen)
        self.logs = {}

    def start(self):
        w = self.work
        os.chmod(w, 0o755)  # munged wants its socket's directory reachable by everyone
        for d in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(w, d), exist_ok=True)
        key = os.path.join(w, "munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self.munge_socket = os.path.join(w, "munge", "socket")
        self.logs = {"munged": os.path.join(w, "log", "munged.log"),
                     "slurmctld": os.path.join(w, "log", "slurmctld.log"),
                     "slurmd": os.path.join(w, "log", "slurmd.log")}
        self.conf = os.path.join(w, "slurm.conf")
        with open(self.conf, "w") as f:
            f.write(f"""ClusterName=advattest
SlurmctldHost={self.host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.munge_socket}
StateSaveLocation={w}/state
SlurmdSpoolDir={w}/spool
SlurmctldPidFile={w}/slurmctld.pid
SlurmdPidFile={w}/slurmd.pid
SlurmctldLogFile={self.logs['slurmctld']}
SlurmdLogFile={self.logs['slurmd']}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
KillWait=10
MinJobAge=3600
NodeName={self.host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes={self.host} Default=YES MaxTime=INFINITE State=UP
""")
        os.environ["SLURM_CONF"] = self.conf  # for sbatch, scontrol, ... and the jobs
        self.spawn("munged", ["munged", "--foreground", "--force", f"--socket={self.munge_socket}",
                              f"--key-file={key}", f"--log-file={self.logs['munged']}",
                              f"--pid-file={w}/munge/munged.pid",
                              f"--seed-file={w}/munge/seed"])
        self.spawn("slurmctld", ["slurmctld", "-D", "-f", self.conf])
        self.spawn("slurmd", ["slurmd", "-D", "-f", self.conf])
        deadline = time.monotonic() + 30
        state = ""
        while time.monotonic() < deadline:
            dead = [n for n, p in self.daemons if p.poll() is not None]
            if dead:
                break
            r = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True, text=True)
            state = r.stdout.strip()
            if r.returncode == 0 and state == "idle":
                return
            time.sleep(0.5)
        why = (f"{', '.join(dead)} exited" if dead else
               f"node not idle after 30 s (sinfo: {state or 'no answer'})")
        print("\n".join(f"{n} log:\n{tail(p)}" for n, p in self.logs.items()))
        for n, _ in self.daemons:
            print(f"{n} output:\n{tail(os.path.join(w, 'log', n + '.out'))}")
        raise Skip(f"the Slurm daemons did not come up ({why}); logs above")

    def spawn(self, name, argv):
        out = open(os.path.join(self.work, "log", name + ".out"), "wb")
        self.daemons.append((name, subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT,
                                                    stdin=subprocess.DEVNULL,
                                                    preexec_fn=die_with_parent)))

    def stop(self):
        """Cancels every job, waits for their processes to end, stops the daemons."""
        if not self.daemons:
            return
        if all(p.poll() is None for _, p in self.daemons):
            subprocess.run(["scancel", "--full", "--user=root"], capture_output=True)
            deadline = time.monotonic() + 20
            while time.monotonic() < deadline:
                r = subprocess.run(["squeue", "-h", "-t", "all", "-o", "%T"], capture_output=True,
                                   text=True)
                if r.returncode != 0 or not (set(r.stdout.split()) - FINISHED):
                    break
                time.sleep(0.5)
        for _, p in reversed(self.daemons):  # slurmd, slurmctld, then munged
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.daemons = []


def scontrol_states(job):
    """JobState and ExitCode of each job of `job` (an array: one entry per task)."""
    r = subprocess.run(["scontrol", "-o", "show", "job", str(job)], capture_output=True,
                       text=True)
    if r.returncode != 0:
        raise Failure(f"scontrol show job {job}: {r.stderr.strip()}")
    states = {}
    for line in r.stdout.splitlines():
        f = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
        task = f.get("ArrayTaskId", "")
        states[f"{job}_{task}" if task else str(job)] = (f["JobState"], f["ExitCode"])
    return states


def wait_jobs(jobs, timeout, logs):
    """Waits until every job (and array task) of `jobs` has ended; returns their states."""
    deadline = time.monotonic() + timeout
    while True:
        states = {}
        for j in jobs:
            states.update(scontrol_states(j))
        if all(s in FINISHED for s, _ in states.values()):
            return states
        if time.monotonic() > deadline:
            raise Failure(f"jobs {states} not finished after {timeout} s; logs in {logs}")
        time.sleep(1)


def submit(out, logs, extra):
    """docs/slurm/submit.sh for the tiny sweep, 2 shares; returns (array job, merge job)."""
    env = dict(os.environ, CONFIG=SWEEP, OUT=out, SHARES="2", ADVAT=ADVAT, JOBS="1",
               WORKERS="1", TIME_LIMIT="10", LOGS=logs)
    r = subprocess.run([SUBMIT, *extra], cwd=SRC, env=env, capture_output=True, text=True)
    m = re.search(r"array job (\d+) \(2 tasks\) and merge job (\d+)", r.stdout)
    if r.returncode != 0 or not m:
        raise Failure(f"submit.sh: exit {r.returncode}: {r.stdout.strip()} {r.stderr.strip()}")
    return m.group(1), m.group(2)


def log_of(logs, name):
    with open(os.path.join(logs, name), errors="replace") as f:
        return f.read()


def expect_completed(states, logs):
    bad = {j: s for j, s in states.items() if s != ("COMPLETED", "0:0")}
    if bad:
        texts = "\n".join(f"--- {n}\n{tail(os.path.join(logs, n), 8)}"
                          for n in sorted(os.listdir(logs)))
        raise Failure(f"jobs did not complete: {bad}\n{texts}")


def reference(out, extra):
    r = subprocess.run([ADVAT, "experiment", SWEEP, *extra, "--jobs", "1", "--workers", "1",
                        "--out", out], cwd=SRC, capture_output=True, text=True)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["no output"])[-1]
        raise Failure(f"the one-process run into {out} failed: {last}")


def shares_taken(logs, array):
    """Each array task took its share from Slurm's variables, as the log says."""
    for k in (1, 2):
        text = log_of(logs, f"tiny_sweep-{array}_{k - 1}.out")
        if f"Slurm array: share {k} of 2, 2 of 4 trials" not in text:
            raise Failure(f"array task {k - 1} did not take share {k} of 2:\n{text[-600:]}")


def matching_run(work, ref):
    """(b): the array + merge equal one process."""
    out, logs = os.path.join(work, "array"), os.path.join(work, "logs_b")
    array, merge = submit(out, logs, ["--budget", "100"])
    states = wait_jobs([array, merge], 300, logs)
    expect_completed(states, logs)
    shares_taken(logs, array)
    if "paired differences" not in log_of(logs, f"tiny_sweep-merge-{merge}.out"):
        raise Failure("the merge job wrote no tables")
    trials = kh.trials_of(ref)
    kh.compare_tree("slurm", out, ref, trials, set(), [])
    return len(trials)


def cancelled_run(work, ref, extra):
    """(c): scancel of an array task mid-trial, resubmit, resume."""
    out, logs = os.path.join(work, "cancelled"), os.path.join(work, "logs_c")
    array, merge = submit(out, logs, extra)
    # Share 1 of 2 (task 0) trains zero_sum/seed1 first.
    trial = os.path.join(out, "zero_sum", "seed1")
    deadline = time.monotonic() + 240
    while not os.path.exists(os.path.join(trial, "last.ckpt")):
        if os.path.exists(os.path.join(trial, "done")) or time.monotonic() > deadline:
            raise Failure(f"{trial} ended or took too long before its first checkpoint")
        time.sleep(0.1)
    subprocess.run(["scancel", f"{array}_0"], check=True)
    states = wait_jobs([array], 300, logs)
    try:  # the merge job must not stay pending on a dependency that can no longer be met
        states.update(wait_jobs([merge], 30, logs))
    except Failure:
        raise Failure(f"merge job {merge} still {scontrol_states(merge)[merge][0]} 30 s after a "
                      "task of its array was cancelled")
    if states[f"{array}_0"][0] != "CANCELLED":
        raise Failure(f"the cancelled task ended {states[f'{array}_0']}")
    if states[f"{array}_1"] != ("COMPLETED", "0:0"):
        raise Failure(f"the other task ended {states[f'{array}_1']}")
    if states[merge][0] != "CANCELLED":
        raise Failure(f"the merge job after a cancelled task ended {states[merge]}, "
                      "not cancelled by --kill-on-invalid-dep")
    if os.path.exists(os.path.join(trial, "done")):
        raise Failure(f"{trial} finished before the scancel took effect: no trial to resume")
    if os.path.exists(os.path.join(out, "table.csv")):
        raise Failure("tables written although a task was cancelled")
    snapshot = {rel: open(p, "rb").read() for rel, p in kh.files_under(out).items()}

    array, merge = submit(out, logs, extra)
    states = wait_jobs([array, merge], 300, logs)
    expect_completed(states, logs)
    trials = kh.trials_of(ref)
    resumed = {t for t in trials if kh.continued(os.path.join(out, t))}
    if "zero_sum/seed1" not in resumed:
        raise Failure(f"{trial} was not resumed from last.ckpt (see its train.log)")
    kh.compare_tree("slurm after scancel", out, ref, trials, resumed, [snapshot])
    return sorted(resumed)


def docs_quote_the_scripts():
    """docs/cluster.md shows both files verbatim, so what it shows is what this test runs."""
    with open(os.path.join(SRC, "docs", "cluster.md")) as f:
        doc = f.read()
    for name in ("submit.sh", "sweep.sbatch"):
        with open(os.path.join(SRC, "docs", "slurm", name)) as f:
            text = f.read()
        if f"```sh\n{text}```" not in doc:
            raise Failure(f"docs/cluster.md does not quote docs/slurm/{name} as it is")


def main():
    global ADVAT
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--advat", required=True, help="the advat program")
    ap.add_argument("--keep", action="store_true", help="keep the work directory")
    a = ap.parse_args()
    ADVAT = os.path.abspath(a.advat)
    try:
        docs_quote_the_scripts()  # needs no cluster: checked everywhere
    except Failure as e:
        print(f"FAILED: {e}")
        return 1
    if os.geteuid() != 0:
        print("SKIP: the Slurm test starts munged, slurmctld and slurmd, which needs root")
        return SKIP
    missing = [p for p in ("munged", "slurmctld", "slurmd", "sbatch", "scontrol", "scancel",
                           "sinfo", "squeue") if not shutil.which(p)]
    if missing:
        print(f"SKIP: {', '.join(missing)} not found (Debian: apt-get install slurm-wlm munge)")
        return SKIP

    work = tempfile.mkdtemp(prefix="advat_slurm_")
    cluster = Cluster(work)
    atexit.register(cluster.stop)
    # ctest's timeout or a Ctrl-C: stop the cluster on the way out.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    failed = False
    t0 = time.monotonic()
    try:
        cluster.start()
        print(f"one-node cluster up on {cluster.host} ({time.monotonic() - t0:.1f} s)")
        t = time.monotonic()
        ref = os.path.join(work, "ref")
        reference(ref, ["--budget", "100"])
        n = matching_run(work, ref)
        print(f"array of 2 tasks + merge: tables and {n} trials' CSVs equal one process's "
              f"({time.monotonic() - t:.1f} s with the reference)")
        t = time.monotonic()
        # Longer trials, so that a task is caught between its first checkpoint and `done`.
        longer = ["--budget", "400"]
        ref_long = os.path.join(work, "ref_long")
        reference(ref_long, longer)
        resumed = cancelled_run(work, ref_long, longer)
        print(f"scancel of task 0 mid-trial, resubmitted: {', '.join(resumed)} resumed from "
              f"last.ckpt, outputs match one process ({time.monotonic() - t:.1f} s)")
    except Skip as e:
        print(f"SKIP: {e}")
        return SKIP
    except Failure as e:
        failed = True
        print(f"FAILED: {e}")
    finally:
        cluster.stop()
        if a.keep or failed:
            print(f"work directory kept: {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    print(f"total {time.monotonic() - t0:.1f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
