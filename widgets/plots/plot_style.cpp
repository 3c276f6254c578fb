#include "plots/plot_style.h"

#include <qcustomplot.h>

namespace redlab::gui {

void styleAxis(QCPAxis* axis, const QString& label, int tickPoints) {
  QFont ticks = axis->tickLabelFont();
  ticks.setPointSize(tickPoints);
  axis->setTickLabelFont(ticks);
  QFont title = axis->labelFont();
  title.setPointSize(tickPoints + 1);
  axis->setLabelFont(title);
  axis->setLabel(label);
}

}  // namespace redlab::gui
