#pragma once
// The verdict rules of docs/claims.md as code: one evaluator per claim id, each deciding one
// configuration from the combined (over seeds) readings of its scene points. docs/report.md
// states how each rule and resolution is read.

#include <map>
#include <string>
#include <vector>

#include "study/claims/claims.h"

namespace shaker::report {

struct ClaimContext {
  const ResultSet& rs;
  const ClaimRow& row;
  int config;
  std::vector<ClaimItem>& items;  ///< the elementary tests, appended by the evaluator
};

using ClaimEvaluator = ClaimResult (*)(ClaimContext&);

/// Evaluators by claim id.
const std::map<std::string, ClaimEvaluator>& claim_evaluators();

/// A claim's resolution: a number, relative (a fraction of a reference value, written "20 %") or
/// absolute (in the quantity's unit).
struct Resolution {
  double value = 0;
  bool relative = false;
  bool from_text = false;  ///< false: the evaluator's default was used
};
/// The first number of the resolution text; "%" after it makes it relative (a fraction).
Resolution parse_resolution(const std::string& text, double default_value, bool default_relative);

/// "within X ± Y" in a rule: the band [X - Y, X + Y]; false when absent.
bool parse_band(const std::string& rule, double& centre, double& half);

/// Summary of elementary verdicts: all reproduced -> reproduced, all not -> not reproduced, none ->
/// no data, any mixture -> inconclusive; the detail counts them (and shows the value of a single one).
ClaimResult aggregate(const std::vector<ClaimItem>& items, const std::string& what);

/// A claim that is a conjunction of its tests: any not reproduced -> not reproduced, all reproduced
/// -> reproduced, else inconclusive (the detail as for aggregate).
ClaimResult all_of(const std::vector<ClaimItem>& items, const std::string& what);

}  // namespace shaker::report
