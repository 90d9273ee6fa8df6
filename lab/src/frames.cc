#include "advat/lab/frames.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/picture.h"

namespace advat::lab {
namespace {

namespace fs = std::filesystem;

constexpr int kFrameMinWidth = 160;  // single frames: small observations are enlarged
constexpr int kThumbMinWidth = 80;   // contact sheet thumbnails
constexpr int kPad = 6, kGap = 2, kStrip = 3, kBar = 5;
constexpr Rgb kSheetBackground{32, 32, 32}, kBarBackground{80, 80, 80};
constexpr Rgb kInView{60, 200, 80}, kLost{220, 60, 50};

uint8_t to_byte(float v, float lo, float scale) {
  const double t = (double(v) - lo) * scale;
  if (!(t > 0)) return 0;  // also NaN
  return t >= 255 ? 255 : uint8_t(std::lround(t));
}

}  // namespace

bool is_image_shape(const Shape& s) { return (s.c == 1 || s.c == 3) && s.h >= 8 && s.w >= 8; }

Image observation_image(const float* obs, const Shape& s, float lo, float hi, int min_width) {
  if (!is_image_shape(s))
    throw Error(
        fmt::format("an observation of shape {}x{}x{} (C x H x W) is not a picture: "
                    "frames need 1 (grey) or 3 (RGB) channels and at least 8x8 pixels",
                    s.c, s.h, s.w));
  const int k = std::max(1, (min_width + s.w - 1) / s.w);
  const float scale = hi > lo ? 255.f / (hi - lo) : 0.f;
  const size_t plane = size_t(s.h) * s.w;
  Image img(s.w * k, s.h * k);
  for (int y = 0; y < s.h; ++y) {
    for (int x = 0; x < s.w; ++x) {
      const size_t i = size_t(y) * s.w + x;
      Rgb c;
      c.r = to_byte(obs[i], lo, scale);
      c.g = s.c == 3 ? to_byte(obs[plane + i], lo, scale) : c.r;
      c.b = s.c == 3 ? to_byte(obs[2 * plane + i], lo, scale) : c.r;
      img.fill_rect(x * k, y * k, k, k, c);
    }
  }
  return img;
}

FrameRecorder::FrameRecorder(const FrameOptions& o, const WorldSpec& spec, StepObserver* next)
    : opt_(o), shape_(spec.observation), next_(next) {
  if (opt_.dir.empty()) return;
  if (opt_.every < 1)
    throw Error(fmt::format("--every {}: expected a positive number of steps", opt_.every));
  for (Role r : kRoles) {
    if (is_image_shape(shape_[r])) continue;
    const auto drawn = [&](Role q) { return spec.view[q].width > 0 && spec.view[q].height > 0; };
    if (drawn(Role::kTracker) && drawn(Role::kTarget)) {
      views_ = true;
      return;
    }
    throw Error(
        fmt::format("--frames: world '{}' gives the {} a {}x{}x{} observation (C x H x W) and "
                    "draws no views; frames need 1 (grey) or 3 (RGB) channels and at least 8x8 "
                    "pixels, or a world with render_view",
                    spec.name, role_name(r), shape_[r].c, shape_[r].h, shape_[r].w));
  }
}

void FrameRecorder::capture(const World& w, int t, bool in_view) {
  Frame& f = frames_.emplace_back();
  f.t = t;
  f.in_view = in_view;
  for (Role r : kRoles) {
    if (views_) {
      f.view[r] = view_image(w, r);
      continue;
    }
    f.obs[r].resize(size_t(shape_[r].size()));
    w.observe(r, f.obs[r].data());
  }
}

Image FrameRecorder::picture(const Frame& f, Role r, const PerRole<std::pair<float, float>>& range,
                             int min_width) const {
  if (views_) return enlarged(f.view[r], min_width);
  return observation_image(f.obs[r].data(), shape_[r], range[r].first, range[r].second, min_width);
}

void FrameRecorder::on_reset(const World& w) {
  frames_.clear();
  length_ = 0;
  if (!opt_.dir.empty()) capture(w, 0, w.relation().in_view);
  if (next_) next_->on_reset(w);
}

void FrameRecorder::on_step(const World& w, const Transition& tr) {
  length_ = tr.t + 1;
  if (!opt_.dir.empty() && (tr.done() || length_ % opt_.every == 0))
    capture(w, length_, tr.relation.in_view);
  if (next_) next_->on_step(w, tr);
}

PerRole<std::pair<float, float>> FrameRecorder::value_range() const {
  PerRole<std::pair<float, float>> range;
  for (Role r : kRoles) {
    float lo = 0, hi = 0;
    bool first = true;
    for (const Frame& f : frames_) {
      for (float v : f.obs[r]) {
        if (!std::isfinite(v)) continue;
        lo = first ? v : std::min(lo, v);
        hi = first ? v : std::max(hi, v);
        first = false;
      }
    }
    // Images scaled to [-1, 1] (odeworld) keep that scale so frames compare across
    // episodes; anything else (e.g. the grid world's cell codes) spans the episode's range.
    constexpr float kEps = 1e-4f;
    if (lo >= -1 - kEps && hi <= 1 + kEps) lo = -1, hi = 1;
    if (hi <= lo) hi = lo + 1;
    range[r] = {lo, hi};
  }
  return range;
}

Image FrameRecorder::contact_sheet(const PerRole<std::pair<float, float>>& range) const {
  const int n = int(frames_.size());
  const int k = std::min(std::max(1, opt_.sheet_frames), n);
  const int cols = std::min(std::max(1, opt_.sheet_columns), k);
  const int rows = (k + cols - 1) / cols;
  auto thumb = [&](const Frame& f, Role r) { return picture(f, r, range, kThumbMinWidth); };
  const Image probe_tracker = thumb(frames_[0], Role::kTracker);
  const Image probe_target = thumb(frames_[0], Role::kTarget);
  const int cell_w = probe_tracker.width + kGap + probe_target.width;
  const int frame_h = std::max(probe_tracker.height, probe_target.height);
  const int cell_h = kStrip + frame_h + 1 + kBar;
  Image sheet(kPad + cols * (cell_w + kPad), kPad + rows * (cell_h + kPad), kSheetBackground);
  for (int i = 0; i < k; ++i) {
    // Evenly spaced over the captured frames, first and last included.
    const Frame& f = frames_[k == 1 ? 0 : (i * (n - 1) + (k - 1) / 2) / (k - 1)];
    const int x0 = kPad + (i % cols) * (cell_w + kPad), y0 = kPad + (i / cols) * (cell_h + kPad);
    const int x1 = x0 + probe_tracker.width + kGap;
    sheet.fill_rect(x0, y0, probe_tracker.width, kStrip, kAgentColor.tracker);
    sheet.fill_rect(x1, y0, probe_target.width, kStrip, kAgentColor.target);
    blit(sheet, thumb(f, Role::kTracker), x0, y0 + kStrip);
    blit(sheet, thumb(f, Role::kTarget), x1, y0 + kStrip);
    // Time bar: how far into the episode, green while the tracker sees the target.
    const int bar_y = y0 + kStrip + frame_h + 1;
    sheet.fill_rect(x0, bar_y, cell_w, kBar, kBarBackground);
    const int filled = int(std::lround(double(cell_w) * f.t / std::max(1, length_)));
    sheet.fill_rect(x0, bar_y, std::max(1, filled), kBar, f.in_view ? kInView : kLost);
  }
  return sheet;
}

int FrameRecorder::write(const World& w) const {
  if (opt_.dir.empty() || frames_.empty()) return 0;
  make_dirs(opt_.dir);
  const auto range = value_range();
  const fs::path dir(opt_.dir);
  for (const Frame& f : frames_) {
    for (Role r : kRoles) {
      write_png((dir / fmt::format("{}_{:04d}.png", role_name(r), f.t)).string(),
                picture(f, r, range, kFrameMinWidth));
    }
  }
  write_png((dir / "top_down.png").string(), w.top_down().image);
  write_png((dir / "contact_sheet.png").string(), contact_sheet(range));
  return int(frames_.size());
}

}  // namespace advat::lab
