#pragma once
// The contact-model headline table: per scene point, each configuration's reading of the quantities
// that carry the paper's mechanism (convection direction and flux J at each wall, net side-wall drag,
// downward/upward impulse, the net split by flight/impact/rest, onsets while rising/falling), each
// shown as a difference from the paper's model (native/paper_linear) at the same point with the
// combined interval sqrt(h_a^2 + h_b^2) and a significance flag (✱: the interval excludes 0).

#include <string>
#include <vector>

#include "results/point_values.h"
#include "results/result_set.h"
#include "util/table.h"

namespace shaker::report {

struct HeadlineQuantity {
  Quantity q;
  bool direction = false;  ///< categorical: the convection direction at wall `wall`
  Wall wall = Wall::Left;
};

const std::vector<HeadlineQuantity>& headline_quantities();

struct ContactModelTables {
  std::vector<Table> per_point;  ///< one table per scene point that has runs
  std::string csv;               ///< contact_models.csv (long format: one row per point, config, quantity)
};

ContactModelTables contact_model_tables(const ResultSet& rs);

}  // namespace shaker::report
