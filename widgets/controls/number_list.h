#pragma once
/// \file
/// Typed lists of numbers ("1, 1" or "0.1, pi/12, 1e-3") for the weight fields: read by the
/// command line's list syntax (redlab/text/number_parsing.h) with its messages, checked for
/// their count and sign, and formatted so that they read back.

#include <QString>

#include <Eigen/Core>

namespace redlab::gui {

struct NumberListParse {
  Eigen::VectorXd values{};
  QString problem{};  ///< Empty when the text is a valid list.
};

/// Reads `size` numbers separated by commas (readNumberList() of the core); each must be > 0
/// (`strictlyPositive`) or >= 0, or may have any sign (`anySign`).
NumberListParse parseNumberList(const QString& text, int size, bool strictlyPositive,
                                bool anySign = false);

/// "1, 0.1, 0.1": each number by formatNumber() of the core (up to 6 significant digits), so
/// that the list reads back with parseNumberList().
QString formatNumberList(const Eigen::VectorXd& values);

}  // namespace redlab::gui
