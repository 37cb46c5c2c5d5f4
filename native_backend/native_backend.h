#pragma once
// Entry points of the native soft-sphere DEM backend (the backend table's "native" row).

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "contact/contact_law.h"

namespace shaker {

std::unique_ptr<Backend> create_native_backend(const Scene& scene, int threads);
nlohmann::json describe_native(const Scene& scene);
std::vector<std::string> native_ignored_fields(const Scene& scene);
std::vector<std::string> native_used_fields(const Scene& scene);
/// Refuses (SpecError, exit 2) a time step above the stable bound unless scene.allow_unstable.
void check_native_time_step(const Scene& scene);
/// The same, with the contact law already resolved.
void check_native_time_step(const Scene& scene, const ResolvedContact& law);

}  // namespace shaker
