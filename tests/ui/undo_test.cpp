// Undo and redo of parameter edits: each edit is one command named after its field, a drag of
// one field is one command, undo restores the scenario field by field in every control that
// shows it (panel, chain view toggle and caption, the controller's run), redo re-applies it, and
// the undo of a preset load brings back the scenario before it.
#include <QAction>
#include <QCheckBox>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "MainWindow.hpp"
#include "NumberField.hpp"
#include "ParameterHistory.hpp"
#include "ParameterPanel.hpp"
#include "chainview/ChainView.hpp"
#include "main_window_test_support.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

QString chainCaption(const ChainView& view) {
    const ChainGeometry g =
        buildChainGeometry(view.currentFrame(), {}, SceneStyle{}, QSizeF(900, 300));
    for (const TextLabel& label : g.labels)
        if (label.text.contains(QLatin1String("dry friction"))) return label.text;
    return QString();
}

QAction* actionNamed(const MainWindow& w, const char* name) {
    return w.findChild<QAction*>(QLatin1String(name));
}

}  // namespace

class UndoTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir presets_;

    // Every control that shows the scenario's values agrees with `expected`.
    static void expectShown(MainWindow& w, const Scenario& expected) {
        const Scenario s = w.panel()->scenario();
        QCOMPARE(s.chain.n, expected.chain.n);
        QCOMPARE(s.chain.alpha, expected.chain.alpha);
        QCOMPARE(s.chain.beta, expected.chain.beta);
        QCOMPARE(s.chain.gamma, expected.chain.gamma);
        QCOMPARE(s.excitation.a0, expected.excitation.a0);
        QCOMPARE(s.excitation.Omega, expected.excitation.Omega);
        QCOMPARE(s.friction.enabled, expected.friction.enabled);
        QCOMPARE(s.friction.mu, expected.friction.mu);
        QCOMPARE(s.friction.eta, expected.friction.eta);
        QCOMPARE(s.initialX, expected.initialX);
        QCOMPARE(s.run.tauEnd, expected.run.tauEnd);
        QCOMPARE(s.run.samplesPerPeriod, expected.run.samplesPerPeriod);
        QVERIFY(sameScenario(s, expected));
        QCOMPARE(w.panel()->omegaField()->exact(), expected.excitation.Omega);
        QCOMPARE(w.panel()->a0Field()->exact(), expected.excitation.a0);
        QCOMPARE(w.panel()->nField()->value(), static_cast<int>(expected.chain.n));
        auto* toggle = w.chainView()->findChild<QCheckBox*>(QStringLiteral("frictionToggle"));
        QVERIFY(toggle);
        QCOMPARE(toggle->isChecked(), expected.friction.enabled);
        QCOMPARE(w.chainView()->friction().enabled, expected.friction.enabled);
        QVERIFY(chainCaption(*w.chainView())
                    .contains(expected.friction.enabled ? QLatin1String("dry friction on")
                                                        : QLatin1String("dry friction off")));
        // The run takes the restored values too.
        QCOMPARE(w.controller().scenario().excitation.Omega, expected.excitation.Omega);
        QCOMPARE(w.controller().scenario().excitation.a0, expected.excitation.a0);
        QCOMPARE(w.controller().scenario().friction.enabled, expected.friction.enabled);
    }

  private slots:
    void initTestCase() {
        testing::isolate();
        QVERIFY(presets_.isValid());
        Scenario other = testing::testScenario();
        other.title = "Five oscillators";
        other.chain.n = 5;
        other.excitation.Omega = 0.4;
        other.initialX = {0.1};
        testing::writePreset(presets_.path(), QStringLiteral("test-five"), other);
        qputenv("CHAINLAB_PRESET_DIR", presets_.path().toUtf8());
    }

    void changeIsNamedAfterItsField() {
        Scenario a = basicScenario(3), b = a;
        b.excitation.Omega = 2.07364;
        ScenarioChange c = describeChange(a, b);
        QCOMPARE(c.key, std::string("/excitation/Omega"));
        QCOMPARE(c.text, QStringLiteral("Ω = 2.074"));
        b = a;
        b.friction.enabled = !a.friction.enabled;
        QCOMPARE(describeChange(a, b).text, b.friction.enabled
                                                ? QStringLiteral("dry friction on")
                                                : QStringLiteral("dry friction off"));
        b.excitation.a0 = a.excitation.a0 + 1.0;
        c = describeChange(a, b);
        QVERIFY(c.key.empty());  // two fields: no merging with either
        QCOMPARE(c.text, QStringLiteral("a0, dry friction"));
        QVERIFY(describeChange(a, a).text.isEmpty());
    }

    void threeEditsUndoTwiceRedoOnce() {
        MainWindow w(testing::quietWindowOptions());
        QUndoStack* stack = w.history()->stack();
        QCOMPARE(stack->count(), 0);  // the start-up scenario is no step
        const Scenario start = w.panel()->scenario();
        QVERIFY(!start.friction.enabled);

        // Ω dragged over three values: one command, named after the last.
        for (double omega : {2.1, 2.2, 2.3}) w.panel()->omegaField()->setValue(omega);
        QCOMPARE(stack->count(), 1);
        QCOMPARE(actionNamed(w, "undoAction")->text(), QStringLiteral("Undo Ω = 2.3"));
        w.panel()->a0Field()->setValue(1.75);
        w.chainView()->findChild<QCheckBox*>(QStringLiteral("frictionToggle"))->click();
        QCOMPARE(stack->count(), 3);
        QCOMPARE(actionNamed(w, "undoAction")->text(), QStringLiteral("Undo dry friction on"));

        Scenario edited = start;
        edited.excitation.Omega = 2.3;
        edited.excitation.a0 = 1.75;
        edited.friction.enabled = true;
        expectShown(w, edited);

        actionNamed(w, "undoAction")->trigger();
        actionNamed(w, "undoAction")->trigger();
        Scenario expected = start;
        expected.excitation.Omega = 2.3;  // only the first edit is left
        expectShown(w, expected);
        QCOMPARE(actionNamed(w, "redoAction")->text(), QStringLiteral("Redo a0 = 1.75"));
        QVERIFY(actionNamed(w, "redoAction")->shortcuts().contains(QKeySequence("Ctrl+Y")));
        QVERIFY(actionNamed(w, "redoAction")->shortcuts().contains(QKeySequence("Ctrl+Shift+Z")));
        QCOMPARE(actionNamed(w, "undoAction")->shortcut(), QKeySequence(QKeySequence::Undo));

        actionNamed(w, "redoAction")->trigger();
        expected.excitation.a0 = 1.75;
        expectShown(w, expected);

        // An edit after an undo starts a new step rather than extending the redone one.
        w.panel()->a0Field()->setValue(2.0);
        QCOMPARE(stack->count(), 3);
        QVERIFY(!stack->canRedo());  // the friction toggle's redo is gone
        actionNamed(w, "undoAction")->trigger();
        expectShown(w, expected);
        // Undo to the start and the scenario is the start-up one again.
        actionNamed(w, "undoAction")->trigger();
        actionNamed(w, "undoAction")->trigger();
        expectShown(w, start);
        QVERIFY(!stack->canUndo());
    }

    void undoOfPresetLoadRestoresThePreviousScenario() {
        MainWindow w(testing::quietWindowOptions());
        w.panel()->omegaField()->setValue(1.9);
        Scenario before = w.panel()->scenario();
        QVERIFY(w.loadPreset(QStringLiteral("test-five")));
        QCOMPARE(w.panel()->scenario().chain.n, std::size_t(5));
        QCOMPARE(w.controller().scenario().chain.n, std::size_t(5));
        QVERIFY(actionNamed(w, "undoAction")->text().contains(QLatin1String("Five oscillators")));
        actionNamed(w, "undoAction")->trigger();
        expectShown(w, before);
        QCOMPARE(w.controller().scenario().chain.n, std::size_t(3));
        actionNamed(w, "redoAction")->trigger();
        QCOMPARE(w.panel()->scenario().chain.n, std::size_t(5));
        QCOMPARE(w.panel()->omegaField()->exact(), 0.4);
        QCOMPARE(w.controller().scenario().excitation.Omega, 0.4);
    }
};

QTEST_MAIN(UndoTest)
#include "undo_test.moc"
