#pragma once
// A sweep point's id is the name of its run directory under --out, so it must be one safe path
// component whatever the swept values are: only [A-Za-z0-9._=,+-] (every other byte becomes "_"),
// at most kMaxPointIdLength bytes. An id that had to be changed or cut ends in "-" and 8 hex digits
// of a hash of the full text, so that two points never share a directory. Ids made only of allowed
// characters and short enough are kept as they are (the committed results' directory names).

#include <cstddef>
#include <string>

namespace shaker {

inline constexpr std::size_t kMaxPointIdLength = 100;

/// The directory-safe id of a point whose readable label is `label` (e.g. "003_gamma=1.5_s2").
std::string safe_point_id(const std::string& label);

}  // namespace shaker
