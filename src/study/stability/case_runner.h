#pragma once
// The stability study's case runner: one case's runs (every seed replicate, each with its half-step
// rerun unless the case says otherwise) and its verdict, kept in the case's directory.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "study/stability/stability_spec.h"

namespace shaker {

/// The case's verdict record: the stored one (reclassified from the stored runs if the classifier
/// changed), or the case's runs (stored runs of the same input are reused) and their verdict,
/// written to dir/verdict.json.
nlohmann::json case_record(const StabilityCase& c, const std::filesystem::path& dir);

}  // namespace shaker
