#pragma once
// The verdict matrix of the report's first screen: one row per claim, one cell per configuration,
// a verdict word and mark in each (✓ reproduced, ✗ not reproduced, ? inconclusive, – no data), the
// rule's numbers in the cell's tooltip (HTML) and in the claims table further down.

#include <string>
#include <vector>

#include "study/claims/claims.h"

namespace shaker::report {

struct VerdictCell {
  Verdict verdict = Verdict::NoData;
  std::string detail;
};

struct VerdictMatrix {
  std::vector<std::string> configs;  ///< column labels
  std::vector<std::string> ids, claims;
  std::vector<std::vector<VerdictCell>> cells;  ///< [claim][configuration]
  bool empty() const { return ids.empty(); }
};

VerdictMatrix verdict_matrix(const ResultSet& rs, const ClaimVerdicts& v);

/// "✓", "✗", "?", "–" (no data or no evaluator).
const char* verdict_mark(Verdict v);
/// CSS class of a verdict cell: "v-yes", "v-no", "v-open", "v-none".
const char* verdict_class(Verdict v);

}  // namespace shaker::report
