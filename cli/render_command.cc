// `advat trace` and `advat render`: one episode of `advat eval`, replayed (run_commands.cc,
// advat/lab/frames.h).
#include <CLI/CLI.hpp>

#include "commands.h"

namespace advat::cli {
namespace {

struct EpisodeState {
  std::vector<std::string> words;
  EpisodeOptions o;
  RenderOptions render;
};

CLI::App* add_episode(CLI::App& app, const char* name, const char* help, EpisodeState& s,
                      const char* out_help) {
  auto* sub = app.add_subcommand(name, help);
  sub->add_option("SCENARIO", s.words, "scenario files, then key.path=value overrides")->required();
  add_integer(sub, "--seed", s.o.seed, "base seed, as in eval", 0);
  add_integer(sub, "--episode", s.o.episode, "which episode of `eval --seed` to replay", 0);
  sub->add_option("--out,-o", s.o.out, out_help);
  return sub;
}

}  // namespace

Command add_trace_command(CLI::App& app, Context&) {
  auto s = std::make_shared<EpisodeState>();
  s->o.out = "runs/trace";
  auto* tr = add_episode(app, "trace", "play one episode and write steps.csv and map.png", *s,
                         "output directory");
  return {tr, [s] {
            EpisodeOptions o = s->o;
            o.inputs = Inputs::split(s->words);
            return run_trace(o);
          }};
}

Command add_render_command(CLI::App& app, Context&) {
  auto s = std::make_shared<EpisodeState>();
  s->o.out = "runs/render.png";
  auto* rd = add_episode(app, "render", "draw one episode's map and trajectories as PNG", *s,
                         "output PNG file");
  rd->add_option("--frames", s->render.frames.dir,
                 "also write both agents' first-person views, the final top-down view and a "
                 "contact sheet as PNGs into this directory")
      ->type_name("DIR");
  add_integer(rd, "--every", s->render.frames.every, "with --frames: the views of every N-th step",
              1);
  rd->add_option("--video", s->render.video,
                 "also write the episode as a video (.mp4 or .gif): both agents' views, the map "
                 "with both tracks, and the step, reward, distance and whether the target is seen")
      ->type_name("FILE");
  add_positive(rd, "--fps", s->render.fps, "with --video: frames per second");
  return {rd, [s] {
            EpisodeOptions o = s->o;
            o.inputs = Inputs::split(s->words);
            return run_render(o, s->render);
          }};
}

}  // namespace advat::cli
