// Small pieces shared by the NODE subcommands (`ildvs train`, `ildvs rollout`, `ildvs node-check`).
#pragma once

#include <string>
#include <vector>

#include "node/model.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::tools {

// data/demos/cup_train.csv → "cup" (the file's stem without a trailing "_train").
std::string task_name(const std::string& csv);

// "256,256" → {256, 256}; throws std::invalid_argument naming the option.
std::vector<int> parse_widths(const std::string& text, const std::string& option);
// "1,2,3" → values, exactly `count` finite numbers; throws std::invalid_argument naming the option.
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option);

// Prints one line per demonstration and the mean: final position and orientation error of its rollout.
void print_rollout_errors(const std::vector<node_train::RolloutError>& errors);

}  // namespace ildvs::tools
