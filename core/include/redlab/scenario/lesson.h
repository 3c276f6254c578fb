#pragma once
/// \file
/// A lesson: the steps an instructor walks a class through on one scenario, each with its
/// text, the state of the scene it shows, what it points at and what the class should watch,
/// and, for an exercise, a question whose answer the core computes from the scene. Plain data,
/// read from the optional "lesson" section of a scenario file (format version 2, documented in
/// docs/scenario-format.md) and written back by toJson(). Qt-free; the app and the CLI render
/// it, the session applies a step's state.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "redlab/methods/velocity_resolver.h"

namespace redlab {

/// A text in the app's languages: the file gives a plain string (English) or an object
/// {"en": "...", "de": "..."} with "en" required.
struct LocalizedText {
  std::string english{};
  std::map<std::string, std::string> translations{};  ///< Language code ("de") to text.

  /// The text in `language` ("de", "de_DE" reads as "de"), English where there is none.
  const std::string& in(const std::string& language) const;
  bool empty() const { return english.empty(); }
};

/// The mode a step shows (the session's RunMode).
enum class LessonMode { Live, Rates, Trajectory };

/// What a step brings to the front: a plot tab or a side-panel tab. None leaves the panels as
/// they are.
enum class LessonView {
  None,
  JointPositions,  ///< Plot tab "Joint positions" (file: "joint_positions")
  JointRates,      ///< "joint_rates"
  Position,        ///< "position"
  Velocity,        ///< "velocity"
  TrackingError,   ///< "tracking_error"
  Svd,             ///< Side tab "SVD" ("svd")
  Matrices,        ///< Side tab "Matrices" ("matrices"), with LessonState::matrix in view
  SelfMotion,      ///< Side tab "Self-motion" ("self_motion")
  Compare,         ///< The compare table ("compare")
};

/// The state a step shows. Omitted fields take the scene's own: its mode
/// (defaultLessonMode()), t = 0, the scenario's method, compare off.
struct LessonState {
  std::optional<LessonMode> mode{};
  /// Trajectory mode: the playback cursor's time t (s), 0 <= t <= T.
  std::optional<double> time{};
  /// The method and its parameters, read as the file's "method" object is.
  std::optional<ResolverSettings> method{};
  /// Show the scenario's "compare" list beside the scene's own arm (compare mode).
  bool compare{false};
  LessonView view{LessonView::None};
  /// With view Matrices: the key of the methodMatrices() entry brought into view ("J_e",
  /// "pseudo_inverse"); empty: none in particular.
  std::string matrix{};
};

/// What a step points at on the canvas or in a panel. Links, joints, obstacles and limit
/// buffers are numbered from 1 in the file, as the book numbers them, and from 0 here.
struct LessonHighlight {
  enum class Kind { Link, Joint, Obstacle, LimitBuffer, Target, Matrix };
  Kind kind{Kind::Target};
  int index{-1};         ///< Link, Joint, Obstacle, LimitBuffer (the joint's buffer); else -1.
  std::string matrix{};  ///< Matrix: the key of a methodMatrices() entry; else empty.
};

/// What an exercise asks for; the core computes the answer from the scene
/// (redlab/lesson/exercise_check.h).
enum class AnswerKind {
  DegreeOfRedundancy,  ///< r = n - m (Sec. 2.1.1), a whole number ("degree_of_redundancy")
  /// J_e as a matrix of expressions in q1..qn and l1..ln (Eq. 2.2) ("jacobian")
  Jacobian,
  JointRates,     ///< q-dot of the scene's velocity section with its method ("joint_rates")
  FinalPosture,   ///< q at t = T of the scene's run ("final_posture")
  FinalPosition,  ///< x at t = T of the scene's run ("final_position")
};

/// A question of a lesson step with an answer the core computes.
struct LessonExercise {
  std::string id{};  ///< Unique across the shipped files: "problem-2.2a".
  LocalizedText question{};
  AnswerKind answer{AnswerKind::JointRates};
  /// What the exercise assumes where the problem leaves a parameter open (a lambda, W_v, T, N,
  /// alpha) and why; may be empty.
  LocalizedText reading{};
};

/// One step of a lesson.
struct LessonStep {
  LocalizedText title{};
  LocalizedText text{};  ///< A few sentences; inline math as the app's labels write it.
  LessonState state{};
  std::vector<LessonHighlight> highlights{};
  LocalizedText watch{};  ///< What the class plays and looks for; may be empty.
  std::optional<LessonExercise> exercise{};
};

struct Lesson {
  std::vector<LessonStep> steps{};
};

struct Scenario;

/// The mode a scene opens in, which a step without "mode" shows: rates for a file with a
/// "velocity" section, else trajectory.
LessonMode defaultLessonMode(const Scenario& scenario);
/// The mode `state` shows on `scenario`: its own or the scene's default.
LessonMode lessonMode(const Scenario& scenario, const LessonState& state);
/// The method `state` shows on `scenario`: its own or the file's.
const ResolverSettings& lessonSettings(const Scenario& scenario, const LessonState& state);

/// File names of the enums, as the "lesson" section spells them ("trajectory", "self_motion",
/// "limit_buffer", "final_posture").
const char* lessonModeName(LessonMode mode);
const char* lessonViewName(LessonView view);
const char* highlightKindName(LessonHighlight::Kind kind);
const char* answerKindName(AnswerKind kind);

}  // namespace redlab
