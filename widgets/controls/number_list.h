#pragma once
/// \file
/// Typed lists of numbers ("1, 1" or "0.1 0.1 0.1") for the weight fields: parsing with a
/// message that says what is wrong, and formatting that round-trips.

#include <QString>

#include <Eigen/Core>

namespace redlab::gui {

struct NumberListParse {
  Eigen::VectorXd values{};
  QString problem{};  ///< Empty when the text is a valid list.
};

/// Parses `size` finite numbers separated by commas or spaces; each must be > 0
/// (`strictlyPositive`) or >= 0, or may have any sign (`anySign`).
NumberListParse parseNumberList(const QString& text, int size, bool strictlyPositive,
                                bool anySign = false);

/// "1, 0.1, 0.1": shortest form of each number.
QString formatNumberList(const Eigen::VectorXd& values);

}  // namespace redlab::gui
