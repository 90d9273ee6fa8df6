// What both agents saw during one episode, as PNG frames, plus the final top-down view and a
// contact sheet (`advat render --frames DIR`); works for any world whose observations are
// grey or RGB images, and for any other world that draws its views (World::render_view).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "advat/image.h"
#include "advat/match.h"

namespace advat::lab {

struct FrameOptions {
  std::string dir;        // empty: write no frames
  int every = 1;          // keep the observations of every N-th step
  int sheet_frames = 12;  // tracker|target pairs on the contact sheet
  int sheet_columns = 3;  // pairs per row of the contact sheet
};

// Whether observation_image() can draw a tensor of this shape: 1 (grey) or 3 (RGB planes)
// channels and at least 8 x 8 pixels.
bool is_image_shape(const Shape& s);

// A C x H x W observation as a picture: [lo, hi] maps to 0..255 (clamped), and the picture
// is enlarged by an integer factor (nearest neighbour) to at least min_width pixels wide.
// Throws advat::Error unless is_image_shape(s).
Image observation_image(const float* obs, const Shape& s, float lo, float hi, int min_width);

// Captures both agents' observations at reset and after every step whose index is a multiple
// of `every` (and always after the last step), then forwards the event to `next`.
// The frames are the observations themselves when both are images, else the world's views.
class FrameRecorder : public StepObserver {
 public:
  // Throws advat::Error if frames are asked for, an observation is not an image and the
  // world has no view.
  FrameRecorder(const FrameOptions& o, const WorldSpec& spec, StepObserver* next);
  void on_reset(const World& w) override;
  void on_step(const World& w, const Transition& tr) override;
  // Writes DIR/{tracker,target}_NNNN.png (NNNN: the step index the frame was observed
  // before; the last is the final observation), DIR/top_down.png (w as it is now) and
  // DIR/contact_sheet.png. Does nothing without a directory. Returns the frame pairs written.
  int write(const World& w) const;

 private:
  struct Frame {
    int t = 0;
    bool in_view = false;
    PerRole<std::vector<float>> obs;
    PerRole<Image> view;  // instead of obs when views_
  };
  void capture(const World& w, int t, bool in_view);
  PerRole<std::pair<float, float>> value_range() const;
  Image picture(const Frame& f, Role r, const PerRole<std::pair<float, float>>& range,
                int min_width) const;
  Image contact_sheet(const PerRole<std::pair<float, float>>& range) const;

  FrameOptions opt_;
  PerRole<Shape> shape_;
  bool views_ = false;
  StepObserver* next_;
  std::vector<Frame> frames_;
  int length_ = 0;  // steps played
};

}  // namespace advat::lab
