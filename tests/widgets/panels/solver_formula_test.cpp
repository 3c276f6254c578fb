// The solver panel's formula line: q-dot written as dq/dt, as the rest of the app
// writes it, because a q with a combining dot above is not drawn by many fonts; every method's
// line keeps its equations, and the methods beyond the chapter name their paper.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>

#include <string>

#include "document/scene_document.h"
#include "panels/solver_panel.h"
#include "redlab/methods/method_description.h"

namespace redlab::gui {
namespace {

const QChar kCombiningDotAbove(0x0307);

TEST(SolverFormula, ReadableRatesWritesEveryDottedQAsDqDt) {
  EXPECT_EQ(readableRates(QString::fromUtf8("q̇ = q̇_N + (J W)⁺(s ẋ − J q̇_N), lo ≤ q̇ ≤ hi")),
            QString::fromUtf8("dq/dt = dq_N/dt + (J W)⁺(s ẋ − J dq_N/dt), lo ≤ dq/dt ≤ hi"));
  EXPECT_EQ(readableRates(QString::fromUtf8("q̇_max")), QString("dq_max/dt"));
  // Text without a dotted q, and the precomposed x-dot and z-dot, stay as they are.
  const QString plain = QString::fromUtf8("Eq. 2.15-2.17, ẋ and ż, q_1");
  EXPECT_EQ(readableRates(plain), plain);
}

TEST(SolverFormula, EveryMethodsLineIsReadableAndKeepsItsEquations) {
  SceneDocument document;
  SolverPanel panel(document);
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    ResolverSettings settings = document.settings();
    settings.method = info.method;
    ASSERT_TRUE(document.setSettings(settings).isEmpty());
    ASSERT_EQ(panel.methodBox()->currentData().toInt(), static_cast<int>(info.method));
    const QString line = panel.equationsLabel()->text();
    EXPECT_FALSE(line.contains(kCombiningDotAbove)) << line.toStdString();
    EXPECT_TRUE(line.startsWith(formulaLine(info))) << line.toStdString();
    // The description itself, which `methods --json` prints, is the text made readable.
    const QString equations = QString::fromUtf8(info.equations);
    EXPECT_EQ(readableRates(equations).count("/dt"), equations.count(kCombiningDotAbove));
    if (info.reference[0] != '\0') {
      EXPECT_TRUE(line.startsWith("dq/dt = ")) << line.toStdString();
      EXPECT_TRUE(line.contains(QString::fromUtf8(info.reference))) << line.toStdString();
    } else {
      EXPECT_TRUE(line.startsWith(equations)) << "the chapter's methods cite equation numbers";
    }
  }
}

TEST(SolverFormula, TheRateBoundRowIsNamedWithoutACombiningDot) {
  SceneDocument document;
  ResolverSettings settings = document.settings();
  settings.method = Method::SaturationInNullSpace;
  ASSERT_TRUE(document.setSettings(settings).isEmpty());
  SolverPanel panel(document);
  bool found = false;
  for (const QLabel* label : panel.findChildren<QLabel*>()) {
    EXPECT_FALSE(label->text().contains(kCombiningDotAbove)) << label->text().toStdString();
    found = found || label->text() == "max |dq/dt|";
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace redlab::gui
