// The "lesson" section of a scenario file (format version 2, docs/scenario-format.md): the
// steps, the state each shows, what it points at and its exercise. Read after the rest of the
// file, since many checks are against the scene: its T, its compare list, its joints and
// obstacles, and the matrices the step's method lists.
//
// What is wrong with the section itself (a type, an unknown key, a negative time) refuses the
// file. What only disagrees with the rest of the scene (a time past T, a joint or a matrix the
// scene no longer has) is left out of the step with a warning that names the field: a scene
// edited in the app (a shorter T, fewer joints, another method) and saved with its lesson must
// load again, and the shipped files are held to no warnings by their tests.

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
// Highlights are 1-based; a larger number than any scene holds is a typo, not a removed element.
constexpr int kMaxHighlightedObstacle = 1000;

std::string inQuotes(const std::string& text) {
  return "\"" + printableKey(text) + "\"";
}

// The scene-dependent checks: a failure leaves the field out of the step, with a warning.
class Remarks {
 public:
  explicit Remarks(WarningList& warnings) : warnings_(warnings) {}
  void add(const Field& field, const std::string& problem) {
    warnings_.add(field.path(), problem + "; the step leaves it out");
  }

 private:
  WarningList& warnings_;
};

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

  // The key, or nullopt (with a remark) when the step's method does not list it.
  std::optional<std::string> checked(const Field& field, Remarks& remarks) {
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
    remarks.add(field, "method " + inQuotes(methodInfo(settings_.method).key) +
                           " lists no matrix " + inQuotes(key) + hint + "; it lists " + list);
    return std::nullopt;
  }

 private:
  const Field* methodField_;
  const Field& stepField_;
  const Scenario& scenario_;
  const ResolverSettings& settings_;
  std::vector<std::string> keys_{};
};

LessonState readState(const Field& field, const Scenario& scenario, int n, int m,
                      std::optional<Field>& methodField, Remarks& remarks) {
  field.allowOnly({"mode", "time", "method", "compare", "view", "matrix"});
  LessonState state;
  if (const auto mode = field.optionalMember("mode")) {
    state.mode = readChoice(*mode, lessonModeNames(), "mode");
    // A rates step shows q-dot of the file's x-dot; without one it would show nothing of the
    // file's.
    if (*state.mode == LessonMode::Rates && !scenario.velocity) {
      remarks.add(*mode,
                  "rates mode resolves the file's \"velocity\" section, and this file "
                  "has none");
      state.mode.reset();
    }
  }
  const LessonMode shown = lessonMode(scenario, state);
  if (const auto time = field.optionalMember("time")) {
    const double t = time->number();
    const double period = scenario.plan.period;
    if (t < 0.0)
      time->fail(formatNumber(t) + " s is before the run's start t = 0 s");
    if (shown != LessonMode::Trajectory)
      remarks.add(*time, std::string("a time t belongs to a trajectory step; this step shows "
                                     "mode \"") +
                             lessonModeName(shown) + "\"" +
                             (state.mode ? "" : " (the scene's own)"));
    else if (t > period)
      remarks.add(*time,
                  formatNumber(t) + " s is past the run's end T = " + formatNumber(period) + " s");
    else
      state.time = t;
  }
  methodField = field.optionalMember("method");
  if (methodField) {
    state.method = readMethod(*methodField, n, m);
    if (const std::string problem = augmentedRowsProblem(scenario, *state.method, n, m);
        !problem.empty()) {
      remarks.add(*methodField, problem);
      state.method.reset();
      methodField.reset();
    }
  }
  if (const auto compare = field.optionalMember("compare")) {
    state.compare = readFlag(*compare);
    if (state.compare && scenario.variants.empty()) {
      remarks.add(*compare, "the file has no \"compare\" list to show");
      state.compare = false;
    }
  }
  if (const auto view = field.optionalMember("view")) {
    state.view = readChoice(*view, lessonViewNames(), "view");
    if (state.view == LessonView::Compare && scenario.variants.empty()) {
      remarks.add(*view,
                  "the compare table needs the file's \"compare\" list, and this file "
                  "has none");
      state.view = LessonView::None;
    }
  }
  return state;
}

// The highlight, or nullopt (with a remark) when the scene has no such element.
std::optional<LessonHighlight> readHighlight(const Field& field, const Scenario& scenario, int n,
                                             MatrixKeys& matrices, Remarks& remarks) {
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
      const int number = static_cast<int>(value.integer(1, kMaxArmJoints));  // 1-based
      if (number > n) {
        remarks.add(value, "the arm has " + std::to_string(n) + " joints");
        return std::nullopt;
      }
      const Joint& joint = scenario.problem.model.joints[static_cast<std::size_t>(number - 1)];
      if (highlight.kind == Kind::LimitBuffer && !joint.limits) {
        remarks.add(value,
                    "joint " + std::to_string(number) + " has no limits, so no limit buffer");
        return std::nullopt;
      }
      highlight.index = number - 1;
      break;
    }
    case Kind::Obstacle: {
      const int number = static_cast<int>(value.integer(1, kMaxHighlightedObstacle));
      if (number > obstacles) {
        remarks.add(value, obstacles == 0 ? std::string("the file has no obstacles")
                                          : "the file has " + std::to_string(obstacles) +
                                                (obstacles == 1 ? " obstacle" : " obstacles"));
        return std::nullopt;
      }
      highlight.index = number - 1;
      break;
    }
    case Kind::Target:
      if (!readFlag(value))
        value.fail("give true, or leave the highlight out");
      break;
    case Kind::Matrix: {
      std::optional<std::string> key = matrices.checked(value, remarks);
      if (!key)
        return std::nullopt;
      highlight.matrix = std::move(*key);
      break;
    }
  }
  return highlight;
}

// Letters, digits, '.', '-' and '_': an id is typed on the command line and names a file of
// answers.
std::string readExerciseId(const Field& field) {
  const std::string id = field.string();
  if (id.empty() || id.size() > kMaxExerciseIdLength)
    field.fail("must have 1 to " + std::to_string(kMaxExerciseIdLength) + " characters");
  if (!std::all_of(id.begin(), id.end(), isNameCharacter))
    field.fail("use letters, digits, '.', '-' and '_' only, got " + inQuotes(id));
  return id;
}

// The exercise, or nullopt (with a remark) when the scene cannot give its answer.
std::optional<LessonExercise> readExercise(const Field& field, const Scenario& scenario,
                                           std::map<std::string, std::string>& ids,
                                           Remarks& remarks) {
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
  if (exercise.answer == AnswerKind::JointRates && !scenario.velocity) {
    remarks.add(answer, "\"" + name +
                            "\" is q-dot of the file's \"velocity\" section, and this file has "
                            "none");
    return std::nullopt;
  }
  if ((exercise.answer == AnswerKind::FinalPosture ||
       exercise.answer == AnswerKind::FinalPosition) &&
      scenario.velocity) {
    remarks.add(answer, "\"" + name +
                            "\" needs a run to t = T, and a file with a \"velocity\" section "
                            "is a velocity-level exercise");
    return std::nullopt;
  }
  exercise.reading = optionalText(field, "reading");
  return exercise;
}

LessonStep readStep(const Field& field, const Scenario& scenario, int n, int m,
                    std::map<std::string, std::string>& ids, Remarks& remarks) {
  field.allowOnly({"title", "text", "state", "highlight", "watch", "exercise"});
  LessonStep step;
  step.title = readText(field.member("title"), true);
  step.text = readText(field.member("text"), true);
  std::optional<Field> methodField;
  std::optional<Field> stateField = field.optionalMember("state");
  if (stateField)
    step.state = readState(*stateField, scenario, n, m, methodField, remarks);
  MatrixKeys matrices(methodField ? &*methodField : nullptr, stateField ? *stateField : field,
                      scenario, lessonSettings(scenario, step.state));
  if (stateField)
    if (const auto matrix = stateField->optionalMember("matrix")) {
      if (step.state.view != LessonView::Matrices)
        matrix->fail("a matrix is brought into view with \"view\": \"matrices\"");
      step.state.matrix = matrices.checked(*matrix, remarks).value_or("");
    }
  if (const auto highlights = field.optionalMember("highlight"))
    for (const Field& entry : highlights->elements(0, kMaxHighlights))
      if (std::optional<LessonHighlight> highlight =
              readHighlight(entry, scenario, n, matrices, remarks))
        step.highlights.push_back(*highlight);
  step.watch = optionalText(field, "watch");
  if (const auto exercise = field.optionalMember("exercise"))
    step.exercise = readExercise(*exercise, scenario, ids, remarks);
  return step;
}

}  // namespace

Lesson readLesson(const Field& field, const Scenario& scenario, int n, int m,
                  WarningList& warnings) {
  field.allowOnly({"steps"});
  Remarks remarks(warnings);
  Lesson lesson;
  std::map<std::string, std::string> ids;  // exercise id -> where it was first given
  for (const Field& step : field.member("steps").elements(1, kMaxLessonSteps))
    lesson.steps.push_back(readStep(step, scenario, n, m, ids, remarks));
  return lesson;
}

}  // namespace redlab::scenario_detail
