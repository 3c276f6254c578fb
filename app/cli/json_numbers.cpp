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

OrderedJson jsonMatrix(const Eigen::MatrixXd& matrix) {
  OrderedJson rows = OrderedJson::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    OrderedJson row = OrderedJson::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
      row.push_back(jsonNumber(matrix(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace redlab::cli
