#include "box2d_backend/box2d_backend.h"

#include <stdexcept>

namespace shaker {

std::unique_ptr<Backend> create_box2d_backend(const Scene&, int) {
  throw std::runtime_error("box2d backend: not built yet");
}
nlohmann::json describe_box2d(const Scene&) { return {}; }
std::vector<std::string> box2d_ignored_fields(const Scene&) { return {}; }

}  // namespace shaker
