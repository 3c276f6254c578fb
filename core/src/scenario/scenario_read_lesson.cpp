// The "lesson" section of a scenario file (format version 2, docs/scenario-format.md): the
// steps, the state each shows, what it points at and its exercise. Read after the rest of the
// file, since every check here is against the scene: its T, its compare list, its joints and
// obstacles, and the matrices the step's method lists.

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "redlab/environment/environment.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/velocity_resolver.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {
namespace {

// A lesson walks a class through one scene in a handful of steps; the bounds only keep a
// hostile file from asking for absurd work.
constexpr std::size_t kMaxLessonSteps = 64;
constexpr std::size_t kMaxHighlights = 32;
constexpr std::size_t kMaxExerciseIdLength = 64;

std::string inQuotes(const std::string& text) {
  return "\"" + printableKey(text) + "\"";
}

// A plain string is English; an object gives translations, "en" among them.
LocalizedText readText(const Field& field, bool required) {
  LocalizedText text;
  if (field.json().is_string()) {
    text.english = field.string();
  } else if (field.json().is_object()) {
    field.allowOnly(lessonLanguageKeys());
    text.english = field.member(lessonLanguageKeys().front()).string();
    for (const char* language : lessonLanguageKeys())
      if (language != lessonLanguageKeys().front())
        if (const auto translation = field.optionalMember(language))
          text.translations[language] = translation->string();
  } else {
    field.fail("expected a string or an object of translations {\"en\": ..., \"de\": ...}, got " +
               describeType(field.json()));
  }
  if (required && text.english.empty())
    field.fail("must not be empty");
  return text;
}

LocalizedText optionalText(const Field& object, const char* key) {
  const auto member = object.optionalMember(key);
  return member ? readText(*member, false) : LocalizedText{};
}

bool readFlag(const Field& field) {
  if (!field.json().is_boolean())
    field.fail("expected true or false, got " + describeType(field.json()));
  return field.json().get<bool>();
}

// The keys of the matrices the Matrices tab lists for `settings` on the scene: the core's own
// list (methodMatrices()) of one step at the initial posture, with the scene's tasks and, for a
// velocity file, its x-dot and v. Which entries a method lists does not depend on the posture
// (an entry the method could not form is listed empty), so one posture answers for every t.
std::vector<std::string> matrixKeys(const Field& methodField, const Scenario& scenario,
                                    const ResolverSettings& settings) {
  ResolverSettings kept = settings;
  kept.keepMatrices = true;
  std::vector<LabelledMatrix> matrices;
  try {
    const InitialRates rates = resolveInitialRates(scenario, kept);
    const RateStep& step = rates.step;
    matrices =
        methodMatrices(kept, step.resolution, step.jacobian, step.extra,
                       StepInputs{scenario.plan.initialPosture, rates.taskRate, step.secondary});
  } catch (const std::exception& error) {
    methodField.fail(std::string("cannot list this method's matrices: ") + error.what());
  }
  // The SVD factors U, Sigma and V are printed by `rates --verbose` but the Matrices tab leaves
  // them to the SVD tab, so a step could not bring them into view there.
  std::vector<std::string> keys;
  for (const LabelledMatrix& matrix : matrices)
    if (matrix.role != MatrixRole::Factor)
      keys.push_back(matrix.key);
  return keys;
}

// Lists a step's matrix keys once, when the first matrix of the step asks.
class MatrixKeys {
 public:
  MatrixKeys(const Field* methodField, const Field& stepField, const Scenario& scenario,
             const ResolverSettings& settings)
      : methodField_(methodField),
        stepField_(stepField),
        scenario_(scenario),
        settings_(settings) {}

  std::string checked(const Field& field) {
    const std::string key = field.string();
    if (keys_.empty())
      keys_ = matrixKeys(methodField_ ? *methodField_ : stepField_, scenario_, settings_);
    if (std::find(keys_.begin(), keys_.end(), key) != keys_.end())
      return key;
    std::string hint;
    std::size_t best = 3;  // suggest only close matches, as unknown fields do
    std::string list;
    for (const std::string& known : keys_) {
      list += (list.empty() ? "" : ", ") + inQuotes(known);
      const std::size_t distance = editDistance(key.substr(0, 64), known);
      if (distance < best) {
        best = distance;
        hint = " (did you mean " + inQuotes(known) + "?)";
      }
    }
    field.fail("method " + inQuotes(methodInfo(settings_.method).key) + " lists no matrix " +
               inQuotes(key) + hint + "; it lists " + list);
  }

 private:
  const Field* methodField_;
  const Field& stepField_;
  const Scenario& scenario_;
  const ResolverSettings& settings_;
  std::vector<std::string> keys_{};
};

LessonState readState(const Field& field, const Scenario& scenario, int n, int m,
                      std::optional<Field>& methodField) {
  field.allowOnly({"mode", "time", "method", "compare", "view", "matrix"});
  LessonState state;
  if (const auto mode = field.optionalMember("mode")) {
    state.mode = readChoice(*mode, lessonModeNames(), "mode");
    // A rates step shows q-dot of the file's x-dot; without one it would show nothing of the
    // file's.
    if (*state.mode == LessonMode::Rates && !scenario.velocity)
      mode->fail("rates mode resolves the file's \"velocity\" section, and this file has none");
  }
  const LessonMode shown = lessonMode(scenario, state);
  if (const auto time = field.optionalMember("time")) {
    if (shown != LessonMode::Trajectory)
      time->fail(std::string("a time t belongs to a trajectory step; this step shows mode \"") +
                 lessonModeName(shown) + "\"" + (state.mode ? "" : " (the scene's own)"));
    const double t = time->number();
    const double period = scenario.plan.period;
    if (t < 0.0)
      time->fail(formatNumber(t) + " s is before the run's start t = 0 s");
    if (t > period)
      time->fail(formatNumber(t) + " s is past the run's end T = " + formatNumber(period) + " s");
    state.time = t;
  }
  methodField = field.optionalMember("method");
  if (methodField) {
    state.method = readMethod(*methodField, n, m);
    if (const std::string problem = augmentedRowsProblem(scenario, *state.method, n, m);
        !problem.empty())
      methodField->fail(problem);
  }
  if (const auto compare = field.optionalMember("compare")) {
    state.compare = readFlag(*compare);
    if (state.compare && scenario.variants.empty())
      compare->fail("the file has no \"compare\" list to show");
  }
  if (const auto view = field.optionalMember("view")) {
    state.view = readChoice(*view, lessonViewNames(), "view");
    if (state.view == LessonView::Compare && scenario.variants.empty())
      view->fail("the compare table needs the file's \"compare\" list, and this file has none");
  }
  return state;
}

LessonHighlight readHighlight(const Field& field, const Scenario& scenario, int n,
                              MatrixKeys& matrices) {
  using Kind = LessonHighlight::Kind;
  std::vector<const char*> kinds;
  for (const auto& entry : highlightKindNames())
    kinds.push_back(entry.key);
  field.allowOnly(kinds);
  if (field.json().size() != 1)
    field.fail("give exactly one of " + keyList(highlightKindNames()) + ", got " +
               std::to_string(field.json().size()) + " fields");
  const std::string key = field.json().begin().key();
  const Field value = field.member(key.c_str());
  LessonHighlight highlight;
  highlight.kind = *valueOf(highlightKindNames(), key);
  const int obstacles = static_cast<int>(scenario.obstacles.size());
  switch (highlight.kind) {
    case Kind::Link:
    case Kind::Joint:
    case Kind::LimitBuffer: {
      const int index = static_cast<int>(value.integer(1, n)) - 1;  // 1-based in the file
      const Joint& joint = scenario.problem.model.joints[static_cast<std::size_t>(index)];
      if (highlight.kind == Kind::LimitBuffer && !joint.limits)
        value.fail("joint " + std::to_string(index + 1) + " has no limits, so no limit buffer");
      highlight.index = index;
      break;
    }
    case Kind::Obstacle:
      if (obstacles == 0)
        value.fail("the file has no obstacles");
      highlight.index = static_cast<int>(value.integer(1, obstacles)) - 1;
      break;
    case Kind::Target:
      if (!readFlag(value))
        value.fail("give true, or leave the highlight out");
      break;
    case Kind::Matrix:
      highlight.matrix = matrices.checked(value);
      break;
  }
  return highlight;
}

// Letters, digits, '.', '-' and '_': an id is typed on the command line and names a file of
// answers.
std::string readExerciseId(const Field& field) {
  const std::string id = field.string();
  if (id.empty() || id.size() > kMaxExerciseIdLength)
    field.fail("must have 1 to " + std::to_string(kMaxExerciseIdLength) + " characters");
  const bool safe = std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '-' || c == '_';
  });
  if (!safe)
    field.fail("use letters, digits, '.', '-' and '_' only, got " + inQuotes(id));
  return id;
}

LessonExercise readExercise(const Field& field, const Scenario& scenario,
                            std::map<std::string, std::string>& ids) {
  field.allowOnly({"id", "question", "answer", "reading"});
  LessonExercise exercise;
  const Field id = field.member("id");
  exercise.id = readExerciseId(id);
  if (const auto [entry, added] = ids.emplace(exercise.id, field.path()); !added)
    id.fail(inQuotes(exercise.id) + " is already the id of " + entry->second);
  exercise.question = readText(field.member("question"), true);
  const Field answer = field.member("answer");
  exercise.answer = readChoice(answer, answerKindNames(), "answer");
  const std::string name = answerKindName(exercise.answer);
  if (exercise.answer == AnswerKind::JointRates && !scenario.velocity)
    answer.fail("\"" + name +
                "\" is q-dot of the file's \"velocity\" section, and this file has none");
  if ((exercise.answer == AnswerKind::FinalPosture ||
       exercise.answer == AnswerKind::FinalPosition) &&
      scenario.velocity)
    answer.fail("\"" + name +
                "\" needs a run to t = T, and a file with a \"velocity\" section is a "
                "velocity-level exercise");
  exercise.reading = optionalText(field, "reading");
  return exercise;
}

LessonStep readStep(const Field& field, const Scenario& scenario, int n, int m,
                    std::map<std::string, std::string>& ids) {
  field.allowOnly({"title", "text", "state", "highlight", "watch", "exercise"});
  LessonStep step;
  step.title = readText(field.member("title"), true);
  step.text = readText(field.member("text"), true);
  std::optional<Field> methodField;
  std::optional<Field> stateField = field.optionalMember("state");
  if (stateField)
    step.state = readState(*stateField, scenario, n, m, methodField);
  MatrixKeys matrices(methodField ? &*methodField : nullptr, stateField ? *stateField : field,
                      scenario, lessonSettings(scenario, step.state));
  if (stateField)
    if (const auto matrix = stateField->optionalMember("matrix")) {
      if (step.state.view != LessonView::Matrices)
        matrix->fail("a matrix is brought into view with \"view\": \"matrices\"");
      step.state.matrix = matrices.checked(*matrix);
    }
  if (const auto highlights = field.optionalMember("highlight"))
    for (const Field& entry : highlights->elements(0, kMaxHighlights))
      step.highlights.push_back(readHighlight(entry, scenario, n, matrices));
  step.watch = optionalText(field, "watch");
  if (const auto exercise = field.optionalMember("exercise"))
    step.exercise = readExercise(*exercise, scenario, ids);
  return step;
}

}  // namespace

Lesson readLesson(const Field& field, const Scenario& scenario, int n, int m) {
  field.allowOnly({"steps"});
  Lesson lesson;
  std::map<std::string, std::string> ids;  // exercise id -> where it was first given
  for (const Field& step : field.member("steps").elements(1, kMaxLessonSteps))
    lesson.steps.push_back(readStep(step, scenario, n, m, ids));
  return lesson;
}

}  // namespace redlab::scenario_detail
