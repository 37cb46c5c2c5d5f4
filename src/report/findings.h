#pragma once
// The report's findings: three to five sentences written from the data, not by hand: which way the
// bed goes at the walls at the Table 1 scene per configuration, whether the side-wall drag agrees,
// how many of the paper's claims each model reproduces, and what the figures add (the leaning walls'
// stop angle).

#include <string>
#include <vector>

#include "report/figure.h"
#include "study/claims/claims.h"

namespace shaker::report {

std::vector<std::string> findings(const ResultSet& rs, const ClaimVerdicts& claims, const std::vector<Figure>& figures);

}  // namespace shaker::report
