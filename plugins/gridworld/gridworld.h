// The paper's 2D world (section 4.1): a tracker and a target on an 80 x 80 block or maze
// map, each seeing a 13 x 13 window of cell codes centred on itself. Registered as
// "gridworld"; knobs in plugins/gridworld/README.md.
//
// Coordinates: a pose is the cell's (column, row) as doubles, yaw 0. The occupancy grid
// has origin (-0.5, -0.5), so a cell's centre is exactly its pose:
// occupancy().cell_of(pose.x, pose.y) is the agent's cell and
// action_toward(r, occupancy().center_x(c), occupancy().center_y(c)) aims at cell c.
#pragma once

#include <string>
#include <vector>

#include "advat/params.h"
#include "advat/world.h"
#include "gridworld/maps.h"

namespace advat::gridworld {

// Cell codes of the paper. Where both agents share a cell the raw observation shows their sum
// (6) by default, or only the observer's own code (SharedCell::kOwn, reference code).
inline constexpr float kCodeFree = 0, kCodeObstacle = 1, kCodeTracker = 2, kCodeTarget = 4;

// Moves in action-index order; the fifth, "stay", exists only with noop = true.
enum GridAction : int { kUp = 0, kDown = 1, kLeft = 2, kRight = 3, kStay = 4 };

struct GridWorldConfig {
  enum class MapKind { kBlock, kMaze };
  // kPaper: the target starts on a free cell of the 3 x 3 block around the tracker, not on
  // the tracker's own cell (unless all 8 neighbours are obstacles). kCode: on a free cell of
  // the 2 x 2 block {x, x+1} x {y, y+1}, which includes the tracker's cell.
  enum class StartRule { kPaper, kCode };
  // kRaw: 1 channel of summed cell codes (reference code). kOnehot: 3 channels
  // obstacle / tracker / target, each 0 or 1.
  enum class Encoding { kRaw, kOnehot };
  // What an agent sees on its own cell when the other agent stands there too. kSum: both
  // (codes added, 6; both onehot channels). kOwn: only itself, the other agent is hidden
  // (reference code: the observer's code overwrites the cell).
  enum class SharedCell { kSum, kOwn };

  MapKind map = MapKind::kBlock;
  int size = 80;                  // interior side of a block map; maze side is (size/2)*2+1
  double block_ratio_max = 0.15;  // r ~ U(0, block_ratio_max) at every reset
  double maze_ratio_max = 0.03;   // r ~ U(0, maze_ratio_max) at every reset
  double fixed_ratio = -1;        // >= 0: use this r at every reset ("v1": 0.05 / 0.02)
  StartRule start = StartRule::kPaper;
  int view = 13;  // odd window side
  Encoding encoding = Encoding::kRaw;
  SharedCell shared_cell = SharedCell::kSum;
  bool noop = false;  // adds action 4 "stay" for both agents

  static ParamSpecs specs();
  // Throws advat::Error on values the specs cannot express (even view, bad fixed_ratio).
  static GridWorldConfig from(const Params& p);
  void validate() const;
};

class GridWorld final : public World {
 public:
  explicit GridWorld(const GridWorldConfig& cfg = {});

  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override;
  Relation relation() const override;
  const Occupancy& occupancy() const override { return occupancy_; }
  int action_toward(Role r, double x, double y) const override;

  void reset(Rng& rng) override;
  void step(const JointAction& a) override;
  void observe(Role r, float* out) const override;
  std::string map_kind() const override;
  TopDown top_down() const override;
  // The egocentric window as colours (free, obstacle, tracker, target), 12 pixels per cell.
  void render_view(Role r, uint8_t* rgb) const override;

  // Installs a hand-made map (border optional: off-map cells are obstacles) and puts the
  // agents on the given free cells; for tests and custom experiments. The next reset()
  // generates a map again. Throws advat::Error if a cell is off-map or an obstacle, or the
  // map is empty.
  void set_state(const GridMap& map, Cell tracker, Cell target);

  const GridMap& map() const { return map_; }
  const GridWorldConfig& config() const { return cfg_; }
  // The obstacle ratio r the current map was generated with (-1 after set_state).
  double ratio() const { return ratio_; }
  Cell cell(Role r) const { return pos_[r]; }

 private:
  void install_map();  // rebuilds padded_ and occupancy_ from map_
  void place_agents(Rng& rng);
  void move(Role r, int action);
  bool blocked_at(int x, int y) const { return padded_[index_padded(x, y)] != 0.f; }
  size_t index_padded(int x, int y) const { return size_t(y + pad_) * padded_w_ + (x + pad_); }

  GridWorldConfig cfg_;
  WorldSpec spec_;
  int half_ = 6;  // view / 2
  GridMap map_;
  double ratio_ = -1;
  PerRole<Cell> pos_;
  Occupancy occupancy_;
  // The map with pad_ >= half_ extra obstacle cells on every side, as floats, so that a
  // window is a plain copy of `view` rows and moves need no bounds checks.
  std::vector<float> padded_;
  int pad_ = 6, padded_w_ = 0;
  std::vector<int> scratch_;  // generator and start-cell scratch, reused across resets
};

}  // namespace advat::gridworld
