#include "controls/number_list.h"

#include <QStringList>

#include <utility>

#include "redlab/text/number_format.h"
#include "redlab/text/number_parsing.h"

namespace redlab::gui {

NumberListParse parseNumberList(const QString& text, int size, bool strictlyPositive,
                                bool anySign) {
  NumberListParse result;
  // The command line's list syntax and messages (number_parsing.h): "1, pi/2, 1e-3".
  NumberListReading reading = readNumberList(text.toStdString());
  if (!reading.ok()) {
    result.problem = QString::fromStdString(reading.problem);
    return result;
  }
  const QString bound = anySign ? "" : (strictlyPositive ? "> 0" : ">= 0");
  if (reading.values.size() != size) {
    result.problem = QString("needs %1 numbers %2 separated by commas, got %3")
                         .arg(size)
                         .arg(bound)
                         .arg(reading.values.size());
    return result;
  }
  for (int i = 0; i < size; ++i) {
    const double value = reading.values[i];
    if (!anySign && (strictlyPositive ? value <= 0.0 : value < 0.0)) {
      result.problem = QString("item %1 is %2, it must be %3")
                           .arg(i + 1)
                           .arg(QString::fromStdString(formatNumber(value)), bound);
      return result;
    }
  }
  result.values = std::move(reading.values);
  return result;
}

QString formatNumberList(const Eigen::VectorXd& values) {
  QStringList parts;
  for (int i = 0; i < values.size(); ++i)
    parts << QString::fromStdString(formatNumber(values[i]));
  return parts.join(", ");
}

}  // namespace redlab::gui
