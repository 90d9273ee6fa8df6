// Episodes as videos, for watching what the agents do (`advat render --video`, `advat eval
// --videos`): each frame shows the tracker's view | the target's view | the top-down map with
// both tracks so far, over a strip with the step, the tracker's reward and return, the
// distance and whether the target is in view. Views come through World::render_view (or the
// observation itself when it is a picture), so any world, in tree or not, is drawn.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/lab/video.h"
#include "advat/match.h"

namespace advat::lab {

// Writes one frame at reset and one after every step (steps + 1 frames) to a video file
// (video.h: .mp4 or .gif), then forwards the event to `next`.
class EpisodeVideo : public StepObserver {
 public:
  EpisodeVideo(std::string path, double fps, const EpisodeRules& rules,
               StepObserver* next = nullptr);
  void on_reset(const World& w) override;
  void on_step(const World& w, const Transition& tr) override;
  // Finishes the file; returns the frames written.
  int close() { return writer_.close(); }

 private:
  Image frame(const World& w, const Transition* tr) const;

  std::string path_;
  double fps_;
  EpisodeRules rules_;
  StepObserver* next_;
  VideoWriter writer_;
  PerRole<std::vector<Pose>> tracks_;
  double tracker_return_ = 0;
};

struct EpisodeVideoResult {
  EpisodeStats stats;
  int frames = 0;
};
// Plays episode `episode` of `advat eval --seed seed` of s on a match of its own (so exactly
// that episode of eval.csv) and writes it as a video to `path`.
EpisodeVideoResult write_episode_video(const Scenario& s, uint64_t seed, uint64_t episode,
                                       const std::string& path, double fps);

struct EvalVideoOptions {
  int best_worst = 0;  // K: the K best and the K worst episodes of each setting
  double fps = 10;
  std::string extension = ".mp4";  // or ".gif"
};
// The videos of an evaluation in out_dir (its eval.csv): for each setting (scenario and map
// kind) its first episode and its K best and K worst by AR, replayed from `scenarios` (found
// by scenario_label) into out_dir/videos/<setting>_ep<episode><extension> and listed in
// out_dir/videos.csv. Throws advat::Error if a replay's return is not eval.csv's. Returns the
// videos written.
int write_eval_videos(const std::vector<Scenario>& scenarios, uint64_t seed,
                      const std::string& out_dir, const EvalVideoOptions& o, std::ostream& log);

}  // namespace advat::lab
