"""advat from Python: the tracker/target worlds, rewards and scripted opponents of the advat
toolkit as a PettingZoo-style parallel environment, a Gymnasium-style single-agent
environment and a batched vector environment stepped in C++ threads. See docs/python.md."""

from ._advat import Error, derive_seed, load_plugin
from .envs import ParallelEnv, SingleAgentEnv, VectorEnv
from .spaces import HAVE_GYMNASIUM, Box, Discrete

Error.__module__ = __name__  # shown as advat.Error in tracebacks

__all__ = ["Error", "load_plugin", "derive_seed", "parallel_env", "single_agent_env",
           "vector_env", "ParallelEnv", "SingleAgentEnv", "VectorEnv", "Box", "Discrete",
           "HAVE_GYMNASIUM"]


def parallel_env(scenario, overrides=(), render_mode="rgb_array"):
    """Both agents driven from Python (PettingZoo ParallelEnv API)."""
    return ParallelEnv(scenario, overrides, render_mode=render_mode)


def single_agent_env(scenario, role="tracker", overrides=(), render_mode="rgb_array"):
    """One learning agent (Gymnasium Env API); the other is played by its scenario policy."""
    return SingleAgentEnv(scenario, role, overrides, render_mode=render_mode)


def vector_env(scenario, num_envs, threads=None, overrides=(), role=None):
    """num_envs matches stepped in `threads` C++ threads (None: one per 128 envs, at most
    one per core) with auto-reset; role=None: both agents' actions from Python, else only
    that agent's."""
    return VectorEnv(scenario, num_envs, threads, overrides, role)
