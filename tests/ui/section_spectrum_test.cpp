// The stroboscopic section, the spectrum and the response class of a live run against closed
// forms: a linear chain (β = 0) settles on the linear steady state X_i = Re(Z_i e^{iΩτ}) (one
// section point, one spectral line at Ω of amplitude |Z_i|, "period-1"); a Duffing chain has
// its 3Ω harmonic, as core's spectrum of the same run has it; Ueda's 1/3 subharmonic is
// "period-3", three section points and a line at Ω/3; hidden plots are not redrawn.
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <complex>

#include "LyapunovPanel.hpp"
#include "MainWindow.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/model/model.hpp"
#include "chainlab/model/modes.hpp"
#include "main_window_test_support.hpp"
#include "plots/SectionPlot.hpp"
#include "plots/SpectrumPlot.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

constexpr int kSectionTab = 5, kSpectrumTab = 6;  // in MainWindow::plots()

// Damped enough to settle to 1e-10 within 300 periods (as core's section test).
Scenario linearChain(int periods) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.2;
    s.excitation.Omega = 1.3;
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    s.run.samplesPerPeriod = 64;
    // Half a step past the last sample of the last period: the run ends on index periods·S − 1.
    const double h = s.excitation.period() / 64;
    s.run.tauEnd = (periods * 64 - 0.5) * h;
    return s;
}

// Ueda's oscillator u'' + k u' + u³ = B cos τ in u = X_1 − X_0 (one mass, a left link only),
// from u = 2.5, u' = 0.
Scenario ueda(double k, double B) {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.n = 1;
    s.chain.links.alphaLeft = {0.0};
    s.chain.links.alphaRight = {0.0};
    s.chain.links.betaLeft = {1.0};
    s.chain.links.betaRight = {0.0};
    s.chain.links.gammaLeft = {k};
    s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = B;
    s.excitation.Omega = 1.0;
    s.initialX = {2.5 + B};  // X_0(0) = a0
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    return s;
}

// The final analysis (of the window ending at the run's last sample).
bool awaitFinalAnalysis(MainWindow& w) {
    return QTest::qWaitFor(
        [&] {
            const AnalysisResultPtr& a = w.analysis().latest();
            return a && !w.analysis().busy() && a->tauTo >= w.controller().store().lastTau() - 1e-9;
        },
        30000);
}

}  // namespace

class SectionSpectrumTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void docksAreTabbedBesideTheirNeighbours() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* section = w.findChild<QDockWidget*>(QStringLiteral("SectionDock"));
        auto* spectrum = w.findChild<QDockWidget*>(QStringLiteral("SpectrumDock"));
        QVERIFY(section && spectrum);
        QCOMPARE(section->windowTitle(), QStringLiteral("Section"));
        QCOMPARE(spectrum->windowTitle(), QStringLiteral("Spectrum"));
        QVERIFY(w.tabifiedDockWidgets(section).contains(
            w.findChild<QDockWidget*>(QStringLiteral("PhaseDock"))));
        // The section's tab follows the phase portrait's, the spectrum's the correlation's.
        QStringList tabs;
        for (QTabBar* bar : w.findChildren<QTabBar*>())
            if (bar->count() > tabs.size()) {
                tabs.clear();
                for (int k = 0; k < bar->count(); ++k) tabs << bar->tabText(k);
            }
        QCOMPARE(tabs.indexOf(QStringLiteral("Section")),
                 tabs.indexOf(QStringLiteral("Phase portrait")) + 1);
        QCOMPARE(tabs.indexOf(QStringLiteral("Spectrum")),
                 tabs.indexOf(QStringLiteral("Correlation")) + 1);
        QCOMPARE(w.plots()[kSectionTab]->title(), QStringLiteral("Section"));
        QCOMPARE(w.plots()[kSpectrumTab]->title(), QStringLiteral("Spectrum"));
        // Axis labels with the oscillator's symbol.
        auto* plot = qobject_cast<SectionPlot*>(w.plots()[kSectionTab]);
        w.raisePlot(kSectionTab);
        w.refreshAll();
        QVERIFY(plot->xAxis->label().startsWith(QStringLiteral("X")));
        QVERIFY2(plot->yAxis->label().contains(QStringLiteral("/dτ")),
                 qPrintable(plot->yAxis->label()));
        auto* spec = qobject_cast<SpectrumPlot*>(w.plots()[kSpectrumTab]);
        QCOMPARE(spec->xAxis->label(), QStringLiteral("ω (τ⁻¹)"));
        QCOMPARE(spec->yAxis->scaleType(), QCPAxis::stLogarithmic);
    }

    void linearChainSectionIsTheLinearSteadyState() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const int periods = 330;
        const Scenario s = linearChain(periods);
        QVERIFY(testing::runToEnd(w, s));
        QVERIFY(awaitFinalAnalysis(w));
        w.raisePlot(kSectionTab);
        auto* section = qobject_cast<SectionPlot*>(w.plots()[kSectionTab]);
        QTRY_VERIFY_WITH_TIMEOUT(section->hasData(), 10000);
        const std::vector<std::complex<double>> Z =
            linearResponse(s.buildChain(), s.excitation.a0, s.excitation.Omega);
        const double T = s.excitation.period();
        for (std::size_t i = 1; i <= 3; ++i) {
            section->setOscillator(i);
            const std::vector<SectionPlot::Point> points = section->shownPoints();
            // One point per period k = 0..periods−1, none missed (every chunk was looked at).
            QCOMPARE(points.size(), std::size_t(periods));
            const std::complex<double> z = Z[i - 1];
            const std::complex<double> v = std::complex<double>(0, s.excitation.Omega) * z;
            double worst = 0.0;
            for (std::size_t p = 0; p < points.size(); ++p) {
                QCOMPARE(points[p].period, static_cast<long long>(p));
                QVERIFY(std::abs(points[p].tau - double(p) * T) < 1e-9);
                if (p >= 300)
                    worst = std::max({worst, std::abs(points[p].X - z.real()),
                                      std::abs(points[p].V - v.real())});
            }
            QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
            // The first point is the initial state, far from it: the points converge.
            QVERIFY(std::abs(points.front().X - z.real()) > 1e-3);
        }
        // Skipping the transient drops the points before it.
        section->setSkipPeriods(300);
        QCOMPARE(section->shownPoints().size(), std::size_t(periods - 300));
        QCOMPARE(section->shownPoints().front().period, 300ll);
        // The phase control moves the point round the ellipse: φ = 0.3 snaps to 19/64.
        section->setPhase(0.3);
        QCOMPARE(section->phase(), 19.0 / 64.0);
        const std::complex<double> rotation = std::polar(1.0, 2 * M_PI * 19.0 / 64.0);
        section->setOscillator(3);
        const std::vector<SectionPlot::Point> moved = section->shownPoints();
        QVERIFY(moved.size() >= 20);  // from the store's full-resolution periods
        for (const SectionPlot::Point& p : moved) {
            const std::complex<double> z = Z[2] * rotation;
            QVERIFY(std::abs(p.tau - (double(p.period) + 19.0 / 64.0) * T) < 1e-9);
            QVERIFY2(std::abs(p.X - z.real()) < 1e-6, qPrintable(QString::number(p.X)));
            QVERIFY(std::abs(p.V - (std::complex<double>(0, s.excitation.Omega) * z).real()) <
                    1e-6);
        }
        QVERIFY(std::abs(moved.back().X - section->shownPoints().back().X) < 1e-15);
        QVERIFY(std::abs(Z[2].real() - (Z[2] * rotation).real()) > 1e-2);  // it did move

        // The status bar's response class.
        auto* response = w.findChild<QLabel*>(QStringLiteral("responseLabel"));
        QVERIFY(response);
        QTRY_COMPARE(response->text(), QStringLiteral("response: period-1"));
        QVERIFY(response->toolTip().contains(QStringLiteral("mismatch")));

        // The spectrum: one line at Ω of amplitude |Z_i|, nothing else above 1e-6 of it.
        w.raisePlot(kSpectrumTab);
        auto* spectrum = qobject_cast<SpectrumPlot*>(w.plots()[kSpectrumTab]);
        QTRY_VERIFY_WITH_TIMEOUT(spectrum->hasData(), 10000);
        QCOMPARE(spectrum->spectrum()->periods, s.analysis.windowPeriods);
        for (std::size_t i = 1; i <= 3; ++i) {
            spectrum->setOscillator(i);
            const std::vector<SpectralPeak>& peaks = spectrum->peaks();
            QCOMPARE(peaks.size(), std::size_t(1));
            QVERIFY(peaks.front().isHarmonic);
            QVERIFY(std::abs(peaks.front().omega - s.excitation.Omega) < 1e-12);
            QVERIFY2(std::abs(peaks.front().amplitude - std::abs(Z[i - 1])) < 1e-6,
                     qPrintable(QString::number(peaks.front().amplitude - std::abs(Z[i - 1]))));
            const std::vector<double>& a = spectrum->spectrum()->amplitude[i - 1];
            for (std::size_t k = 0; k < a.size(); ++k)
                if (k != std::size_t(s.analysis.windowPeriods))
                    QVERIFY2(a[k] < 1e-6 * peaks.front().amplitude, qPrintable(QString::number(k)));
        }
        QVERIFY(spectrum->harmonicLabels().contains(QStringLiteral("Ω")));
        QVERIFY(spectrum->peakText().contains(QStringLiteral("Ω")));
    }

    void duffingSpectrumHasItsThirdHarmonic() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        Scenario s = testing::testScenario();
        // Long enough for the transient (a line at Ω/4, 0.05 at 150 periods) to fall below 3Ω.
        const int periods = 800;
        const double h = s.excitation.period() / s.run.samplesPerPeriod;
        s.run.tauEnd = (periods * s.run.samplesPerPeriod - 0.5) * h;
        QVERIFY(testing::runToEnd(w, s));
        QVERIFY(awaitFinalAnalysis(w));
        w.raisePlot(kSpectrumTab);
        auto* plot = qobject_cast<SpectrumPlot*>(w.plots()[kSpectrumTab]);
        QTRY_VERIFY_WITH_TIMEOUT(plot->hasData() && plot->spectrum()->bins() > 0, 10000);
        QVERIFY(plot->harmonicLabels().contains(QStringLiteral("3Ω")));
        // Core's spectrum of the same run over the same periods, integrated on its own.
        SpectrumSettings settings;
        settings.periods = s.analysis.windowPeriods;
        settings.transientPeriods = periods - settings.periods;
        const SpectrumRun reference = runSpectrum(s, settings);
        QVERIFY2(reference.finished, reference.message.c_str());
        const AmplitudeSpectrum& live = *plot->spectrum();
        for (std::size_t i = 1; i <= 3; ++i) {
            plot->setOscillator(i);
            const double one = live.harmonic(i - 1, 1), three = live.harmonic(i - 1, 3);
            QVERIFY2(three > 1e-4 * one, qPrintable(QString::number(three / one)));
            for (int harmonic : {1, 3})
                QVERIFY(std::abs(live.harmonic(i - 1, harmonic) -
                                 reference.spectrum.harmonic(i - 1, harmonic)) < 1e-8 * one);
            const auto& peaks = plot->peaks();
            QVERIFY(std::any_of(peaks.begin(), peaks.end(), [](const SpectralPeak& p) {
                return p.isHarmonic && std::lround(p.harmonic) == 3;
            }));
            QVERIFY(plot->toolTip().contains(QStringLiteral("3Ω")));
        }
    }

    // Ueda's attractor (k = 0.05, B = 7.5): the window's points alone say "not periodic"; once
    // the Lyapunov tab has the exponent of this scenario (λ1 ≈ 0.10) the status bar says
    // chaotic, and an edit of the scenario withdraws it.
    void uedasAttractorIsChaoticOnceTheLyapunovTabHasItsExponent() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        Scenario s = ueda(0.05, 7.5);
        s.run.tauEnd = 200 * s.excitation.period();
        QVERIFY(testing::runToEnd(w, s));
        QVERIFY(awaitFinalAnalysis(w));
        auto* response = w.findChild<QLabel*>(QStringLiteral("responseLabel"));
        QTRY_VERIFY(response->text() != QStringLiteral("response: –"));
        QVERIFY2(!response->text().contains(QStringLiteral("period-")) &&
                     !response->text().contains(QStringLiteral("chaotic")),
                 qPrintable(response->text()));
        auto* lyapunov = w.findChild<LyapunovPanel*>();
        QVERIFY(lyapunov);
        lyapunov->transientBox()->setValue(50);
        lyapunov->periodsBox()->setValue(600);
        QSignalSpy done(lyapunov, &LyapunovPanel::finished);
        QVERIFY(lyapunov->start());
        QVERIFY(done.wait(60000));
        QVERIFY2(lyapunov->result().finished, lyapunov->result().message.c_str());
        QVERIFY(std::abs(lyapunov->result().exponents.front() - 0.10) < 0.03);
        QTRY_COMPARE(response->text(), QStringLiteral("response: chaotic"));
        QVERIFY(response->toolTip().contains(QStringLiteral("λ₁")));
        // Another forcing: the exponent is not this system's.
        Scenario other = s;
        other.excitation.a0 = 7.4;
        other.initialX = {2.5 + 7.4};
        QVERIFY(testing::runToEnd(w, other));
        QVERIFY(awaitFinalAnalysis(w));
        QTRY_VERIFY(!response->text().contains(QStringLiteral("chaotic")));
    }

    void uedasSubharmonicIsPeriodThreeEverywhere() {
        // u'' + 0.1 u' + u³ = 6 cos τ from u = 2.5: Ueda's 1/3 subharmonic (core's window test).
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        Scenario s = ueda(0.1, 6.0);
        s.analysis.windowPeriods = 30;  // a multiple of 3: Ω/3 falls on a bin
        const int periods = 400;
        const double h = s.excitation.period() / s.run.samplesPerPeriod;
        s.run.tauEnd = (periods * s.run.samplesPerPeriod - 0.5) * h;
        QVERIFY(testing::runToEnd(w, s));
        QVERIFY(awaitFinalAnalysis(w));
        auto* response = w.findChild<QLabel*>(QStringLiteral("responseLabel"));
        QTRY_COMPARE(response->text(), QStringLiteral("response: period-3"));
        // The section: three points visited in turn.
        w.raisePlot(kSectionTab);
        auto* section = qobject_cast<SectionPlot*>(w.plots()[kSectionTab]);
        section->setSkipPeriods(periods - 30);
        QTRY_VERIFY_WITH_TIMEOUT(section->hasData(), 10000);
        const std::vector<SectionPlot::Point> p = section->shownPoints();
        QCOMPARE(p.size(), std::size_t(30));
        double scale = 0.0;
        for (const SectionPlot::Point& q : p) scale = std::max(scale, std::hypot(q.X, q.V));
        for (std::size_t k = 0; k + 3 < p.size(); ++k) {
            QVERIFY(std::hypot(p[k + 3].X - p[k].X, p[k + 3].V - p[k].V) < 1e-4 * scale);
            QVERIFY(std::hypot(p[k + 1].X - p[k].X, p[k + 1].V - p[k].V) > 1e-2 * scale);
        }
        // The spectrum: a line at Ω/3, not a harmonic, among the largest.
        w.raisePlot(kSpectrumTab);
        auto* spectrum = qobject_cast<SpectrumPlot*>(w.plots()[kSpectrumTab]);
        QTRY_VERIFY_WITH_TIMEOUT(spectrum->hasData(), 10000);
        const std::vector<SpectralPeak>& peaks = spectrum->peaks();
        QVERIFY(peaks.size() >= 2);
        const auto third = std::find_if(peaks.begin(), peaks.end(), [](const SpectralPeak& q) {
            return std::abs(q.harmonic - 1.0 / 3.0) < 1e-12;
        });
        QVERIFY(third != peaks.end());
        QVERIFY(!third->isHarmonic);
        QVERIFY(third->amplitude > 1e-2 * peaks.front().amplitude);
        QVERIFY(spectrum->peakText().contains(QStringLiteral("0.3333 Ω")));
    }

    void hiddenPlotsAreNotRedrawnAndTheWindowStaysResponsive() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* section = qobject_cast<SectionPlot*>(w.plots()[kSectionTab]);
        auto* spectrum = qobject_cast<SpectrumPlot*>(w.plots()[kSpectrumTab]);
        Scenario s = testing::testScenario();
        w.openScenario(s);
        w.controller().setRunForever(true);
        const quint64 sectionDraws = section->draws(), spectrumDraws = spectrum->draws();
        const quint64 frames = w.refreshCount();
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.refreshCount() > frames + 20 && w.analysis().latest(), 20000);
        QCOMPARE(section->draws(), sectionDraws);  // the time series is in front
        QCOMPARE(spectrum->draws(), spectrumDraws);
        // Raised: drawn on the refresh timer, with every period's point so far.
        w.raisePlot(kSectionTab);
        QTRY_VERIFY_WITH_TIMEOUT(section->hasData() && section->draws() > sectionDraws, 10000);
        // The event loop keeps its pace while the section is on screen and the run goes on.
        QElapsedTimer clock;
        clock.start();
        qint64 last = 0, longest = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, this, [&] {
            longest = std::max(longest, clock.elapsed() - last);
            last = clock.elapsed();
        });
        ticker.start(10);
        QTest::qWait(1500);
        ticker.stop();
        QVERIFY2(longest < 400, qPrintable(QString::number(longest)));
        const double T = s.excitation.period();
        const std::vector<SectionPlot::Point> points = section->shownPoints();
        QVERIFY(!points.empty());
        const long long reached = static_cast<long long>(w.controller().store().lastTau() / T);
        QVERIFY(points.back().period <= reached);
        QVERIFY2(points.back().period >= reached - 2 || points.size() == SectionPlot::kMaxPoints,
                 qPrintable(QString::number(points.back().period)));
        // Consecutive periods: no point missed while the plot was hidden.
        for (std::size_t p = 1; p < points.size(); ++p)
            QCOMPARE(points[p].period, points[p - 1].period + 1);
        w.raisePlot(kSpectrumTab);
        QTRY_VERIFY_WITH_TIMEOUT(spectrum->hasData() && spectrum->draws() > spectrumDraws, 10000);
        w.controller().pause();
        QTRY_VERIFY(!w.controller().isRunning());
    }
};

QTEST_MAIN(SectionSpectrumTest)
#include "section_spectrum_test.moc"
