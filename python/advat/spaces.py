"""Observation and action spaces: Gymnasium's Box, Discrete and MultiDiscrete when gymnasium
is installed, otherwise small stand-ins with the same fields (shape, dtype, low, high, n,
nvec, sample(), contains(), seed())."""

import numpy as np

try:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box, Discrete, MultiDiscrete  # noqa: F401

    HAVE_GYMNASIUM = True
except ImportError:
    HAVE_GYMNASIUM = False

    class Box:
        """A box of float32 values of a fixed shape, bounds included."""

        def __init__(self, low, high, shape, dtype=np.float32, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.low = np.full(self.shape, low, dtype=self.dtype)
            self.high = np.full(self.shape, high, dtype=self.dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)

        def sample(self):
            # Unbounded sides are sampled from a normal distribution, as Gymnasium does.
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            u = self.np_random.uniform(low, high, size=self.shape)
            u = np.where(np.isfinite(self.low) | np.isfinite(self.high), u,
                         self.np_random.normal(size=self.shape))
            return u.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Discrete:
        """The integers 0 .. n-1."""

        def __init__(self, n, seed=None):
            self.n = int(n)
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self.start = 0
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)

        def sample(self):
            return np.int64(self.np_random.integers(self.n))

        def contains(self, x):
            if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == ()
                                                    and np.issubdtype(x.dtype, np.integer)):
                return 0 <= int(x) < self.n
            return False

        __contains__ = contains

        def __repr__(self):
            return f"Discrete({self.n})"

    class MultiDiscrete:
        """Integer vectors whose element i is in 0 .. nvec[i]-1 (a vector env's actions)."""

        def __init__(self, nvec, seed=None):
            self.nvec = np.asarray(nvec, dtype=np.int64)
            self.shape = self.nvec.shape
            self.dtype = np.dtype(np.int64)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)

        def sample(self):
            return self.np_random.integers(self.nvec).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                    and bool(np.all(x >= 0)) and bool(np.all(x < self.nvec)))

        __contains__ = contains

        def __repr__(self):
            return f"MultiDiscrete({self.nvec.tolist()})"
