#pragma once
/// \file
/// How a labelled matrix is shown in a panel: a title (the name in bold, the book's equation,
/// a note in italics) over its numbers in a fixed-width font, as the core's matrix text writes
/// them (redlab/text/matrix_text.h). The Matrices tab and an exercise's worked steps both show
/// matrices this way.

#include <QString>

#include "redlab/text/labelled_matrix.h"

class QLabel;
class QWidget;

namespace redlab::gui {

/// The title line of `matrix` as rich text.
QString matrixTitleHtml(const LabelledMatrix& matrix);
/// The numbers of `matrix` as plain text, one row a line.
QString matrixBodyText(const LabelledMatrix& matrix);
/// A label for a matrix's title (word-wrapped), owned by `parent`.
QLabel* newMatrixTitleLabel(QWidget* parent);
/// A label for a matrix's numbers (fixed-width, selectable), owned by `parent`.
QLabel* newMatrixBodyLabel(QWidget* parent);
/// Shows `matrix` in a pair of labels made by the two functions above.
void showMatrix(QLabel& title, QLabel& body, const LabelledMatrix& matrix);

}  // namespace redlab::gui
