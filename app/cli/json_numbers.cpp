#include "cli/json_numbers.h"

#include <cmath>

namespace redlab::cli {

OrderedJson jsonNumber(double value) {
  return std::isfinite(value) ? OrderedJson(value) : OrderedJson(nullptr);
}

OrderedJson jsonVector(const Eigen::VectorXd& values) {
  OrderedJson list = OrderedJson::array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    list.push_back(jsonNumber(values[i]));
  return list;
}

}  // namespace redlab::cli
