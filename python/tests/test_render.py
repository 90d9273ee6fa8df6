"""render(): the grid map as RGB with both agents drawn, the grid window and odeworld's
first-person view through the world's view hook."""

import shutil
import subprocess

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


def probe(path):
    """(frames, width, height) as ffprobe decodes them."""
    out = subprocess.run(
        ["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
         "stream=nb_read_frames,width,height", "-of", "default=noprint_wrappers=1", str(path)],
        check=True, capture_output=True, text=True).stdout
    fields = dict(line.split("=") for line in out.split())
    return int(fields["nb_read_frames"]), int(fields["width"]), int(fields["height"])


@pytest.mark.skipif(shutil.which("ffprobe") is None, reason="needs ffprobe (Debian ffmpeg)")
@pytest.mark.parametrize("ext", ["mp4", "gif"])
def test_write_video_of_an_episode(tmp_path, ext):
    env = advat.parallel_env(GRID, ["episode.max_steps=15"])
    env.reset(seed=1)
    frames = [env.render()]
    while env.agents:
        env.step({"tracker": 0, "target": 1})
        frames.append(env.render())
    h, w = frames[0].shape[:2]
    frames = [f[: h - h % 2, : w - w % 2] for f in frames]  # H.264 wants even sizes
    path = tmp_path / f"episode.{ext}"
    assert advat.write_video(frames, str(path), fps=5) == len(frames)
    assert probe(path) == (len(frames), w - w % 2, h - h % 2)


def test_write_video_errors(tmp_path):
    frame = np.zeros((20, 30, 3), np.uint8)
    with pytest.raises(ValueError, match="frame 1 is 10x30, frame 0 20x30"):
        advat.write_video([frame, frame[:10]], str(tmp_path / "a.gif"))
    with pytest.raises(ValueError, match="frame 0 has 2 dimensions"):
        advat.write_video([frame[:, :, 0]], str(tmp_path / "a.gif"))
    with pytest.raises(advat.Error, match="a.avi: unknown video format"):
        advat.write_video([frame], str(tmp_path / "a.avi"))
    assert not (tmp_path / "a.gif").exists()
