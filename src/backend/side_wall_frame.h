#pragma once
// The side walls' frames (scene/side_wall_frame.h) for the walls as the backends name them, and a
// wall load's components along and normal to its wall.

#include "backend/wall_loads.h"
#include "scene/side_wall_frame.h"

namespace shaker {

inline SideWallFrame side_wall_frame(const ContainerSpec& c, Wall w) { return side_wall_frame(c, w == Wall::Left); }
inline double along(const SideWallFrame& f, const WallLoad& l) { return f.along(l.fx, l.fy); }
inline double normal(const SideWallFrame& f, const WallLoad& l) { return f.normal(l.fx, l.fy); }

}  // namespace shaker
