#pragma once
/// \file
/// The window's non-blocking message boxes: window-modal through open(), never exec(), so the
/// live loop keeps its timing and a test can find a box by its object name, read it and close
/// it. Each deletes itself when closed.

#include <QMessageBox>
#include <QString>

class QWidget;

namespace redlab::gui {

/// A warning named `name` over `parent`, with `informative` under `text` when given.
QMessageBox* openWarning(QWidget& parent, const QString& name, const QString& title,
                         const QString& text, const QString& informative = QString());

/// A rich-text information box named `name` over `parent`; one of each name: asking again
/// raises the one that is open.
QMessageBox* openInformation(QWidget& parent, const QString& name, const QString& title,
                             const QString& text);

}  // namespace redlab::gui
