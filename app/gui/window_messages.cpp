#include "window_messages.h"

#include <QWidget>

namespace redlab::gui {

QMessageBox* openWarning(QWidget& parent, const QString& name, const QString& title,
                         const QString& text, const QString& informative) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, &parent);
  box->setObjectName(name);
  if (!informative.isEmpty())
    box->setInformativeText(informative);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  return box;
}

QMessageBox* openInformation(QWidget& parent, const QString& name, const QString& title,
                             const QString& text) {
  for (QMessageBox* open : parent.findChildren<QMessageBox*>(name)) {
    if (open->isVisible()) {
      open->raise();
      return open;
    }
  }
  auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Close, &parent);
  box->setObjectName(name);
  box->setTextFormat(Qt::RichText);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  return box;
}

}  // namespace redlab::gui
