// Differences between two observation tables of the same shape: how far a
// new calibration moved the table, per true type.
#pragma once

#include <string>
#include <vector>

#include "tables/table_file.h"

namespace actsee::tables {

struct TypeDifference {
  std::string type_name;
  double max_abs = 0.0;   // max |a - b| over the type's rows and outcomes (t', not seen)
  double mean_abs = 0.0;  // mean |a - b| over the same entries
  double mean_kl = 0.0;   // mean over rows of KL(a || b), nats
  // max |a - b| of the rows' look concentrations
  double max_abs_concentration = 0.0;
  // max |a - b| of the confusable weights eps(t, theta), and the first theta
  // level where it is (-1: the same weights everywhere)
  double max_abs_confusable = 0.0;
  int confusable_theta = -1;
};

struct TableDifference {
  std::vector<TypeDifference> per_type;
  TypeDifference overall;  // type_name "all"
  // "yellow_blue theta 8": where overall.max_abs_confusable is ("": nowhere).
  std::string confusable_where;
  bool same_confusion_groups = true;
};

// Every row's outcomes are compared, "not seen" included, and its look
// concentration; every (type, theta)'s confusable weight, and the groups. The KL divergence
// floors b at 1e-9 so that it stays finite where b has a zero that a does
// not. @throws InputError when the dimensions, the type names or the cell
// schemes differ (the message says which, naming the tables a_name and
// b_name: `actsee tables compare` passes the two files).
TableDifference CompareTables(const ObservationTable& a, const ObservationTable& b,
                              const std::string& a_name = "A", const std::string& b_name = "B");

}  // namespace actsee::tables
