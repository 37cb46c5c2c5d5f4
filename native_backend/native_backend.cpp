#include "native_backend/native_backend.h"
#include <stdexcept>
namespace shaker {
std::unique_ptr<Backend> create_native_backend(const Scene&, int) { throw std::runtime_error("todo"); }
nlohmann::json describe_native(const Scene&) { return {}; }
std::vector<std::string> native_ignored_fields(const Scene&) { return {}; }
}
