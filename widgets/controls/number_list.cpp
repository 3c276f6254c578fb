#include "controls/number_list.h"

#include <QRegularExpression>
#include <QStringList>

#include <cmath>

namespace redlab::gui {

NumberListParse parseNumberList(const QString& text, int size, bool strictlyPositive,
                                bool anySign) {
  NumberListParse result;
  const QStringList parts = text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  const QString bound = anySign ? "" : (strictlyPositive ? "> 0" : ">= 0");
  if (parts.size() != size) {
    result.problem = QString("needs %1 numbers %2 separated by commas, got %3")
                         .arg(size)
                         .arg(bound)
                         .arg(parts.size());
    return result;
  }
  result.values.resize(size);
  for (int i = 0; i < size; ++i) {
    bool ok = false;
    const double value = parts[i].toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
      result.problem = QString("entry %1 (\"%2\") is not a number").arg(i + 1).arg(parts[i]);
      return result;
    }
    if (!anySign && (strictlyPositive ? value <= 0.0 : value < 0.0)) {
      result.problem = QString("entry %1 is %2, it must be %3").arg(i + 1).arg(value).arg(bound);
      return result;
    }
    result.values[i] = value;
  }
  return result;
}

QString formatNumberList(const Eigen::VectorXd& values) {
  QStringList parts;
  for (int i = 0; i < values.size(); ++i)
    parts << QString::number(values[i], 'g', 6);
  return parts.join(", ");
}

}  // namespace redlab::gui
