#pragma once
// The paper's reference configuration, named once: the native backend with the paper's contact
// model. It is the scene's default, and the report compares every other configuration against it.

#include <string>

namespace shaker {

inline constexpr const char* kReferenceBackend = "native";
inline constexpr const char* kReferenceContactModel = "paper_linear";

inline bool is_reference_configuration(const std::string& backend, const std::string& contact_model) {
  return backend == kReferenceBackend && contact_model == kReferenceContactModel;
}

}  // namespace shaker
