#include "app/backend_table.h"

#include "box2d_backend/box2d_backend.h"
#include "native_backend/native_backend.h"
#include "util/spec_error.h"

namespace shaker {

const std::vector<BackendEntry>& backend_table() {
  static const std::vector<BackendEntry> table = {
      {"native", "soft-sphere DEM: the paper's contact model and the other models of the table",
       create_native_backend, describe_native, native_ignored_fields, native_used_fields},
      {"box2d", "Box2D 2.4.1: rigid circles, impulse-based contacts, kinematic container",
       create_box2d_backend, describe_box2d, box2d_ignored_fields, box2d_used_fields},
  };
  return table;
}

const BackendEntry& find_backend(const std::string& name, const std::string& path) {
  std::vector<std::string> names;
  for (const auto& b : backend_table()) {
    if (b.name == name) return b;
    names.push_back(b.name);
  }
  std::string hint = did_you_mean(name, names);
  throw SpecError(path, "unknown backend \"" + name + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                            " (allowed: native, box2d)");
}

}  // namespace shaker
