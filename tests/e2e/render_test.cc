// `advat render --frames` draws any world: from the observations when they are images, else
// through the world's view hook (World::render_view). `advat render --video` and `advat eval
// --videos` write episodes that decode to one frame per step and one at reset, and the eval
// videos are the very episodes of eval.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>

#include "advat/csv.h"
#include "csv_docs.h"
#include "e2e_support.h"
#ifdef ADVAT_HAVE_FFMPEG
#include <set>

#include "advat/lab/video_testing.h"
#endif

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;

// Width and height from a PNG's IHDR chunk, or {0, 0} if the file is not a PNG.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](size_t i) {
    return int(uint8_t(b[i])) << 24 | int(uint8_t(b[i + 1])) << 16 | int(uint8_t(b[i + 2])) << 8 |
           int(uint8_t(b[i + 3]));
  };
  return {be32(16), be32(20)};
}

Result render(const std::string& name, const std::string& overrides) {
  const fs::path out = scratch() / name;
  return run_advat("render scenarios/grid_block_nav.yaml --out " + (out / "map.png").string() +
                       " --frames " + (out / "frames").string() +
                       " --every 10 episode.max_steps=20 " + overrides,
                   scratch());
}

TEST(RenderFrames, ImageObservationsAreTheFrames) {
  const Result r = render("obs", "");
  ASSERT_EQ(r.code, 0) << r.err;
  // The 13 x 13 window of cell codes, enlarged 13 times to reach 160 pixels.
  EXPECT_EQ(png_size(scratch() / "obs" / "frames" / "tracker_0000.png"), std::make_pair(169, 169));
  EXPECT_GT(png_size(scratch() / "obs" / "frames" / "contact_sheet.png").first, 0);
}

TEST(RenderFrames, OtherWorldsAreDrawnThroughTheirViews) {
  // A 5 x 5 window is too small to be a picture: the world's own drawing of it is used,
  // 12 pixels per cell (60), enlarged 3 times to reach 160 pixels.
  const Result r = render("view", "world.view=5");
  ASSERT_EQ(r.code, 0) << r.err;
  int tracker_frames = 0;
  for (const auto& e : fs::directory_iterator(scratch() / "view" / "frames")) {
    const std::string f = e.path().filename().string();
    if (f.rfind("tracker_", 0) != 0 && f.rfind("target_", 0) != 0) continue;
    tracker_frames += f.rfind("tracker_", 0) == 0;
    EXPECT_EQ(png_size(e.path()), std::make_pair(180, 180)) << f;
  }
  EXPECT_GE(tracker_frames, 2) << "the reset and the last step at least";
  EXPECT_GT(png_size(scratch() / "view" / "frames" / "contact_sheet.png").first, 0);
  EXPECT_GT(png_size(scratch() / "view" / "frames" / "top_down.png").first, 0);
}

TEST(RenderVideo, AnUnknownFormatIsOneLineAndExit2) {
  const Result r =
      run_advat("render scenarios/grid_block_nav.yaml episode.max_steps=5 --out " +
                    (scratch() / "x.png").string() + " --video " + (scratch() / "x.avi").string(),
                scratch());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("x.avi: unknown video format '.avi'; expected .mp4 or .gif"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

#ifdef ADVAT_HAVE_FFMPEG
// The steps of the episode `advat render` printed ("20 steps, AR ...").
int printed_steps(const Result& r) {
  return std::atoi(r.out.substr(r.out.rfind('\n', r.out.find(" steps, AR")) + 1).c_str());
}

// Frames decoded = steps + 1, of one even size, changing over the episode.
void expect_episode_video(const fs::path& p, int steps) {
  const advat::lab::DecodedVideo d = advat::lab::decode_video(p.string());
  EXPECT_EQ(int(d.frame_hashes.size()), steps + 1) << p;
  EXPECT_GT(d.width, 100);
  EXPECT_GT(d.height, 100);
  EXPECT_EQ(d.width % 2, 0);
  EXPECT_EQ(d.height % 2, 0);
  EXPECT_GT(std::set<uint64_t>(d.frame_hashes.begin(), d.frame_hashes.end()).size(),
            size_t(steps / 2))
      << "the step counter alone changes every frame";
  EXPECT_NE(d.frame_hashes.front(), d.frame_hashes.back());
}

// The video in a folder of its own that render creates.
Result render_video(const std::string& scenario, const std::string& file, int max_steps) {
  return run_advat("render " + scenario + " --out " + (scratch() / (file + ".png")).string() +
                       " --video " + (scratch() / "videos" / file).string() +
                       " episode.max_steps=" + std::to_string(max_steps),
                   scratch());
}

TEST(RenderVideo, GridEpisodeAsMp4AndGif) {
  for (const char* file : {"grid.mp4", "grid.gif"}) {
    const Result r = render_video("scenarios/grid_block_nav.yaml", file, 20);
    ASSERT_EQ(r.code, 0) << r.err;
    const int steps = printed_steps(r);
    EXPECT_GT(steps, 1) << r.out;
    EXPECT_NE(r.out.find("wrote " + std::to_string(steps + 1) + " frames"), std::string::npos)
        << r.out;
    expect_episode_video(scratch() / "videos" / file, steps);
  }
}

TEST(RenderVideo, ThreeDEpisodeThroughTheViewHook) {
  const Result r = render_video("scenarios/ode_dr_room.yaml", "room.mp4", 6);
  ASSERT_EQ(r.code, 0) << r.err;
  const int steps = printed_steps(r);
  EXPECT_GT(steps, 1) << r.out;
  expect_episode_video(scratch() / "videos" / "room.mp4", steps);
}

TEST(EvalVideos, TheFirstBestAndWorstEpisodesAreThoseOfEvalCsv) {
  const fs::path out = scratch() / "eval";
  const Result r = run_advat("eval scenarios/grid_block_nav.yaml -n 6 --seed 3 --videos 1 --out " +
                                 out.string() + " episode.max_steps=40",
                             scratch());
  ASSERT_EQ(r.code, 0) << r.err;
  const advat::CsvTable eval((out / "eval.csv").string()), videos((out / "videos.csv").string());
  advat::testing::expect_documented_header("videos.csv", videos.header());
  const size_t ep = eval.column("episode", ""), ar = eval.column("ar", ""),
               el = eval.column("el", "");
  std::vector<double> returns;
  for (size_t i = 1; i < eval.size(); ++i) returns.push_back(eval.number(i, ar));
  const double best = *std::max_element(returns.begin(), returns.end());
  const double worst = *std::min_element(returns.begin(), returns.end());
  std::set<std::string> ranks;
  ASSERT_GE(videos.size(), 3u);  // the header, the first episode and at least one more
  for (size_t v = 1; v < videos.size(); ++v) {
    const std::string rank = videos.field(v, videos.column("rank", ""));
    ranks.insert(rank);
    const long long e = videos.integer(v, videos.column("episode", ""));
    ASSERT_GE(e, 0);
    ASSERT_LT(size_t(e + 1), eval.size());
    const size_t row = size_t(e + 1);
    ASSERT_EQ(eval.integer(row, ep), e);
    // The replay's own return and length, not copied from eval.csv.
    EXPECT_EQ(videos.field(v, videos.column("ar", "")), eval.field(row, ar)) << rank;
    EXPECT_EQ(videos.field(v, videos.column("el", "")), eval.field(row, el)) << rank;
    if (rank == "first") {
      EXPECT_EQ(e, 0);
    } else if (rank == "best1") {
      EXPECT_EQ(eval.number(row, ar), best);
    } else {
      EXPECT_EQ(rank, "worst1");
      EXPECT_EQ(eval.number(row, ar), worst);
    }
    const fs::path file = out / videos.field(v, videos.column("file", ""));
    expect_episode_video(file, int(eval.integer(row, el)));
  }
  EXPECT_TRUE(ranks.count("first"));
  EXPECT_TRUE(best == worst || (ranks.count("best1") || ranks.count("worst1")));
}
#else
// A build without FFmpeg (-DADVAT_WITH_VIDEO=OFF, or the libraries missing) says so before
// playing anything.
TEST(RenderVideo, WithoutVideoSupportIsOneLineAndExit2) {
  const Result r =
      run_advat("render scenarios/grid_block_nav.yaml --out " + (scratch() / "x.png").string() +
                    " --video " + (scratch() / "x.mp4").string(),
                scratch());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("x.mp4: advat was built without video support for .mp4"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / "x.png"));
  const Result e = run_advat(
      "eval scenarios/grid_block_nav.yaml -n 1 --videos 1 --out " + (scratch() / "eval").string(),
      scratch());
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("--videos: built without video support for .mp4"), std::string::npos)
      << e.err;
  EXPECT_FALSE(fs::exists(scratch() / "eval"));
}
#endif

}  // namespace
