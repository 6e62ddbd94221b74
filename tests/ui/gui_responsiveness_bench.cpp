// GUI responsiveness benchmark (not a test): while a chain of n = 100 runs as fast as
// possible, a 1 ms QTimer probe records the longest GUI-thread stall and the window's refresh
// rate is counted; then the latency of pause and of cancel (reset) is measured.
// Target: no stall over 16 ms, refresh ≥ 30 Hz, cancel within 100 ms.
// Usage: QT_QPA_PLATFORM=offscreen gui_responsiveness_bench [seconds] [n]
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFontDatabase>
#include <QStandardPaths>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "MainWindow.hpp"
#include "PlotBase.hpp"
#include "TraceStore.hpp"
#include "chainlab/model.hpp"
#include "chainview/ChainView.hpp"

using namespace chainlab;
using namespace chainlab::ui;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("ChainLabBench"));
    if (QFontDatabase::families().contains(QStringLiteral("DejaVu Sans")))
        QApplication::setFont(QFont(QStringLiteral("DejaVu Sans"), 9));
    const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
    const std::size_t n = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 100;

    MainWindow::Options options;
    options.autosave = false;
    options.restoreLayout = false;
    options.confirmations = false;
    MainWindow window(options);
    window.resize(1600, 1000);
    window.show();
    Scenario s = basicScenario(n);
    window.openScenario(s);
    window.controller().setRunForever(true);
    window.controller().setSpeed(0.0);

    // A real event loop (not a processEvents() spin, which starves the timers) for `ms`, or
    // until `done` holds (checked every millisecond).
    auto runLoop = [](int ms, const std::function<bool()>& done) {
        QEventLoop loop;
        QTimer limit, check;
        limit.setSingleShot(true);
        QObject::connect(&limit, &QTimer::timeout, &loop, &QEventLoop::quit);
        QObject::connect(&check, &QTimer::timeout, &loop, [&] {
            if (done && done()) loop.quit();
        });
        limit.start(ms);
        check.start(1);
        loop.exec();
    };
    runLoop(500, nullptr);  // let the window settle

    std::vector<double> gaps;
    QElapsedTimer probeClock;
    qint64 lastProbe = -1;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = probeClock.nsecsElapsed();
        if (lastProbe >= 0) gaps.push_back((now - lastProbe) / 1e6);
        lastProbe = now;
    });
    std::vector<double> refreshTimes;
    QElapsedTimer wall;
    QObject::connect(&window, &MainWindow::refreshed,
                     [&] { refreshTimes.push_back(wall.nsecsElapsed() / 1e9); });

    window.controller().run();
    wall.start();
    probeClock.start();
    probe.start();
    // Visit every plot tab in turn so each one's redraw cost is included.
    int tab = 0;
    QTimer tabs;
    QObject::connect(&tabs, &QTimer::timeout, [&] { window.raisePlot(++tab % 5); });
    tabs.start(static_cast<int>(seconds * 1000 / 5));
    runLoop(static_cast<int>(seconds * 1000), nullptr);
    probe.stop();
    tabs.stop();
    const double tauReached = window.controller().tau();
    const std::uint64_t samples = window.controller().store().receivedSamples();
    const double rate = window.controller().stepsPerSecond();
    const std::size_t memory = window.controller().store().memoryBytes();

    // Pause latency: from the request to the worker reporting it stopped.
    QElapsedTimer t;
    t.start();
    window.controller().pause();
    runLoop(5000, [&] { return !window.controller().isRunning(); });
    const double pauseMs = t.nsecsElapsed() / 1e6;
    // Cancel latency: a restart supersedes the running slice; the new run's first chunk shows
    // the worker came back.
    window.controller().run();
    runLoop(300, nullptr);
    t.start();
    window.controller().reset();
    window.controller().run();
    runLoop(5000, [&] { return !window.controller().store().empty(); });
    const double cancelMs = t.nsecsElapsed() / 1e6;
    window.controller().pause();
    runLoop(5000, [&] { return !window.controller().isRunning(); });

    // Where a frame's time goes: each plot redrawn and painted, and the chain view.
    std::printf("  per-frame cost (ms):");
    for (PlotBase* p : window.plots()) {
        p->setLive(true);
        QElapsedTimer c;
        c.start();
        p->replot(QCustomPlot::rpImmediateRefresh);
        std::printf(" %s %.1f;", qPrintable(p->title()), c.nsecsElapsed() / 1e6);
    }
    {
        ChainFrame frame;
        const TraceStore& st = window.controller().store();
        st.latest(frame.tau, frame.x0, frame.X, frame.V);
        QElapsedTimer c;
        c.start();
        for (int k = 0; k < 10; ++k) {
            frame.tau += 0.01;
            window.chainView()->showFrame(frame);
            window.chainView()->repaint();
        }
        std::printf(" chain view %.1f\n", c.nsecsElapsed() / 1e7);
    }

    std::sort(gaps.begin(), gaps.end());
    const double maxGap = gaps.empty() ? 0.0 : gaps.back();
    const double p99 = gaps.empty() ? 0.0 : gaps[gaps.size() * 99 / 100];
    const double stall = std::max(0.0, maxGap - 1.0);
    std::size_t over16 = 0;
    for (double g : gaps) over16 += g > 17.0;
    // Refresh rate over the middle of the run (after the first second of filling the buffers).
    double refreshHz = 0.0;
    if (refreshTimes.size() > 2)
        refreshHz = (refreshTimes.size() - 1) / (refreshTimes.back() - refreshTimes.front());
    double worstFrame = 0.0;
    for (std::size_t k = 1; k < refreshTimes.size(); ++k)
        worstFrame = std::max(worstFrame, refreshTimes[k] - refreshTimes[k - 1]);

    std::printf("gui_responsiveness_bench: n = %zu, %.1f s as fast as possible\n", n, seconds);
    std::printf("  simulated: tau = %.1f, %llu samples, %.3g steps/s, store %.1f MB\n", tauReached,
                static_cast<unsigned long long>(samples), rate, memory / 1048576.0);
    std::printf(
        "  GUI probe (1 ms timer): %zu ticks, longest gap %.2f ms (stall %.2f ms), "
        "p99 %.2f ms, gaps > 17 ms: %zu\n",
        gaps.size(), maxGap, stall, p99, over16);
    std::printf("  plot refresh: %.1f Hz (%zu refreshes), longest interval %.1f ms\n", refreshHz,
                refreshTimes.size(), worstFrame * 1e3);
    std::printf("  pause latency %.1f ms, cancel+restart latency %.1f ms\n", pauseMs, cancelMs);
    std::printf("  targets: stall <= 16 ms: %s; refresh >= 30 Hz: %s\n",
                stall <= 16 ? "met" : "MISSED", refreshHz >= 30 ? "met" : "MISSED");
    return 0;
}
