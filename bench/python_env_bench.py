"""Throughput of the Python envs beside the C++ grid bench, in one run: joint steps per
second seen by a Python loop for one ParallelEnv, one SingleAgentEnv (the target played in
C++), and VectorEnv batches in 1 and 2 threads (actions from a precomputed table, so the
figures measure the env, not a policy). Random trackers lose the target within ~45 steps and
a grid reset (new map) costs ~30 us, so the vector env is also measured with
episode.lost_steps=100000: 500-step episodes, as grid_bench resets every 500 steps.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env_bench.py [--seconds 2]
        [--grid-bench build/bench/grid_bench] [--num-envs 32 256]
"""

import argparse
import os
import re
import subprocess
import time

import numpy as np

import advat

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRID = os.path.join(ROOT, "scenarios", "grid_block_ram.yaml")


def rate(step, seconds):
    """Calls step() (which returns how many joint steps it made) for about `seconds`."""
    n, start = 0, time.perf_counter()
    while True:
        for _ in range(8):
            n += step()
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return n / elapsed


def bench_parallel(seconds):
    env = advat.parallel_env(GRID)
    env.reset(seed=1)
    table = np.random.default_rng(0).integers(4, size=(4096, 2)).tolist()
    i = 0

    def step():
        nonlocal i
        a = table[i & 4095]
        i += 1
        *_, term, trunc, _ = env.step({"tracker": a[0], "target": a[1]})
        if term["tracker"] or trunc["tracker"]:
            env.reset()
        return 1
    return rate(step, seconds)


def bench_single(seconds):
    env = advat.single_agent_env(GRID, "tracker")
    env.reset(seed=1)
    table = np.random.default_rng(0).integers(4, size=4096).tolist()
    i = 0

    def step():
        nonlocal i
        i += 1
        _, _, term, trunc, _ = env.step(table[i & 4095])
        if term or trunc:
            env.reset()
        return 1
    return rate(step, seconds)


def bench_vector(seconds, num_envs, threads, overrides=()):
    vec = advat.vector_env(GRID, num_envs, threads, overrides)
    vec.reset(seed=1)
    table = np.random.default_rng(0).integers(4, size=(16, num_envs, 2))
    i = 0

    def step():
        nonlocal i
        i += 1
        vec.step(table[i & 15])
        return num_envs
    return rate(step, seconds)


def grid_bench(path, seconds):
    if not os.access(path, os.X_OK):
        return None
    out = subprocess.run([path, "--benchmark_filter=BM_GridJointStep/maze:0/onehot:0",
                          f"--benchmark_min_time={seconds}"], capture_output=True,
                         text=True, check=True).stdout
    m = re.search(r"joint_steps/s=([0-9.]+)([kMG]?)/s", out)
    return float(m.group(1)) * {"": 1, "k": 1e3, "M": 1e6, "G": 1e9}[m.group(2)] if m else None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=2.0, help="per measurement")
    p.add_argument("--grid-bench", default=os.path.join(ROOT, "build", "bench", "grid_bench"))
    p.add_argument("--num-envs", type=int, nargs="+", default=[32, 256])
    a = p.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print("joint steps/s, grid block map, Ram target, raw encoding:")
    g = grid_bench(a.grid_bench, a.seconds)
    print(f"  C++ grid_bench (world only, 1 thread)          {g:>12,.0f}" if g else
          f"  C++ grid_bench: not found at {a.grid_bench}")
    print(f"  Python loop, parallel_env                      {bench_parallel(a.seconds):>12,.0f}")
    print(f"  Python loop, single_agent_env                  {bench_single(a.seconds):>12,.0f}")
    for over, label in (((), "random play"), (("episode.lost_steps=100000",), "500-step eps")):
        for n in a.num_envs:
            for t in (1, 2):
                r = bench_vector(a.seconds, n, t, over)
                print(f"  vector_env {label}, num_envs={n:<4} threads={t}  {r:>12,.0f}")


if __name__ == "__main__":
    main()
