"""A tiny numpy policy-gradient tracker against Ram in the 2D grid world: a linear softmax
policy over the one-hot egocentric view, trained with REINFORCE (normalised returns-to-go)
on a batch of C++ environments (advat.vector_env). Prints the mean reward per step and the
mean return of finished 100-step episodes as it goes; both rise within a minute.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pg_tracker.py [--seconds 60]
"""

import argparse
import os
import time

import numpy as np

import advat

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "scenarios", "grid_block_ram.yaml")


def softmax(z):
    z = z - z.max(axis=1, keepdims=True)
    e = np.exp(z)
    return e / e.sum(axis=1, keepdims=True)


def returns_to_go(rewards, dones, gamma):
    """rewards, dones: (T, N); the return of each step within its own episode."""
    g = np.zeros_like(rewards)
    running = np.zeros(rewards.shape[1])
    for t in range(len(rewards) - 1, -1, -1):
        running = rewards[t] + gamma * running * (1.0 - dones[t])
        g[t] = running
    return g


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=60.0)
    p.add_argument("--num-envs", type=int, default=32)
    p.add_argument("--horizon", type=int, default=40, help="steps per env per update")
    p.add_argument("--lr", type=float, default=10.0, help="large: the one-hot features are sparse")
    p.add_argument("--gamma", type=float, default=0.9)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()

    env = advat.vector_env(SCENARIO, a.num_envs, threads=1, role="tracker",
                           overrides=["world.encoding=onehot", "episode.max_steps=100"])
    n_actions = env.action_space("tracker").n
    n_features = int(np.prod(env.observation_space("tracker").shape)) + 1  # + bias
    rng = np.random.default_rng(a.seed)
    weights = np.zeros((n_features, n_actions))
    obs, _ = env.reset(seed=a.seed)

    start, last_print, update = time.time(), 0.0, 0
    window_rewards, window_returns = [], []
    print(f"{'seconds':>7} {'updates':>7} {'reward/step':>11} {'episode return':>14}")
    while time.time() - start < a.seconds:
        xs, acts, rews, dones = [], [], [], []
        for _ in range(a.horizon):
            x = np.concatenate([obs.reshape(a.num_envs, -1), np.ones((a.num_envs, 1))], axis=1)
            probs = softmax(x @ weights)
            action = (probs.cumsum(axis=1) > rng.random((a.num_envs, 1))).argmax(axis=1)
            obs, reward, terminated, truncated, info = env.step(action)
            done = terminated | truncated
            xs.append(x), acts.append(action), rews.append(reward.copy()), dones.append(done.copy())
            window_returns += list(info["episode_return"][done])
        rews, dones = np.array(rews), np.array(dones, dtype=float)
        g = returns_to_go(rews, dones, a.gamma).reshape(-1)
        adv = (g - g.mean()) / (g.std() + 1e-8)
        x = np.concatenate(xs)
        probs = softmax(x @ weights)
        onehot = np.eye(n_actions)[np.concatenate(acts)]
        weights += a.lr * x.T @ ((onehot - probs) * adv[:, None]) / len(adv)
        window_rewards.append(rews.mean())
        update += 1
        elapsed = time.time() - start
        if elapsed - last_print >= 5 or elapsed >= a.seconds:
            ret = f"{np.mean(window_returns):14.2f}" if window_returns else f"{'-':>14}"
            print(f"{elapsed:7.0f} {update:7d} {np.mean(window_rewards):11.3f} {ret}", flush=True)
            window_rewards, window_returns, last_print = [], [], elapsed


if __name__ == "__main__":
    main()
