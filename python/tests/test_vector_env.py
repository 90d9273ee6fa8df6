"""VectorEnv: the same episodes as single envs (env i plays episodes i, i + N, ...),
whatever the number of threads, with auto-reset into preallocated arrays."""

import numpy as np
import pytest

import advat
from conftest import GRID, GRID_RAM

OVER = ["episode.max_steps=15"]  # short episodes, so that auto-reset happens


def test_matches_single_envs_across_auto_reset():
    n, seed = 3, 11
    vec = advat.vector_env(GRID, n, threads=2, overrides=OVER)
    singles = [advat.parallel_env(GRID, OVER) for _ in range(n)]
    obs, infos = vec.reset(seed=seed)
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=seed, options={"episode": i})
        assert np.array_equal(obs["tracker"][i], o["tracker"])
    rng = np.random.default_rng(0)
    resets = 0
    for _ in range(40):
        actions = rng.integers(4, size=(n, 2))
        obs, rewards, terms, truncs, infos = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, t, u, inf = env.step({"tracker": int(actions[i, 0]),
                                        "target": int(actions[i, 1])})
            assert rewards["tracker"][i] == np.float32(r["tracker"])
            assert (terms[i], truncs[i]) == (t["tracker"], u["tracker"])
            if t["tracker"] or u["tracker"]:
                resets += 1
                assert infos["episode_length"][i] <= 15
                assert infos["_final_obs"][i]  # the ended episode's last observation
                for a in ("tracker", "target"):
                    assert np.array_equal(infos["final_obs"][a][i], o[a])
                o, _ = env.reset(seed=seed, options={"episode": env.episode + n})
            else:
                assert not infos["_final_obs"][i]
            assert np.array_equal(obs["target"][i], o["target"])
    assert resets >= n  # every env went through at least one auto-reset


@pytest.mark.parametrize("role", ["tracker", "target"])
def test_threads_do_not_change_results(role):
    def run(threads):
        vec = advat.vector_env(GRID_RAM, 5, threads=threads, overrides=OVER, role=role)
        obs, _ = vec.reset(seed=2)
        rng = np.random.default_rng(1)
        out = [obs.copy()]
        for _ in range(30):
            obs, rew, term, trunc, info = vec.step(rng.integers(4, size=5))
            out += [obs.copy(), rew.copy(), term.copy(), trunc.copy()]
        return out
    a, b = run(1), run(3)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))


def test_buffers_are_preallocated_views():
    vec = advat.vector_env(GRID, 4, threads=2)
    obs, infos = vec.reset(seed=1)
    assert obs["tracker"].shape == (4,) + vec.observation_space("tracker").shape
    assert obs["tracker"].dtype == np.float32 and not obs["tracker"].flags.owndata
    obs2, *_ = vec.step({"tracker": np.zeros(4, np.int32), "target": np.ones(4, np.int32)})
    assert obs2["tracker"] is obs["tracker"]


STEP_FROM_FOUR_THREADS = """
import sys, threading
import numpy as np
import advat
n, calls = 256, 200
vec = advat.vector_env(sys.argv[1], n, threads=2, overrides=["episode.max_steps=15"])
vec.reset(seed=3)
def hammer(k):
    rng = np.random.default_rng(k)
    for i in range(calls):
        vec.step(rng.integers(4, size=(n, 2)))
        if k == 0 and i % 50 == 49:
            vec.reset(seed=i)
threads = [threading.Thread(target=hammer, args=(k,)) for k in range(4)]
for t in threads:
    t.start()
for t in threads:
    t.join()
obs, rewards, terms, truncs, infos = vec.step(np.zeros((n, 2), np.int64))
assert np.all(infos["t"] <= 15) and np.isfinite(rewards["tracker"]).all()
print("intact")
"""


def test_four_python_threads_stepping_one_env_take_turns():
    # step() releases the GIL while C++ steps: without a lock across it, concurrent callers
    # stepped the same matches at once and aborted the interpreter ("double free or
    # corruption"), hence a child process.
    import os
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-c", STEP_FROM_FOUR_THREADS, GRID],
                       capture_output=True, text=True, timeout=300, env=os.environ.copy())
    assert r.returncode == 0 and "intact" in r.stdout, r.stderr[-2000:]


def test_default_threads_follow_num_envs():
    import os
    assert advat.vector_env(GRID, 8).threads == 1
    assert advat.vector_env(GRID, 256).threads == min(2, os.cpu_count())
