#include "panels/matrix_text_view.h"

#include <QFontDatabase>
#include <QLabel>

#include "redlab/text/matrix_text.h"

namespace redlab::gui {
namespace {

constexpr int kMatrixFontPoints = 12;
constexpr int kTitleFontPoints = 11;

}  // namespace

QString matrixTitleHtml(const LabelledMatrix& matrix) {
  QString title = "<b>" + QString::fromStdString(shownName(matrix)).toHtmlEscaped() + "</b>";
  if (!matrix.equation.empty())
    title += "&nbsp;&nbsp;(" +
             QString::fromStdString(equationReference(matrix.equation)).toHtmlEscaped() + ")";
  if (!matrix.note.empty())
    title += " <i>" + QString::fromStdString(matrix.note).toHtmlEscaped() + "</i>";
  return title;
}

QString matrixBodyText(const LabelledMatrix& matrix) {
  return QString::fromStdString(formatMatrixBody(shownValue(matrix)));
}

QLabel* newMatrixTitleLabel(QWidget* parent) {
  auto* title = new QLabel(parent);
  QFont titleFont = title->font();
  titleFont.setPointSize(kTitleFontPoints);
  title->setFont(titleFont);
  title->setWordWrap(true);
  return title;
}

QLabel* newMatrixBodyLabel(QWidget* parent) {
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSize(kMatrixFontPoints);
  auto* body = new QLabel(parent);
  body->setFont(mono);
  body->setTextInteractionFlags(Qt::TextSelectableByMouse);
  body->setContentsMargins(12, 0, 0, 8);
  return body;
}

void showMatrix(QLabel& title, QLabel& body, const LabelledMatrix& matrix) {
  title.setText(matrixTitleHtml(matrix));
  body.setText(matrixBodyText(matrix));
}

}  // namespace redlab::gui
