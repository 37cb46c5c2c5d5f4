#pragma once
// THE list of backends, chosen by name (--backend, or "backend" in the spec).

#include <vector>

#include "backend/backend.h"

namespace shaker {

const std::vector<BackendEntry>& backend_table();
/// Throws SpecError(path) with a did-you-mean for an unknown name.
const BackendEntry& find_backend(const std::string& name, const std::string& path);

}  // namespace shaker
