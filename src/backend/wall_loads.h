#pragma once
// Loads the container walls exert on the particles during one step, as both backends report them.

#include <array>

namespace shaker {

enum class Wall { Floor = 0, Left = 1, Right = 2 };

struct WallLoad {
  double fx = 0, fy = 0;  ///< mean force of this wall ON the particles over the step (N), lab axes
  int contacts = 0;       ///< particle-wall contacts active at the end of the step
  int onsets = 0;         ///< contacts that began during the step
};

/// For the side walls the normal load is |fx| and the tangential (Fig. 4) load is fy, positive
/// upward on the bed; for the floor the normal load is fy.
struct WallLoads {
  std::array<WallLoad, 3> wall{};
  WallLoad& operator[](Wall w) { return wall[static_cast<int>(w)]; }
  const WallLoad& operator[](Wall w) const { return wall[static_cast<int>(w)]; }
  void clear() { wall = {}; }
};

}  // namespace shaker
