"""advat from Python: the tracker/target worlds, rewards and scripted opponents of the advat
toolkit as a PettingZoo-style parallel environment, a Gymnasium-style single-agent
environment and a batched vector environment stepped in C++ threads; the experiment layer
(experiment, exploit, crossplay, nash, tune, population, combine, load_results) as the
program runs it; advat.results reads and plots the CSV files of run directories. See
docs/python.md."""

import importlib

# The environments need the compiled extension _advat; advat.results (plots) must not, so
# the names below are imported on first use: `import advat.results` works with the pure-
# Python half alone (the source tree's python/ folder, or <prefix>/lib/advat/python).
_LAZY = {"Error": "._advat", "derive_seed": "._advat", "load_plugin": "._advat",
         "ParallelEnv": ".envs", "SingleAgentEnv": ".envs", "VectorEnv": ".envs",
         "HAVE_GYMNASIUM": ".spaces", "Box": ".spaces", "Discrete": ".spaces",
         "TrainingStopped": "._advat", "experiment": ".lab", "exploit": ".lab",
         "crossplay": ".lab", "nash": ".lab", "tune": ".lab", "population": ".lab",
         "combine": ".lab",
         "load_results": ".lab", "find_program": ".lab"}

__all__ = ["Error", "load_plugin", "derive_seed", "parallel_env", "single_agent_env",
           "vector_env", "ParallelEnv", "SingleAgentEnv", "VectorEnv", "Box", "Discrete",
           "HAVE_GYMNASIUM", "TrainingStopped", "experiment", "exploit", "crossplay", "nash",
           "tune", "population", "combine", "load_results", "find_program"]


def __getattr__(name):
    if name not in _LAZY:
        raise AttributeError(f"module 'advat' has no attribute '{name}'")
    value = getattr(importlib.import_module(_LAZY[name], __name__), name)
    if name in ("Error", "TrainingStopped"):
        value.__module__ = __name__  # shown as advat.Error in tracebacks (envs.py does too)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))


def parallel_env(scenario, overrides=(), render_mode="rgb_array"):
    """Both agents driven from Python (PettingZoo ParallelEnv API)."""
    from .envs import ParallelEnv

    return ParallelEnv(scenario, overrides, render_mode=render_mode)


def single_agent_env(scenario, role="tracker", overrides=(), render_mode="rgb_array"):
    """One learning agent (Gymnasium Env API); the other is played by its scenario policy."""
    from .envs import SingleAgentEnv

    return SingleAgentEnv(scenario, role, overrides, render_mode=render_mode)


def vector_env(scenario, num_envs, threads=None, overrides=(), role=None):
    """num_envs matches stepped in `threads` C++ threads (None: one per 128 envs, at most
    one per core) with auto-reset; role=None: both agents' actions from Python, else only
    that agent's."""
    from .envs import VectorEnv

    return VectorEnv(scenario, num_envs, threads, overrides, role)
