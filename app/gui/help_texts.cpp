#include "help_texts.h"

#include "keyboard_map.h"

#ifndef REDLAB_VERSION
#error "app/CMakeLists.txt defines REDLAB_VERSION from the project's version"
#endif

namespace redlab::gui {

QString applicationVersionText() {
  return QStringLiteral(REDLAB_VERSION);
}

QString aboutText(const QString& version) {
  return QString(
             "<h3>Redundancy Lab %1</h3>"
             "<p>A teaching app for redundant planar manipulators: the redundancy-resolution "
             "methods, joint-limit and obstacle avoidance and the trajectories of "
             "<i>Chapter 2, Redundant Manipulators</i>, every example reproduced to its last "
             "digit.</p>"
             "<p>The chapter is based on the second chapter of R. V. Patel and F. Shadpey, "
             "<i>Control of Redundant Manipulators: Theory and Experiments</i>, "
             "Springer-Verlag Berlin Heidelberg, 2005.</p>"
             "<p>Built with:</p><ul>"
             "<li>Qt 5 — GNU Lesser General Public License v3 (LGPL v3)</li>"
             "<li>QCustomPlot — GNU General Public License v3 (GPL v3)</li>"
             "<li>Box2D — MIT License</li>"
             "<li>muparser — BSD 2-Clause License</li>"
             "<li>Eigen — Mozilla Public License 2.0 (MPL 2)</li>"
             "</ul>")
      .arg(version.toHtmlEscaped());
}

QString canvasKeyText() {
  return QStringLiteral(
      "<h3>Canvas key</h3>"
      "<p><b>Arm.</b> Blue links (red where a link touches an obstacle); joints as white "
      "circles (revolute) or squares (prismatic, a hollow rail with its rod); the "
      "end-effector is a black dot in a ring; the hatched block is the base.</p>"
      "<p><b>Target.</b> The red cross-hair circle is the target x<sup>d</sup>: drag it. "
      "The black dashed line joins the end-effector to it; the green line is the path "
      "travelled (in trajectory mode: solid up to the cursor, dotted after it, with the "
      "planned straight line dashed).</p>"
      "<p><b>Paths.</b> A polyline or circle path (Path menu) is dashed, with x<sub>d</sub>(t) "
      "as a white diamond at the cursor: drag its white dots, or a circle's centre cross and "
      "the dot opposite x<sub>1</sub>. A circle run draws each cycle's end posture as a faint "
      "grey arm. With the Arm tab in front, the white squares at the links' ends set their "
      "lengths.</p>"
      "<p><b>Workspace.</b> View &gt; Workspace (W) shades in pale blue where the arm reaches "
      "within its joint limits; View &gt; Singularities (S) hatches in vermillion where a "
      "posture reaching the point has &sigma;<sub>min</sub>(J<sub>e</sub>) below 0.05 m. Both "
      "are computed again, in the background, after each arm edit.</p>"
      "<p><b>Obstacles.</b> Grey discs are the bodies Box2D checks (purple with a red edge "
      "when touched); the blue dashed ring around each is its surface of influence, where "
      "avoidance switches on: drag the disc to move it, the ring (or the wheel) to resize "
      "it. An arrow shows a moving obstacle's velocity; grey dash-dot lines are the walls it "
      "bounces off. Orange dots with arrows are the critical points and their avoidance "
      "directions (white dot, dotted line: the nearest point of a link outside the "
      "ring).</p>"
      "<p><b>Joint limits.</b> Each joint has a gauge: the green arc (a bar for a prismatic "
      "joint) is its range, the black dot its value. <b>Squares</b> are the limits, "
      "<b>circles</b> the edges of the buffers; the thick buffer zones turn from yellow to "
      "red as the joint's weight rises to W<sub>0</sub>. A <b>red gauge</b> is a joint "
      "outside its range. A handle under the pointer turns orange.</p>"
      "<p><b>Rates and overlays.</b> Purple arcs are the joint rates dq/dt; in rates mode "
      "the black arrow is the desired ẋ (drag its round tip) and the green dashed one what "
      "the method achieved. The green dashed ellipse is the manipulability ellipse (M), "
      "green arrows the null-space direction (N). In compare mode the ghost arms are "
      "orange, purple, sky blue and green, each with its own dash.</p>");
}

QString howToUseText() {
  return QStringLiteral(
      "Drag the red target: in live mode the arm follows it with the chosen method.\n"
      "Drag an obstacle to move it; drag its dashed ring, or turn the wheel over it, to "
      "change its radius. Right-click to add or remove obstacles.\n"
      "Drag the square (limit) and round (buffer) handles of a joint's gauge.\n"
      "Pose mode (P): drag a link to set the posture.\n"
      "Trajectory mode: Plan runs Sec. 2.3 from the scene's start posture (its file's "
      "initial posture) at t = 0; play, step and scrub. Live mode never moves that start: "
      "Run > Plan from the current posture does, as one undo step.\n"
      "Path menu: draw a path with the mouse (D) or take a circle around the target; in "
      "trajectory mode drag the path's dots (a circle's centre cross and far dot).\n"
      "Arm tab: edit the joints; with the tab in front, drag a link's square end to set its "
      "length.\n"
      "Keys: every key is listed in Help > Keyboard shortcuts. Enter in a field applies it and "
      "Esc drops it; both give the keys back to the canvas.\n"
      "Lesson tab (a scene with a lesson): Page Down and Page Up go to the next and previous "
      "step wherever the focus is, as a presenter's remote sends them; Back to this step "
      "brings the step's scene back after you changed it.");
}

QString keyboardShortcutsText(const std::vector<KeyBinding>& map) {
  QString text = "<h3>Keyboard shortcuts</h3>";
  const QString* place = nullptr;  // the menu whose table is open
  for (const KeyBinding& binding : map) {
    if (place == nullptr || binding.place != *place) {
      if (place != nullptr)
        text += "</table>";
      place = &binding.place;
      text += "<p><b>" + place->toHtmlEscaped() + "</b></p><table cellspacing='2'>";
    }
    text += QString("<tr><td style='padding-right:12px'><tt>%1</tt></td><td>%2</td></tr>")
                .arg(binding.keys.toHtmlEscaped(), binding.action.toHtmlEscaped());
  }
  if (place != nullptr)
    text += "</table>";
  text += "<p>In a text field the letters, Space, the arrows, Home and End edit the field.</p>";
  return text;
}

}  // namespace redlab::gui
