#include <algorithm>
// The "lesson" section (format version 2): what it reads, every refusal with the field it
// names, the version rules and the round trip through toJson().

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "redlab/environment/environment.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"
#include "scenario_test_documents.h"

namespace redlab {
namespace {

using scenario_test::kBase;

// A document made version 2 with `lesson` as its "lesson" member (and `extra` members added,
// e.g. a compare list).
std::string withLesson(std::string document, const std::string& lesson,
                       const std::string& extra = "") {
  const std::string version = "\"version\": 1";
  document.replace(document.find(version), version.size(), "\"version\": 2");
  const std::size_t end = document.rfind('}');
  document.insert(end, ",\n  " + extra + (extra.empty() ? "" : ",\n  ") + "\"lesson\": " + lesson);
  return document;
}

// A lesson of one step with the given members beside its title and text.
std::string oneStep(const std::string& members) {
  return R"({"steps": [{"title": "T", "text": "Some text.")" +
         (members.empty() ? "" : ", " + members) + "}]}";
}

// The base RRP scene: config method, T = 10 s, joint 3 with limits, one obstacle, no compare.
std::string trajectoryScene(const std::string& members) {
  return withLesson(kBase, oneStep(members));
}

// A velocity-level scene (Example 2.2's PRR arm) with the pseudo-inverse.
const char* const kVelocityBase = R"({
  "version": 1,
  "name": "rates",
  "arm": "PRR",
  "initial_posture": [0.25, 0.26, 1.05],
  "target": [0.86, 0.61],
  "velocity": {"task_rate": [0.5, 0]},
  "method": {"name": "pinv"}
})";

std::string velocityScene(const std::string& members) {
  return withLesson(kVelocityBase, oneStep(members));
}

const char* const kCompareList = R"("compare": [{"label": "dls", "method": {"name": "dls"}}])";

ScenarioError refusal(const std::string& text) {
  try {
    parseScenario(text, "lesson.json");
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return ScenarioError("", "", "");
}

struct BadLesson {
  const char* label;
  std::string text;
  const char* field;    // the path the error must name
  const char* problem;  // a part of the problem the message must say
};

std::vector<BadLesson> badLessons() {
  return {
      // The run's time span and its mode.
      {"negative time", trajectoryScene(R"("state": {"time": -1})"), "lesson.steps[0].state.time",
       "before the run's start"},
      {"unknown mode", trajectoryScene(R"("state": {"mode": "replay"})"),
       "lesson.steps[0].state.mode", "\"live\", \"rates\" or \"trajectory\""},
      {"unknown view", trajectoryScene(R"("state": {"view": "plots"})"),
       "lesson.steps[0].state.view", "unknown view"},
      {"unknown state field", trajectoryScene(R"("state": {"tme": 1})"),
       "lesson.steps[0].state.tme", "did you mean \"time\""},
      // Compare needs the file's list.
      {"compare not a flag", trajectoryScene(R"("state": {"compare": 1})"),
       "lesson.steps[0].state.compare", "true or false"},
      // The step's method, read as the file's.
      {"unknown method", trajectoryScene(R"("state": {"method": {"name": "pinverse"}})"),
       "lesson.steps[0].state.method.name", "unknown method"},
      {"method parameter out of bound",
       trajectoryScene(R"("state": {"method": {"name": "dls", "lambda": -1}})"),
       "lesson.steps[0].state.method.lambda", ">= 0"},
      // Matrices.
      {"matrix without the matrices view", velocityScene(R"("state": {"matrix": "J_e"})"),
       "lesson.steps[0].state.matrix", "\"view\": \"matrices\""},
      // Highlights.
      {"joint 0", trajectoryScene(R"("highlight": [{"target": true}, {"joint": 0}])"),
       "lesson.steps[0].highlight[1].joint", "from 1 to 32"},
      {"target false", trajectoryScene(R"("highlight": [{"target": false}])"),
       "lesson.steps[0].highlight[0].target", "give true"},
      {"two kinds in one entry", trajectoryScene(R"("highlight": [{"link": 1, "joint": 1}])"),
       "lesson.steps[0].highlight[0]", "exactly one of"},
      {"no kind", trajectoryScene(R"("highlight": [{}])"), "lesson.steps[0].highlight[0]",
       "exactly one of"},
      {"misspelt kind", trajectoryScene(R"("highlight": [{"lnk": 1}])"),
       "lesson.steps[0].highlight[0].lnk", "did you mean \"link\""},
      {"fractional link", trajectoryScene(R"("highlight": [{"link": 1.5}])"),
       "lesson.steps[0].highlight[0].link", "whole number"},
      // Exercises.
      {"id with a space",
       velocityScene(R"("exercise": {"id": "a b", "question": "Q?", "answer": "joint_rates"})"),
       "lesson.steps[0].exercise.id", "letters, digits"},
      {"empty id",
       velocityScene(R"("exercise": {"id": "", "question": "Q?", "answer": "jacobian"})"),
       "lesson.steps[0].exercise.id", "1 to 64"},
      {"id given twice", withLesson(kVelocityBase, R"({"steps": [
         {"title": "A", "text": "a", "exercise": {"id": "x-1", "question": "Q?", "answer": "jacobian"}},
         {"title": "B", "text": "b", "exercise": {"id": "x-1", "question": "Q?", "answer": "joint_rates"}}]})"),
       "lesson.steps[1].exercise.id", "already the id of lesson.steps[0].exercise"},
      {"unknown answer",
       velocityScene(R"("exercise": {"id": "e", "question": "Q?", "answer": "rates"})"),
       "lesson.steps[0].exercise.answer", "unknown answer"},
      {"missing question", velocityScene(R"("exercise": {"id": "e", "answer": "jacobian"})"),
       "lesson.steps[0].exercise.question", "missing"},
      {"empty question",
       velocityScene(R"("exercise": {"id": "e", "question": "", "answer": "jacobian"})"),
       "lesson.steps[0].exercise.question", "must not be empty"},
      // Steps and texts.
      {"no steps", withLesson(kBase, R"({"steps": []})"), "lesson.steps", "1 to 64"},
      {"no steps member", withLesson(kBase, "{}"), "lesson.steps", "missing"},
      {"unknown lesson field", withLesson(kBase, R"({"step": []})"), "lesson.step",
       "did you mean \"steps\""},
      {"missing title", withLesson(kBase, R"({"steps": [{"text": "a"}]})"), "lesson.steps[0].title",
       "missing"},
      {"missing text", withLesson(kBase, R"({"steps": [{"title": "a"}]})"), "lesson.steps[0].text",
       "missing"},
      {"empty title", withLesson(kBase, R"({"steps": [{"title": "", "text": "a"}]})"),
       "lesson.steps[0].title", "must not be empty"},
      {"misspelt step field", trajectoryScene(R"("wtach": "x")"), "lesson.steps[0].wtach",
       "did you mean \"watch\""},
      {"title given twice", trajectoryScene(R"("title": "again")"), "lesson.steps[0].title",
       "given twice"},
      {"text a number", withLesson(kBase, R"({"steps": [{"title": "a", "text": 5}]})"),
       "lesson.steps[0].text", "a string or an object of translations"},
      // Translations.
      {"translation without English",
       withLesson(kBase, R"({"steps": [{"title": {"de": "Titel"}, "text": "a"}]})"),
       "lesson.steps[0].title.en", "missing"},
      {"unknown language",
       withLesson(kBase, R"({"steps": [{"title": {"en": "T", "fr": "T"}, "text": "a"}]})"),
       "lesson.steps[0].title.fr", "allowed here: en, de"},
      {"translation not a string", trajectoryScene(R"("watch": {"en": "w", "de": 1})"),
       "lesson.steps[0].watch.de", "expected a string"},
      // Versions.
      {"lesson in a version-1 file",
       [] {
         std::string text = trajectoryScene("");
         text.replace(text.find("\"version\": 2"), 12, "\"version\": 1");
         return text;
       }(),
       "lesson", "needs \"version\": 2"},
      {"unknown version",
       [] {
         std::string text = trajectoryScene("");
         text.replace(text.find("\"version\": 2"), 12, "\"version\": 3");
         return text;
       }(),
       "version", "version 3 is newer"},
  };
}

// What only disagrees with the rest of the scene: the file loads, the step leaves the field out
// and a warning names it, so that a scene edited in the app (a shorter T, another method, fewer
// joints) and saved with its lesson loads again.
std::vector<BadLesson> leftOutLessons() {
  return {
      {"time past T", trajectoryScene(R"("state": {"time": 12})"), "lesson.steps[0].state.time",
       "12 s is past the run's end T = 10 s"},
      {"time in the scene's rates mode", velocityScene(R"("state": {"time": 1})"),
       "lesson.steps[0].state.time", "mode \"rates\""},
      {"time in live mode", trajectoryScene(R"("state": {"mode": "live", "time": 1})"),
       "lesson.steps[0].state.time", "mode \"live\""},
      {"rates mode without a velocity section", trajectoryScene(R"("state": {"mode": "rates"})"),
       "lesson.steps[0].state.mode", "\"velocity\" section"},
      {"compare without a list", trajectoryScene(R"("state": {"compare": true})"),
       "lesson.steps[0].state.compare", "no \"compare\" list"},
      {"compare table without a list", trajectoryScene(R"("state": {"view": "compare"})"),
       "lesson.steps[0].state.view", "\"compare\" list"},
      {"augmented method without n - m rows",
       velocityScene(R"("state": {"method": {"name": "augmented"}})"),
       "lesson.steps[0].state.method", "n - m = 1"},
      {"matrix another method lists",
       velocityScene(R"("state": {"view": "matrices", "matrix": "damped_inverse"})"),
       "lesson.steps[0].state.matrix", "method \"pinv\" lists no matrix \"damped_inverse\""},
      {"matrix misspelt", velocityScene(R"("state": {"view": "matrices", "matrix": "J_ee"})"),
       "lesson.steps[0].state.matrix", "did you mean \"J_e\""},
      {"highlighted matrix of another method",
       velocityScene(R"("state": {"method": {"name": "pinv"}}, "highlight": [{"matrix": "J_a"}])"),
       "lesson.steps[0].highlight[0].matrix", "lists no matrix \"J_a\""},
      {"link past n", trajectoryScene(R"("highlight": [{"link": 4}])"),
       "lesson.steps[0].highlight[0].link", "the arm has 3 joints"},
      {"obstacle past the list", trajectoryScene(R"("highlight": [{"obstacle": 2}])"),
       "lesson.steps[0].highlight[0].obstacle", "the file has 1 obstacle"},
      {"obstacle of a file without", velocityScene(R"("highlight": [{"obstacle": 1}])"),
       "lesson.steps[0].highlight[0].obstacle", "no obstacles"},
      {"limit buffer of a joint without limits",
       trajectoryScene(R"("highlight": [{"limit_buffer": 1}])"),
       "lesson.steps[0].highlight[0].limit_buffer", "joint 1 has no limits"},
      {"joint rates without a velocity section",
       trajectoryScene(R"("exercise": {"id": "e", "question": "Q?", "answer": "joint_rates"})"),
       "lesson.steps[0].exercise.answer", "\"velocity\" section"},
      {"final posture of a velocity file",
       velocityScene(R"("exercise": {"id": "e", "question": "Q?", "answer": "final_posture"})"),
       "lesson.steps[0].exercise.answer", "needs a run"},
      {"final position of a velocity file",
       velocityScene(R"("exercise": {"id": "e", "question": "Q?", "answer": "final_position"})"),
       "lesson.steps[0].exercise.answer", "needs a run"},
  };
}

TEST(ScenarioLesson, EveryRefusalNamesTheField) {
  for (const BadLesson& bad : badLessons()) {
    const ScenarioError error = refusal(bad.text);
    EXPECT_EQ(error.field(), bad.field) << bad.label << ": " << error.what();
    EXPECT_NE(error.problem().find(bad.problem), std::string::npos)
        << bad.label << ": " << error.what();
    EXPECT_NE(std::string(error.what()).find("lesson.json"), std::string::npos) << bad.label;
  }
}

TEST(ScenarioLesson, WhatDisagreesWithTheSceneIsLeftOutWithAWarning) {
  for (const BadLesson& bad : leftOutLessons()) {
    Scenario scenario;
    ASSERT_NO_THROW(scenario = parseScenario(bad.text, "lesson.json")) << bad.label;
    ASSERT_TRUE(scenario.lesson) << bad.label;
    const std::string prefix = std::string(bad.field) + ": ";
    const auto warning =
        std::find_if(scenario.warnings.begin(), scenario.warnings.end(), [&](const std::string& w) {
          return w.rfind(prefix, 0) == 0 && w.find(bad.problem) != std::string::npos;
        });
    EXPECT_NE(warning, scenario.warnings.end())
        << bad.label << ": " << ::testing::PrintToString(scenario.warnings);
    // What was left out is not written back either: the saved lesson reads without warnings.
    const Scenario again = parseScenario(toJson(scenario), "again.json");
    for (const std::string& remark : again.warnings)
      EXPECT_NE(remark.rfind("lesson", 0), 0u) << bad.label << ": " << remark;
  }
}

TEST(ScenarioLesson, ALeftOutTimeOrHighlightIsGone) {
  const Scenario late = parseScenario(trajectoryScene(R"("state": {"time": 12})"), "l.json");
  EXPECT_FALSE(late.lesson->steps[0].state.time.has_value());
  const Scenario link =
      parseScenario(trajectoryScene(R"("highlight": [{"link": 4}, {"target": true}])"), "l.json");
  ASSERT_EQ(link.lesson->steps[0].highlights.size(), 1u);
  EXPECT_EQ(link.lesson->steps[0].highlights[0].kind, LessonHighlight::Kind::Target);
}

TEST(ScenarioLesson, ReadsEveryFieldOfAStep) {
  const Scenario scenario = parseScenario(withLesson(kBase, R"({"steps": [
        {"title": {"en": "The run", "de": "Der Lauf"}, "text": "Watch link 2.",
         "state": {"mode": "trajectory", "time": 6, "method": {"name": "dls", "lambda": 0.2},
                   "compare": true, "view": "matrices", "matrix": "damped_inverse"},
         "highlight": [{"link": 2}, {"joint": 1}, {"obstacle": 1}, {"limit_buffer": 3},
                       {"target": true}, {"matrix": "J_e"}],
         "watch": "Play to t = 6 s.",
         "exercise": {"id": "base-1", "question": "Where does it end?", "answer": "final_posture",
                      "reading": {"en": "As planned.", "de": "Wie geplant."}}},
        {"title": "Plain", "text": "Nothing set."}]})",
                                                     kCompareList),
                                          "lesson.json");
  ASSERT_TRUE(scenario.lesson);
  ASSERT_EQ(scenario.lesson->steps.size(), 2u);
  const LessonStep& step = scenario.lesson->steps[0];
  EXPECT_EQ(step.title.english, "The run");
  EXPECT_EQ(step.title.in("de"), "Der Lauf");
  EXPECT_EQ(step.state.mode, LessonMode::Trajectory);
  EXPECT_EQ(step.state.time, 6.0);
  ASSERT_TRUE(step.state.method);
  EXPECT_EQ(step.state.method->method, Method::DampedLeastSquares);
  EXPECT_EQ(step.state.method->lambda, 0.2);
  EXPECT_TRUE(step.state.compare);
  EXPECT_EQ(step.state.view, LessonView::Matrices);
  EXPECT_EQ(step.state.matrix, "damped_inverse");
  using Kind = LessonHighlight::Kind;
  const std::vector<Kind> kinds = {Kind::Link,        Kind::Joint,  Kind::Obstacle,
                                   Kind::LimitBuffer, Kind::Target, Kind::Matrix};
  const std::vector<int> indices = {1, 0, 0, 2, -1, -1};  // 1-based in the file, 0-based here
  ASSERT_EQ(step.highlights.size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(step.highlights[i].kind, kinds[i]) << i;
    EXPECT_EQ(step.highlights[i].index, indices[i]) << i;
  }
  EXPECT_EQ(step.highlights[5].matrix, "J_e");
  EXPECT_EQ(step.watch.english, "Play to t = 6 s.");
  ASSERT_TRUE(step.exercise);
  EXPECT_EQ(step.exercise->id, "base-1");
  EXPECT_EQ(step.exercise->answer, AnswerKind::FinalPosture);
  EXPECT_EQ(step.exercise->reading.in("de_DE.UTF-8"), "Wie geplant.");

  // The omitted fields take the scene's own.
  const LessonStep& plain = scenario.lesson->steps[1];
  EXPECT_FALSE(plain.state.mode);
  EXPECT_EQ(lessonMode(scenario, plain.state), LessonMode::Trajectory);
  EXPECT_EQ(lessonSettings(scenario, plain.state).method, scenario.problem.settings.method);
  EXPECT_FALSE(plain.state.time);
  EXPECT_FALSE(plain.state.compare);
  EXPECT_EQ(plain.state.view, LessonView::None);
  EXPECT_TRUE(plain.highlights.empty());
  EXPECT_TRUE(plain.watch.empty());
  EXPECT_FALSE(plain.exercise);
}

TEST(ScenarioLesson, TimeMayBeEitherEndOfTheRun) {
  for (const char* time : {"0", "10"})
    EXPECT_NO_THROW(parseScenario(
        trajectoryScene(std::string(R"("state": {"time": )") + time + "}"), "lesson.json"))
        << time;
}

TEST(ScenarioLesson, AVelocityFileOpensInRatesMode) {
  const Scenario scenario = parseScenario(velocityScene(""), "lesson.json");
  EXPECT_EQ(defaultLessonMode(scenario), LessonMode::Rates);
  EXPECT_EQ(lessonMode(scenario, scenario.lesson->steps[0].state), LessonMode::Rates);
  // Asking for the trajectory mode makes t a field of the step again.
  EXPECT_NO_THROW(
      parseScenario(velocityScene(R"("state": {"mode": "trajectory", "time": 1})"), "x.json"));
}

// Every key of the core's matrix list for a method is accepted as that method's, in the view
// and as a highlight; the list is the core's (methodMatrices()), not the reader's own. The SVD
// factors are left out: the Matrices tab leaves them to the SVD tab.
TEST(ScenarioLesson, AcceptsEveryMatrixTheMethodLists) {
  const Scenario scene = parseScenario(kVelocityBase, "rates.json");
  for (const char* method : {"pinv", "dls", "nullspace", "wln", "sdls"}) {
    RedundancyProblem problem = scene.problem;
    problem.settings.method = *methodFromKey(method);
    problem.settings.keepMatrices = true;
    VelocityResolver resolver(problem.settings);
    resolver.beginStep(problem.model, scene.plan.initialPosture, 0.0);
    RateStep step;
    resolveRates(problem, Environment(scene.obstacles), resolver, scene.plan.initialPosture,
                 scene.velocity->taskRate, step);
    const std::vector<LabelledMatrix> matrices =
        methodMatrices(problem.settings, step.resolution, step.jacobian, step.extra,
                       StepInputs{scene.plan.initialPosture, scene.velocity->taskRate, {}});
    ASSERT_FALSE(matrices.empty());
    for (const LabelledMatrix& matrix : matrices) {
      if (matrix.role == MatrixRole::Factor) {
        const std::string state = std::string(R"("state": {"method": {"name": ")") + method +
                                  R"("}, "view": "matrices", "matrix": ")" + matrix.key + "\"}";
        const Scenario refused = parseScenario(velocityScene(state), "x.json");
        EXPECT_TRUE(refused.lesson->steps[0].state.matrix.empty()) << method << " " << matrix.key;
        EXPECT_NE(::testing::PrintToString(refused.warnings).find("lists no matrix"),
                  std::string::npos)
            << method << " " << matrix.key;
        continue;
      }
      const std::string state = std::string(R"("state": {"method": {"name": ")") + method +
                                R"("}, "view": "matrices", "matrix": ")" + matrix.key +
                                R"("}, "highlight": [{"matrix": ")" + matrix.key + "\"}]";
      EXPECT_NO_THROW(parseScenario(velocityScene(state), "x.json")) << method << " " << matrix.key;
    }
  }
}

TEST(ScenarioLesson, LocalizedTextFallsBackToEnglish) {
  LocalizedText text;
  text.english = "Hello";
  text.translations["de"] = "Hallo";
  EXPECT_EQ(text.in("de"), "Hallo");
  EXPECT_EQ(text.in("de_AT"), "Hallo");
  EXPECT_EQ(text.in("de-CH"), "Hallo");
  EXPECT_EQ(text.in("en"), "Hello");
  EXPECT_EQ(text.in("fr"), "Hello");
  EXPECT_EQ(text.in(""), "Hello");
  text.translations["de"] = "";  // an empty translation is none
  EXPECT_EQ(text.in("de"), "Hello");
}

TEST(ScenarioLesson, WritesVersionTwoOnlyWithALesson) {
  const Scenario without = parseScenario(kBase, "base.json");
  EXPECT_NE(toJson(without).find("\"version\": 1,"), std::string::npos);
  EXPECT_EQ(toJson(without).find("\"lesson\""), std::string::npos);
  const Scenario with = parseScenario(trajectoryScene(""), "lesson.json");
  EXPECT_NE(toJson(with).find("\"version\": 2,"), std::string::npos);
  EXPECT_NE(toJson(with).find("\"lesson\""), std::string::npos);
  // A version-2 file without a lesson reads, and is written as version 1.
  std::string two = kBase;
  two.replace(two.find("\"version\": 1"), 12, "\"version\": 2");
  EXPECT_EQ(toJson(parseScenario(two, "two.json")), toJson(without));
}

TEST(ScenarioLesson, RoundTripsThroughToJson) {
  const std::string text = withLesson(kBase, R"({"steps": [
        {"title": {"en": "The run", "de": "Der Lauf"}, "text": {"en": "Link 2.", "de": "Glied 2."},
         "state": {"mode": "trajectory", "time": 6.25, "method": {"name": "dls", "lambda": 0.2},
                   "compare": true, "view": "matrices", "matrix": "damped_inverse"},
         "highlight": [{"link": 2}, {"joint": 1}, {"obstacle": 1}, {"limit_buffer": 3},
                       {"target": true}, {"matrix": "J_e"}],
         "watch": {"en": "Play.", "de": "Abspielen."},
         "exercise": {"id": "base-1", "question": "Where?", "answer": "final_position",
                      "reading": "As planned."}},
        {"title": "Live", "text": "Drag.", "state": {"mode": "live", "view": "self_motion"}},
        {"title": "Count", "text": "r = n - m.",
         "exercise": {"id": "base-2", "question": {"en": "r?", "de": "r?"},
                      "answer": "degree_of_redundancy"}}]})",
                                      kCompareList);
  const Scenario scenario = parseScenario(text, "lesson.json");
  const std::string written = toJson(scenario);
  const Scenario again = parseScenario(written, "again.json");
  EXPECT_TRUE(sameScenario(scenario, again));
  EXPECT_EQ(toJson(again), written);
  ASSERT_TRUE(again.lesson);
  ASSERT_EQ(again.lesson->steps.size(), 3u);
  EXPECT_EQ(again.lesson->steps[0].text.in("de"), "Glied 2.");
  EXPECT_EQ(again.lesson->steps[0].state.time, 6.25);
  EXPECT_EQ(again.lesson->steps[0].highlights.size(), 6u);
  EXPECT_EQ(again.lesson->steps[1].state.mode, LessonMode::Live);
  EXPECT_EQ(again.lesson->steps[2].exercise->answer, AnswerKind::DegreeOfRedundancy);
  EXPECT_EQ(again.lesson->steps[2].exercise->question.in("de"), "r?");

  // sameScenario() compares lessons: a changed word, a removed step, no lesson.
  Scenario changed = scenario;
  changed.lesson->steps[1].watch.english = "Watch.";
  EXPECT_FALSE(sameScenario(scenario, changed));
  changed = scenario;
  changed.lesson->steps.pop_back();
  EXPECT_FALSE(sameScenario(scenario, changed));
  changed = scenario;
  changed.lesson->steps[0].highlights[0].index = 0;
  EXPECT_FALSE(sameScenario(scenario, changed));
  changed = scenario;
  changed.lesson.reset();
  EXPECT_FALSE(sameScenario(scenario, changed));
}

// The fuzzer's seed with a lesson stays a file the reader accepts, so mutations start from a
// document that reaches the lesson's checks.
TEST(ScenarioLesson, FuzzSeedLoads) {
  const Scenario seed =
      loadScenarioFile(std::string(REDLAB_DOCS_DIR) + "/../tests/fuzz/scenario_seeds/lesson.json");
  ASSERT_TRUE(seed.lesson);
  EXPECT_EQ(seed.lesson->steps.size(), 2u);
  EXPECT_EQ(parseScenario(toJson(seed), "again").lesson->steps.size(), 2u);
}

}  // namespace
}  // namespace redlab
