// Small value types shared by every part of the game: roles, poses, the tracker-centric
// relation of paper section 3.2, joint actions and rewards, tensor shapes.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace advat {

// Agent 1 is the tracker, agent 2 the target (paper section 3.1).
enum class Role : int { kTracker = 0, kTarget = 1 };
inline constexpr int kNumRoles = 2;
inline constexpr std::array<Role, kNumRoles> kRoles = {Role::kTracker, Role::kTarget};

inline int index(Role r) { return static_cast<int>(r); }
inline const char* role_name(Role r) { return r == Role::kTracker ? "tracker" : "target"; }
inline Role other(Role r) { return r == Role::kTracker ? Role::kTarget : Role::kTracker; }

// Observation tensor shape, channels x height x width, float32 row-major.
struct Shape {
  int c = 0, h = 0, w = 0;
  int size() const { return c * h * w; }
  friend bool operator==(const Shape&, const Shape&) = default;
};

// A world position in world units (cells in 2D, metres in 3D) and a heading in degrees,
// counter-clockwise from the world's +x axis (2D worlds report 0).
struct Pose {
  double x = 0, y = 0, yaw_deg = 0;
};

// The target in the tracker's polar frame: rho is the distance, theta the angle in degrees
// relative to the tracker's front in (-180, 180], in_view whether the tracker can see it.
struct Relation {
  double rho = 0, theta = 0;
  bool in_view = false;
};

template <typename T>
struct PerRole {
  T tracker{}, target{};
  T& operator[](Role r) { return r == Role::kTracker ? tracker : target; }
  const T& operator[](Role r) const { return r == Role::kTracker ? tracker : target; }
};

using JointAction = PerRole<int>;
using JointReward = PerRole<double>;

}  // namespace advat
