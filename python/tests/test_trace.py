"""Same seed, same episode as the CLI: `advat trace --seed S --episode N` replayed through
the Python envs with the actions of its steps.csv."""

import csv
import subprocess

import pytest

import advat
from conftest import GRID, ODE


def trace(advat_bin, tmp_path, scenario, seed, episode, overrides=()):
    out = tmp_path / "trace"
    subprocess.run([advat_bin, "trace", scenario, *overrides, "--seed", str(seed),
                    "--episode", str(episode), "-o", str(out)], check=True,
                   capture_output=True, text=True)
    with open(out / "steps.csv", newline="") as f:
        return list(csv.DictReader(f))


def same_step(row, info, rewards, terminated, truncated, env):
    # steps.csv numbers read back exactly (shortest round-trip text).
    assert info["distance"] == float(row["rho"])
    assert info["angle"] == float(row["theta"])
    assert info["visible"] == bool(int(row["in_view"]))
    assert info["lost_steps"] == int(row["lost_steps"])
    assert rewards == (float(row["r_tracker"]), float(row["r_target"]))
    assert (terminated, truncated) == (bool(int(row["terminated"])), bool(int(row["truncated"])))
    for role in ("tracker", "target"):
        x, y, yaw = env._env.pose(role)
        assert (x, y, yaw) == (float(row[f"{role}_x"]), float(row[f"{role}_y"]),
                               float(row[f"{role}_yaw"]))


@pytest.mark.parametrize("seed,episode", [(1, 0), (7, 3)])
def test_parallel_env_replays_trace(advat_bin, tmp_path, seed, episode):
    rows = trace(advat_bin, tmp_path, GRID, seed, episode)
    env = advat.parallel_env(GRID)
    env.reset(seed=seed, options={"episode": episode})
    for row in rows:
        actions = {"tracker": int(row["tracker_action"]), "target": int(row["target_action"])}
        _, r, term, trunc, infos = env.step(actions)
        same_step(row, infos["tracker"], (r["tracker"], r["target"]), term["tracker"],
                  trunc["tracker"], env)
    assert env.agents == []


@pytest.mark.parametrize("role", ["tracker", "target"])
def test_single_agent_env_policy_plays_as_in_trace(advat_bin, tmp_path, role):
    # The scenario policy of the other role chooses exactly the trace's actions.
    rows = trace(advat_bin, tmp_path, GRID, 4, 2)
    env = advat.single_agent_env(GRID, role=role)
    _, info = env.reset(seed=4, options={"episode": 2})
    other = "target" if role == "tracker" else "tracker"
    for row in rows:
        if role == "target":
            assert info["tracker_action"] == int(row["tracker_action"])
        _, reward, term, trunc, info = env.step(int(row[f"{role}_action"]))
        assert info["actions"][other] == int(row[f"{other}_action"])
        assert reward == float(row["r_tracker" if role == "tracker" else "r_target"])
        assert (term, trunc) == (bool(int(row["terminated"])), bool(int(row["truncated"])))
    assert term or trunc


def test_odeworld_replays_trace(advat_bin, tmp_path):
    over = ["episode.max_steps=12"]
    rows = trace(advat_bin, tmp_path, ODE, 2, 0, over)
    env = advat.parallel_env(ODE, over)
    env.reset(seed=2)
    for row in rows:
        actions = {"tracker": int(row["tracker_action"]), "target": int(row["target_action"])}
        _, r, term, trunc, infos = env.step(actions)
        same_step(row, infos["tracker"], (r["tracker"], r["target"]), term["tracker"],
                  trunc["tracker"], env)
    assert len(rows) == 12


def test_learned_tracker_aware_target_plays_as_in_trace(advat_bin, tmp_path):
    # A few A3C updates give a checkpoint with a tracker-aware target (AD-VAT's default);
    # sampled (not greedy) actions, so its random stream must also match the CLI's.
    run = tmp_path / "run"
    subprocess.run([advat_bin, "train", "configs/advat_2d.yaml", "--budget", "4", "--workers",
                    "1", "episode.max_steps=40", "validation.episodes=1", "validation.every=2",
                    "test.episodes=1", "--out", str(run)], check=True, capture_output=True)
    over = ["target.policy=a3c", f"target.checkpoint={run / 'best.ckpt'}", "target.greedy=false",
            "episode.max_steps=120"]
    rows = trace(advat_bin, tmp_path, GRID, 5, 1, over)
    env = advat.single_agent_env(GRID, "tracker", over)
    assert "tracker_aware: true" in env.resolved_yaml
    env.reset(seed=5, options={"episode": 1})
    targets = []
    for row in rows:
        _, reward, *_, info = env.step(int(row["tracker_action"]))
        targets.append(info["actions"]["target"])
        assert reward == float(row["r_tracker"])
    assert targets == [int(row["target_action"]) for row in rows]
    assert len(set(targets)) > 1  # sampled: not a constant policy
