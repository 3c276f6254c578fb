#pragma once
/// \file
/// Colours and sizes of the canvas: the Okabe-Ito palette (safe for the common colour-vision
/// deficiencies) and line widths readable on a projector.

#include <QColor>

#include <vector>

#include "redlab/scenario/lesson.h"

namespace redlab::gui::style {

inline const QColor kBlack{0, 0, 0};
inline const QColor kOrange{230, 159, 0};
inline const QColor kSkyBlue{86, 180, 233};
inline const QColor kGreen{0, 158, 115};
inline const QColor kYellow{240, 228, 66};
inline const QColor kBlue{0, 114, 178};
inline const QColor kVermillion{213, 94, 0};
inline const QColor kPurple{204, 121, 167};
/// A darker yellow for limit buffers at zero weight: plain yellow vanishes on white.
inline const QColor kBuffer{204, 170, 0};
inline const QColor kGrid{228, 228, 228};
inline const QColor kGridMajor{200, 200, 200};
inline const QColor kBackground{252, 252, 250};
inline const QColor kObstacleBody{150, 150, 150};
/// A lesson's highlight: a wide translucent amber halo with a dark orange rim, which reads on
/// a washed-out projector image and is not one of the scene's own colours at full strength.
inline const QColor kHighlightHalo{255, 190, 0, 120};
inline const QColor kHighlightRim{200, 80, 0};

/// Compare mode: colour and line style of ghost arm `index` (distinct from the scene's blue).
inline QColor ghostColour(int index) {
  static const QColor colours[] = {kOrange, kPurple, kSkyBlue, kGreen};
  return colours[index % 4];
}
inline Qt::PenStyle ghostLine(int index) {
  static const Qt::PenStyle lines[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine,
                                       Qt::DashDotDotLine};
  return lines[index % 4];
}

/// Sizes in pixels; presentation mode multiplies them.
struct Sizes {
  double link{9.0};
  double joint{8.0};
  double path{2.5};
  double font{13.0};
  double handle{7.0};
  double focusRing{2.0};  ///< The canvas's frame while it has the keyboard focus.
};

inline Sizes sizes(bool presentation) {
  Sizes s;
  if (presentation) {
    s.link *= 1.5;
    s.joint *= 1.4;
    s.path *= 1.6;
    s.font *= 1.5;
    s.handle *= 1.4;
    s.focusRing *= 2.0;
  }
  return s;
}

}  // namespace redlab::gui::style

namespace redlab::gui {

class WorkspaceOverlay;

/// What the canvas draws besides the scene itself (View menu).
struct CanvasOverlays {
  bool rates{true};            ///< q-dot as arrows with their values
  bool manipulability{false};  ///< the velocity ellipse at the end-effector
  bool nullSpace{false};       ///< a unit null-space direction on the joints
  bool legend{true};           ///< the key to the colours and lines
  bool armEditing{false};      ///< the links' length handles (the Arm tab is shown)
  /// The corner the legend sits in.
  Qt::Corner legendCorner{Qt::TopRightCorner};
  /// The workspace and singularity shading under the arm, with its legend rows (or none).
  const WorkspaceOverlay* workspace{nullptr};
  /// A lesson step's highlights: what its text points at, each under a halo.
  std::vector<LessonHighlight> highlights{};
  /// An exercise's drawing of the arm it assumes: q1..qn at the joints, l1..ln on the links.
  bool armLabels{false};
  /// An exercise the student has not tried yet: q-dot (its answer) stays off the canvas.
  bool ratesHidden{false};
};

}  // namespace redlab::gui
