// The Lyapunov dock on the offscreen platform: a real run of a damped linear oscillator shows
// both exponents at −γ/2 (the real part of its eigenvalues) with the Liouville sum, and exports
// them; bad settings name their field and start nothing; Cancel ends a long run promptly and
// leaves the dock usable; in the main window the dock is a tab beside the plots and runs the
// window's current scenario.
#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "LyapunovPanel.hpp"
#include "MainWindow.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// u = X_1 − X_0 obeys u'' + γ u' + u = a0 Ω² cos Ωτ: J has the eigenvalues −γ/2 ± i√(1 − γ²/4),
// so both exponents are −γ/2 and their sum is trace J = −γ.
constexpr double kGamma = 0.1;
Scenario dampedLinearOscillator() {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.n = 1;
    s.chain.links.alphaLeft = {1.0};
    s.chain.links.alphaRight = {0.0};
    s.chain.links.betaLeft = {0.0};
    s.chain.links.betaRight = {0.0};
    s.chain.links.gammaLeft = {kGamma};
    s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = 0.5;
    s.excitation.Omega = 0.7;
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    return s;
}

double cellValue(const QTableWidget* table, int row, int column) {
    bool ok = false;
    const double v = table->item(row, column)->text().toDouble(&ok);
    return ok ? v : NAN;
}

}  // namespace

class LyapunovPanelTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void dampedLinearOscillatorShowsBothExponentsAtMinusHalfTheDamping() {
        LyapunovPanel panel;
        panel.setScenarioSource(dampedLinearOscillator);
        panel.fullSpectrumBox()->setChecked(true);
        panel.transientBox()->setValue(10);
        panel.periodsBox()->setValue(400);
        QSignalSpy done(&panel, &LyapunovPanel::finished);
        QVERIFY(panel.start());
        QVERIFY(panel.isRunning());
        QVERIFY(!panel.runButton()->isEnabled());
        QVERIFY(done.wait(60000));
        QVERIFY2(panel.result().finished, panel.result().message.c_str());
        QVERIFY(panel.runButton()->isEnabled());
        QVERIFY(!panel.cancelButton()->isEnabled());
        auto* progress = panel.findChild<QProgressBar*>();
        QCOMPARE(progress->value(), progress->maximum());
        QCOMPARE(progress->maximum(), 410);

        // As shown, to the table's 4 significant digits (−0.04999, −0.05001).
        QCOMPARE(panel.table()->rowCount(), 2);
        for (int row = 0; row < 2; ++row) {
            const double shown = cellValue(panel.table(), row, 1);
            QVERIFY2(std::abs(shown + kGamma / 2) < 1e-4, qPrintable(QString::number(shown)));
            QVERIFY(cellValue(panel.table(), row, 2) < 1e-3);  // the band
        }
        const LyapunovResult& r = panel.result();
        qInfo("lambda = %.9f, %.9f, band %.2e, %.2e; sum + gamma = %.1e", r.exponents[0],
              r.exponents[1], r.convergenceBand[0], r.convergenceBand[1],
              r.exponents[0] + r.exponents[1] + kGamma);
        QVERIFY(std::abs(r.exponents[0] + r.exponents[1] + kGamma) < 1e-8);
        QVERIFY(std::abs(r.traceJacobian + kGamma) < 1e-12);
        QVERIFY2(panel.summaryText().contains(QStringLiteral("regular")),
                 qPrintable(panel.summaryText()));
        QVERIFY(panel.summaryText().contains(QStringLiteral("−0.1")) ||
                panel.summaryText().contains(QStringLiteral("-0.1")));
        QCOMPARE(panel.plot()->curveCount(), 2);
        QCOMPARE(panel.plot()->graph(0)->data()->size(), 400);
        QCOMPARE(panel.plot()->graph(0)->data()->at(399)->value, r.exponents[0]);

        QTemporaryDir dir;
        QString error;
        const QString json = dir.filePath(QStringLiteral("l.json"));
        QVERIFY2(panel.exportJson(json, &error), qPrintable(error));
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const nlohmann::json j = nlohmann::json::parse(f.readAll().toStdString());
        QCOMPARE(j["lyapunov_exponents"].get<std::vector<double>>(), r.exponents);
        QCOMPARE(j["verdict"].get<std::string>(), std::string("regular"));
        QCOMPARE(j["periods"].get<int>(), 400);
        for (const char* key :
             {"convergence", "convergence_band", "sum", "trace_jacobian", "chaos_threshold",
              "finished", "transient_periods", "period", "tau_end", "solver", "wall_time_s"})
            QVERIFY2(j.contains(key), key);
        const QString csv = dir.filePath(QStringLiteral("l.csv"));
        QVERIFY2(panel.exportCsv(csv, &error), qPrintable(error));
        QFile c(csv);
        QVERIFY(c.open(QIODevice::ReadOnly));
        QCOMPARE(c.readLine().trimmed(), QByteArray("p,tau,lambda_1,lambda_2"));
        const QString png = dir.filePath(QStringLiteral("l.png"));
        QVERIFY2(panel.exportPng(png, &error), qPrintable(error));
        QCOMPARE(QImage(png).size(), QSize(1200, 800));

        // Presentation mode, as the other plots: larger fonts, thicker curves.
        const double normal = panel.plot()->graph(0)->pen().widthF();
        panel.plot()->setPresentation(true);
        QCOMPARE(panel.plot()->graph(0)->pen().widthF(), 2 * normal);
        QVERIFY(panel.plot()->xAxis->labelFont().pointSizeF() > 15.0);
    }

    void badSettingsNameTheFieldAndDoNotRun() {
        LyapunovPanel panel;
        panel.setScenarioSource(dampedLinearOscillator);
        panel.exponentsBox()->setValue(3);  // n = 1: at most 2n = 2
        QVERIFY(!panel.start());
        QVERIFY(!panel.isRunning());
        QVERIFY2(panel.problemsText().contains(QStringLiteral("Exponents m")),
                 qPrintable(panel.problemsText()));
        QVERIFY(panel.problemsText().contains(QStringLiteral("2n = 2")));
        QVERIFY(!panel.exponentsBox()->styleSheet().isEmpty());  // marked at the field
        QVERIFY(panel.runButton()->isEnabled());
        QCOMPARE(panel.table()->rowCount(), 0);

        panel.exponentsBox()->setValue(1);
        panel.periodsBox()->setValue(0);
        QVERIFY(!panel.start());
        QVERIFY2(panel.problemsText().contains(QStringLiteral("Periods accumulated")),
                 qPrintable(panel.problemsText()));
        QVERIFY(!panel.problemsText().contains(QStringLiteral("Exponents m")));
        QVERIFY(panel.exponentsBox()->styleSheet().isEmpty());

        panel.periodsBox()->setValue(10);
        panel.setScenarioSource([] { return basicScenario(20); });
        panel.fullSpectrumBox()->setChecked(true);
        QVERIFY(!panel.exponentsBox()->isEnabled());
        QVERIFY(!panel.start());
        QVERIFY2(panel.problemsText().contains(QStringLiteral("Full spectrum")),
                 qPrintable(panel.problemsText()));
        QVERIFY(!panel.isRunning());

        // The scenario's own problems, by the scenario's field.
        panel.fullSpectrumBox()->setChecked(false);
        panel.setScenarioSource([] {
            Scenario s = basicScenario(2);
            s.excitation.Omega = -1.0;
            return s;
        });
        QVERIFY(!panel.start());
        QVERIFY2(panel.problemsText().contains(QStringLiteral("Omega")),
                 qPrintable(panel.problemsText()));
    }

    void cancelEndsALongRunPromptlyAndLeavesThePanelUsable() {
        LyapunovPanel panel;
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.setScenarioSource([] { return basicScenario(50); });
        panel.exponentsBox()->setValue(4);
        panel.transientBox()->setValue(0);
        panel.periodsBox()->setValue(1000000);  // hours
        QSignalSpy done(&panel, &LyapunovPanel::finished);
        // Ctrl+Return in the form runs, Esc cancels.
        panel.periodsBox()->setFocus();
        QTest::keyClick(panel.periodsBox(), Qt::Key_Return, Qt::ControlModifier);
        QVERIFY(panel.isRunning());
        auto* progress = panel.findChild<QProgressBar*>();
        QVERIFY(progress);
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 0, 20000);
        QElapsedTimer clock;
        clock.start();
        QTest::keyClick(panel.periodsBox(), Qt::Key_Escape);
        QVERIFY(done.wait(5000));
        const qint64 ms = clock.elapsed();
        qInfo("cancelled after %lld ms", static_cast<long long>(ms));
        QVERIFY(ms < 2000);
        QVERIFY(!panel.isRunning());
        QVERIFY(!panel.result().finished);
        QVERIFY2(panel.statusText().contains(QStringLiteral("cancelled")),
                 qPrintable(panel.statusText()));
        QVERIFY(panel.runButton()->isEnabled());

        // Usable: a short run afterwards gives its own result.
        panel.setScenarioSource(dampedLinearOscillator);
        panel.exponentsBox()->setValue(1);
        panel.transientBox()->setValue(10);
        panel.periodsBox()->setValue(200);
        QVERIFY(panel.start());
        QVERIFY(done.wait(60000));
        QVERIFY(panel.result().finished);
        QCOMPARE(panel.table()->rowCount(), 1);
        QVERIFY(std::abs(cellValue(panel.table(), 0, 1) + kGamma / 2) < 2e-4);
    }

    void mainWindowHasTheDockBesideThePlotsAndRunsItsScenario() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        MainWindow w(o);
        auto* panel = w.findChild<LyapunovPanel*>();
        QVERIFY(panel);
        auto* timeSeries = w.findChild<QDockWidget*>(QStringLiteral("TimeSeriesDock"));
        QVERIFY(timeSeries);
        QVERIFY(w.tabifiedDockWidgets(timeSeries).contains(panel));
        Scenario s = dampedLinearOscillator();
        s.run.rtol = 1e-9;  // as the parameter panel may hold it
        w.openScenario(s);
        // The window's scenario (n = 1) decides what is valid: m = 3 > 2n.
        panel->exponentsBox()->setValue(3);
        QVERIFY(!panel->start());
        QVERIFY(panel->problemsText().contains(QStringLiteral("2n = 2")));
        w.setPresentationMode(true);
        QVERIFY(panel->plot()->presentation());
        w.setPresentationMode(false);
        panel->exponentsBox()->setValue(2);
        panel->transientBox()->setValue(10);
        panel->periodsBox()->setValue(400);
        QSignalSpy done(panel, &LyapunovPanel::finished);
        QVERIFY(panel->start());
        QVERIFY(done.wait(60000));
        QVERIFY2(panel->result().finished, panel->result().message.c_str());
        for (double l : panel->result().exponents)
            QVERIFY2(std::abs(l + kGamma / 2) < 2e-4, qPrintable(QString::number(l)));
    }
};

QTEST_MAIN(LyapunovPanelTest)
#include "lyapunov_panel_test.moc"
