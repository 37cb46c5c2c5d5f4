#pragma once
// The report's first table: per configuration and scene point, the wall-band flow at each wall
// (direction and strength) beside the side-wall drag that is supposed to drive it (net drag, the
// down/up impulse ratio, and the drag taken at impact and at rest with their edge sensitivity).
// It answers "does this contact model convect, which way, and does the Fig. 4 drag say so?".

#include <string>

#include "results/result_set.h"
#include "util/table.h"

namespace shaker::report {

struct AnswerTable {
  Table table;
  std::string csv;
  std::string note;
};

AnswerTable answer_table(const ResultSet& rs);

/// The points the answer (this table and the headline figure) covers: vertical side walls and the
/// default contact choices (SceneFacts). Leaning walls, the phase-gated friction and the
/// sensitivity variants have their own sections.
bool answer_point(const SceneFacts& f);

}  // namespace shaker::report
