"""render(): the grid map as RGB with both agents drawn, the grid window and odeworld's
first-person view through the world's view hook."""

import numpy as np
import pytest

import advat
from conftest import GRID, ODE


def has_color(img, rgb):
    return bool(np.any(np.all(img == np.array(rgb, np.uint8), axis=-1)))


def test_grid_top_down():
    env = advat.parallel_env(GRID)
    env.reset(seed=1)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[0] >= 80 and img.shape[1] >= 80  # at least a pixel per cell of 80x80
    assert has_color(img, (30, 90, 220)) and has_color(img, (230, 60, 30))
    assert advat.parallel_env(GRID, render_mode=None).render() is None


def test_grid_view_is_the_window():
    env = advat.parallel_env(GRID)
    env.reset(seed=1)
    view = env.render("tracker")
    side = env.spec_dict["tracker"]["observation_shape"][1] * 12
    assert view.shape == (side, side, 3) == env.spec_dict["tracker"]["view_shape"]
    centre = view[side // 2, side // 2]
    assert tuple(centre) == (30, 90, 220)  # the observer, in the middle of its window
    assert tuple(env.render("target")[side // 2, side // 2]) == (230, 60, 30)


def test_odeworld_reset_step_render():
    env = advat.parallel_env(ODE, ["episode.max_steps=5"])
    obs, _ = env.reset(seed=1)
    assert obs["tracker"].shape == env.observation_space("tracker").shape
    obs, *_ = env.step({"tracker": 0, "target": 6})
    assert float(obs["tracker"].std()) > 0  # a rendered picture, not a blank
    view = env.render()
    assert view.dtype == np.uint8 and view.shape[2] == 3 and view.std() > 0
    target_view = env.render("target")
    assert target_view.shape == view.shape and not np.array_equal(target_view, view)
    top = env.render("top_down")
    assert top.ndim == 3 and has_color(top, (30, 90, 220))
