#pragma once
// The paper's claims (docs/claims.md: a Markdown table `id | claim | rule | resolution`) and their
// verdicts per configuration: reproduced / not reproduced / inconclusive / no data (docs/report.md,
// "Claims"). The rules are implemented by evaluator functions keyed by claim id
// (claim_evaluators.h); an id without one gets "no evaluator".

#include <filesystem>
#include <string>
#include <vector>

#include "results/combined.h"
#include "results/result_set.h"
#include "util/table.h"

namespace shaker::report {

struct ClaimRow {
  std::string id, claim, rule, resolution;
};

struct ClaimsFile {
  bool found = false;
  std::filesystem::path path;
  std::vector<ClaimRow> rows;
  std::string error;  ///< set when the file exists but has no claims table
};

/// Parses the first Markdown table whose header has the columns id, claim, rule, resolution.
ClaimsFile parse_claims(const std::string& markdown);
ClaimsFile read_claims(const std::filesystem::path& file);

/// Where docs/claims.md is: $SHAKER_CLAIMS_FILE if set (even to a missing file: then "claims not
/// defined"), else docs/claims.md in the working directory or a parent of it, of an input, or of the
/// executable. Empty when none is found.
std::filesystem::path locate_claims(const std::vector<std::filesystem::path>& inputs);

/// Measured cycles per seed below which no claim gets a verdict (docs/claims.md: none uses fewer than 200).
inline constexpr int kMinVerdictCycles = 200;

enum class Verdict { Reproduced, NotReproduced, Inconclusive, NoData, NoEvaluator };
const char* verdict_text(Verdict v);

/// One elementary test behind a verdict (a point, a wall, a pair, a series), for claims.csv.
struct ClaimItem {
  std::string claim, config, point, item;
  Combined value;
  Verdict verdict = Verdict::NoData;
  std::string note;
  bool extension = false;  ///< a point other than the claim's named scene: reported, not deciding
};

struct ClaimResult {
  Verdict verdict = Verdict::NoData;
  std::string detail;
};

struct ClaimVerdicts {
  ClaimsFile file;
  std::vector<std::vector<ClaimResult>> by_claim;  ///< [claim row][configuration]
  std::vector<ClaimItem> items;
};

ClaimVerdicts evaluate_claims(const ResultSet& rs, const ClaimsFile& claims);

/// The claims table (id, claim, rule, resolution, a verdict column per configuration).
Table claims_table(const ResultSet& rs, const ClaimVerdicts& v);
/// claims.csv: every elementary test.
std::string claims_csv(const ClaimVerdicts& v);

}  // namespace shaker::report
