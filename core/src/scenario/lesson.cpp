#include "redlab/scenario/lesson.h"

#include "redlab/scenario/scenario.h"

namespace redlab {

const std::string& LocalizedText::in(const std::string& language) const {
  // "de_DE.UTF-8" and "de-AT" read as "de": lessons are translated per language, not region.
  const std::string code = language.substr(0, language.find_first_of("_-."));
  const auto found = translations.find(code);
  if (found != translations.end() && !found->second.empty())
    return found->second;
  return english;
}

LessonMode defaultLessonMode(const Scenario& scenario) {
  return scenario.velocity ? LessonMode::Rates : LessonMode::Trajectory;
}

LessonMode lessonMode(const Scenario& scenario, const LessonState& state) {
  return state.mode.value_or(defaultLessonMode(scenario));
}

const ResolverSettings& lessonSettings(const Scenario& scenario, const LessonState& state) {
  return state.method ? *state.method : scenario.problem.settings;
}

const char* lessonModeName(LessonMode mode) {
  switch (mode) {
    case LessonMode::Live:
      return "live";
    case LessonMode::Rates:
      return "rates";
    case LessonMode::Trajectory:
      return "trajectory";
  }
  return "trajectory";
}

const char* lessonViewName(LessonView view) {
  switch (view) {
    case LessonView::None:
      return "none";
    case LessonView::JointPositions:
      return "joint_positions";
    case LessonView::JointRates:
      return "joint_rates";
    case LessonView::Position:
      return "position";
    case LessonView::Velocity:
      return "velocity";
    case LessonView::TrackingError:
      return "tracking_error";
    case LessonView::Svd:
      return "svd";
    case LessonView::Matrices:
      return "matrices";
    case LessonView::SelfMotion:
      return "self_motion";
    case LessonView::Compare:
      return "compare";
  }
  return "none";
}

const char* highlightKindName(LessonHighlight::Kind kind) {
  switch (kind) {
    case LessonHighlight::Kind::Link:
      return "link";
    case LessonHighlight::Kind::Joint:
      return "joint";
    case LessonHighlight::Kind::Obstacle:
      return "obstacle";
    case LessonHighlight::Kind::LimitBuffer:
      return "limit_buffer";
    case LessonHighlight::Kind::Target:
      return "target";
    case LessonHighlight::Kind::Matrix:
      return "matrix";
  }
  return "target";
}

const char* answerKindName(AnswerKind kind) {
  switch (kind) {
    case AnswerKind::DegreeOfRedundancy:
      return "degree_of_redundancy";
    case AnswerKind::Jacobian:
      return "jacobian";
    case AnswerKind::JointRates:
      return "joint_rates";
    case AnswerKind::FinalPosture:
      return "final_posture";
    case AnswerKind::FinalPosition:
      return "final_position";
  }
  return "joint_rates";
}

}  // namespace redlab
