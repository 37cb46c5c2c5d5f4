#pragma once
// Values far outside granular practice that are legal but most likely a mistake (a diameter in
// millimetres given as metres, an amplitude that makes the bed a gas): warnings, not errors, each
// naming the field and the likely slip. `validate` prints them first; `run` prints them on stderr.

#include <string>
#include <vector>

#include "scene/scene.h"

namespace shaker {

struct PlausibilityWarning {
  std::string field;    ///< dotted spec path ("particles.diameter")
  std::string message;  ///< what is odd and the likely mistake
};

std::vector<PlausibilityWarning> plausibility_warnings(const Scene& scene);

}  // namespace shaker
