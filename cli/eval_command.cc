// `advat eval`: play episodes of scenarios (run_commands.cc).
#include <CLI/CLI.hpp>

#include "commands.h"

namespace advat::cli {

Command add_eval_command(CLI::App& app, Context&) {
  struct State {
    std::vector<std::string> words;
    EvalOptions o;
  };
  auto s = std::make_shared<State>();
  auto* ev = app.add_subcommand("eval", "play episodes and write eval.csv and summary.csv");
  ev->add_option("SCENARIO", s->words, "scenario files, then key.path=value overrides")->required();
  add_integer(ev, "--episodes,-n", s->o.episodes, "episodes per scenario", 1);
  add_integer(ev, "--seed", s->o.seed, "base seed; episode i uses a seed derived from (seed, i)",
              0);
  add_integer(ev, "--jobs,-j", s->o.jobs, "scenarios played at once (the results do not change)",
              1);
  ev->add_option("--out,-o", s->o.out, "output directory");
  add_integer(ev, "--videos", s->o.videos,
              "videos of each setting's first episode and its K best and K worst by AR, in "
              "OUT/videos/, listed in OUT/videos.csv",
              0);
  ev->add_option("--video-format", s->o.video_format, "with --videos: mp4 or gif")
      ->check(CLI::IsMember({"mp4", "gif"}));
  add_positive(ev, "--fps", s->o.fps, "with --videos: frames per second");
  return {ev, [s] {
            EvalOptions o = s->o;
            o.inputs = Inputs::split(s->words);
            return run_eval(o);
          }};
}

}  // namespace advat::cli
