#include "report/stability_section.h"

#include <fstream>

#include "report/stability_map.h"
#include "util/spec_error.h"

namespace shaker::report {

std::vector<StabilityMap> stability_section(const ResultSet& rs, std::vector<OutputFile>& files) {
  std::vector<StabilityMap> out;
  for (std::size_t k = 0; k < rs.stability_maps.size(); ++k) {
    const auto& file = rs.stability_maps[k];
    nlohmann::json doc;
    try {
      std::ifstream in(file);
      doc = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw SpecError(file.string(), std::string("unreadable stability map: ") + e.what());
    }
    const nlohmann::json records = doc.value("cases", nlohmann::json::array());
    const std::string suffix = rs.stability_maps.size() > 1 ? "_" + std::to_string(k + 1) : "";
    StabilityMap m;
    m.notes.push_back("From `" + file.string() + "` (" + doc.value("spec", std::string("?")) + "): " +
                      stability_counts_text(records) + ".");
    if (doc.contains("description") && doc["description"].is_string()) m.notes.push_back(doc["description"].get<std::string>());
    m.notes.push_back("Classes: **refused** (rejected before running, naming the field and the allowed range; exit 2), "
                      "**stopped** (a runtime guard stopped the run; exit 3), **stable** (ran, every oracle passed), "
                      "**silently wrong** (ran reporting success, an oracle failed). The oracles do not use the backend's "
                      "guards: momentum closure, a brute-force overlap/escape/energy scan of saved frames, and a rerun at "
                      "half the step (docs/stability.md).");
    m.svg = stability_map_svg(records);
    m.svg_file = "stability_map" + suffix + ".svg";
    m.table = stability_table(records);
    files.push_back({m.svg_file, m.svg});
    files.push_back({"stability" + suffix + ".csv", stability_csv(records)});
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace shaker::report
