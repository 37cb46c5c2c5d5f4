#pragma once
// Reading observables out of the records of one (configuration, scene point), combined over seeds.
// A missing block, {"applicable": false}, a null value or a missing interval are all "undefined"
// (NaN), never an error: a report over partial or older records still renders.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/combined.h"
#include "results/result_set.h"

namespace shaker::report {

/// A scalar observable: where its value, interval and cycle count sit in result.json.
struct Quantity {
  std::string id;        ///< short name used in CSV files
  std::string label;     ///< table label
  std::string unit;
  std::string value_ptr; ///< JSON pointer to the value
  std::string ci_ptr;    ///< JSON pointer to [lo, hi]
  std::string block;     ///< observable block (its "cycles" count the samples)
};

/// A value of an observable block by its path below the block (e.g. "net_by_window/impact"), with
/// the interval at ci95/<path>.
Quantity block_quantity(const std::string& block, const std::string& key);

/// One seed's reading of `q` (undefined when the block is not applicable or the value is null).
SeedSample sample_of(const nlohmann::json& result, const Quantity& q);

/// The seeds of (config, point) combined (combine_seeds).
Combined combined(const ResultSet& rs, int config, int point, const Quantity& q);
/// combined(q) in bed weights: divided by wall_shear.bed_weight_N of the point's first run
/// (undefined without it).
Combined combined_over_weight(const ResultSet& rs, int config, int point, const Quantity& q);

/// The observable block of a record, or nullptr when absent or not applicable.
const nlohmann::json* block_of(const nlohmann::json& result, const std::string& block);

enum class Wall { Left, Right };
const char* wall_name(Wall w);

/// A per-wall convection quantity ("J_per_cycle", "w_over_d", ...).
Quantity wall_quantity(Wall w, const std::string& key);

/// The convection direction at a wall over the seeds: the record's direction for one seed; for
/// several, that of the combined wall-band interval (docs/observables.md §4 rule applied to the
/// combined interval; records without a wall band: the combined J interval). "n/a" when no seed
/// has a convection block.
std::string combined_direction(const ResultSet& rs, int config, int point, Wall w);
/// "down 2/3" style tally of the seeds' own directions.
std::string direction_tally(const ResultSet& rs, int config, int point, Wall w);

/// A geometric per-wall quantity (w, h, J/(w/d)) that is meaningful only where the wall has a
/// located cell: combined over the seeds whose J_direction (v1 records: direction) at that wall is
/// not "none".
Combined cell_quantity(const ResultSet& rs, int config, int point, Wall w, const std::string& key);
/// The mean over the walls of cell_quantity (walls without a located cell in any seed left out).
Combined cell_quantity_wall_mean(const ResultSet& rs, int config, int point, const std::string& key);
/// The mean over both walls of a quantity defined regardless of direction (J_per_cycle).
Combined wall_mean(const ResultSet& rs, int config, int point, const std::string& key);

/// Seeds and cycles of a block at (config, point): the cycles summed over seeds that have the block.
std::pair<int, double> block_coverage(const ResultSet& rs, int config, int point, const std::string& block);

/// The measured bed depth H/d (convection.H_over_d, else settled_height_over_d), mean over seeds.
double measured_H_over_d(const ResultSet& rs, int config, int point);

/// A number at a JSON pointer, NaN when absent, null or not a number.
double number_at(const nlohmann::json& j, const std::string& pointer);

}  // namespace shaker::report
