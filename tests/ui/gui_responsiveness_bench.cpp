// GUI responsiveness benchmark (not a test): while a chain of n oscillators runs as fast as
// possible, a 1 ms QTimer probe records the longest GUI-thread stall and the window's refresh
// rate is counted; then the latency of pause and of cancel (reset) is measured. By default for
// n = 100 and then n = 3. Targets: no stall over 16 ms, refresh ≥ 30 Hz, cancel within 100 ms;
// and the 60 Hz ones: refresh ≥ 58 Hz (the frame clock runs at the screen's rate, 60 Hz
// offscreen) with no stall over 8 ms while the store holds CHAINLAB_BENCH_BUFFERED samples
// (default 1e7; the run fills them first, for at most CHAINLAB_BENCH_FILL_S seconds, default 300).
// The rss mode runs the window until its trace holds `samples` samples and prints the peak
// RSS of the process (VmHWM) along the way (it may not grow without bound with τ_end).
// Usage: QT_QPA_PLATFORM=offscreen gui_responsiveness_bench [seconds] [n ...]
//        QT_QPA_PLATFORM=offscreen gui_responsiveness_bench rss [samples] [n]
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFontDatabase>
#include <QStandardPaths>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "MainWindow.hpp"
#include "chainlab/model/model.hpp"
#include "chainview/ChainView.hpp"
#include "live/TraceStore.hpp"
#include "plots/PlotBase.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// With CHAINLAB_BENCH_SLOW set: the GUI events (over 0.3 ms of CPU) since the last probe tick,
// and those of the longest gaps and of the costliest (GUI CPU), to tell what a stall is made of.
struct EventCost {
    QString what;
    double cpuMs;
};
std::vector<EventCost> eventsSinceProbe;
struct GapRecord {
    double wallMs = 0.0, cpuMs = 0.0;
    double queuedMs = -1.0;  // runnable but waiting for a core (-1: not known)
    std::vector<EventCost> events;
};
std::vector<GapRecord> worstGaps;      // the 3 longest, longest first
std::vector<GapRecord> costliestGaps;  // the 3 of most GUI CPU, costliest first

// Keeps `gap` among the 3 first of `records` by `key`.
void keepWorst(std::vector<GapRecord>& records, const GapRecord& gap, double GapRecord::*key) {
    if (records.size() < 3 || gap.*key > records.back().*key) {
        records.push_back(gap);
        std::sort(records.begin(), records.end(),
                  [key](const GapRecord& a, const GapRecord& b) { return a.*key > b.*key; });
        if (records.size() > 3) records.pop_back();
    }
}

void noteGap(double wallMs, double cpuMs, double queuedMs) {
    const GapRecord gap{wallMs, cpuMs, queuedMs, eventsSinceProbe};
    keepWorst(worstGaps, gap, &GapRecord::wallMs);
    keepWorst(costliestGaps, gap, &GapRecord::cpuMs);
    eventsSinceProbe.clear();
}

// A field of /proc/self/status in MB (VmHWM: peak resident set, VmRSS: now).
double procStatusMB(const char* field) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::size_t len = std::strlen(field);
    while (std::getline(in, line))
        if (line.compare(0, len, field) == 0 && line.size() > len && line[len] == ':')
            return std::atof(line.c_str() + len + 1) / 1024.0;  // kB
    return -1.0;
}

// CPU time of the calling thread: unlike wall time, not inflated by a busy machine.
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// The calling thread's time runnable on a run queue but not running (the kernel's schedstat
// run_delay), through a descriptor opened once on that thread; -1 where the kernel has none.
class QueueWait {
  public:
    QueueWait() : fd_(::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC)) {}
    ~QueueWait() {
        if (fd_ >= 0) ::close(fd_);
    }
    QueueWait(const QueueWait&) = delete;
    QueueWait& operator=(const QueueWait&) = delete;
    double ms() const {
        char text[96];
        const ssize_t got = fd_ >= 0 ? ::pread(fd_, text, sizeof text - 1, 0) : -1;
        if (got <= 0) return -1.0;
        text[got] = '\0';
        unsigned long long running = 0, waiting = 0;
        if (std::sscanf(text, "%llu %llu", &running, &waiting) != 2) return -1.0;
        return static_cast<double>(waiting) / 1e6;
    }

  private:
    int fd_;
};

long involuntarySwitches() {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    return u.ru_nivcsw;
}

// Page faults of the calling thread: fresh memory costs one per 4 kB, expensive on a VM.
long minorFaults() {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    return u.ru_minflt;
}

double loadAverage() {
    std::ifstream in("/proc/loadavg");
    double l = -1.0;
    in >> l;
    return l;
}

// A real event loop (not a processEvents() spin, which starves the timers) for `ms`, or
// until `done` holds (checked every millisecond).
void runLoop(int ms, const std::function<bool()>& done) {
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
}

MainWindow::Options benchOptions() {
    MainWindow::Options options;
    options.autosave = false;
    options.restoreLayout = false;
    options.confirmations = false;
    return options;
}

int rssMode(std::uint64_t target, std::size_t n) {
    std::printf("gui_responsiveness_bench rss: n = %zu, until the trace holds %.3g samples\n", n,
                static_cast<double>(target));
    std::printf("  at start: VmRSS %.1f MB, VmHWM %.1f MB\n", procStatusMB("VmRSS"),
                procStatusMB("VmHWM"));
    MainWindow window(benchOptions());
    window.resize(1600, 1000);
    window.show();
    window.openScenario(basicScenario(n));
    window.controller().setRunForever(true);
    window.controller().setSpeed(0.0);
    runLoop(300, nullptr);
    window.controller().run();
    QElapsedTimer wall;
    wall.start();
    const TraceStore& store = window.controller().store();
    std::uint64_t next = 1'000'000;
    while (next <= target) {
        runLoop(600'000, [&] { return store.receivedSamples() >= next; });
        if (store.receivedSamples() < next) break;
        std::printf(
            "  %9.3g samples (τ = %8.1f, %5.1f s): store %6.1f MB (history stride %zu, %zu "
            "samples), VmRSS %6.1f MB, VmHWM %6.1f MB\n",
            static_cast<double>(store.receivedSamples()), window.controller().tau(),
            wall.nsecsElapsed() / 1e9, store.memoryBytes() / 1048576.0, store.historyStride(),
            store.historySamples(), procStatusMB("VmRSS"), procStatusMB("VmHWM"));
        std::fflush(stdout);
        next = next >= target ? target + 1 : std::min(target, next * 2);
    }
    window.controller().pause();
    runLoop(5000, [&] { return !window.controller().isRunning(); });
    std::printf("  peak RSS of the GUI holding %.3g samples: VmHWM %.1f MB\n",
                static_cast<double>(store.receivedSamples()), procStatusMB("VmHWM"));
    return 0;
}

void benchOnce(double seconds, std::size_t n) {
    MainWindow::Options options = benchOptions();
    MainWindow window(options);
    window.resize(1600, 1000);
    window.show();
    Scenario s = basicScenario(n);
    window.openScenario(s);
    window.controller().setRunForever(true);
    window.controller().setSpeed(0.0);

    runLoop(500, nullptr);  // let the window settle
    // The store filled first: the frames are measured with the history a long run has.
    const double buffered = qEnvironmentVariableIsSet("CHAINLAB_BENCH_BUFFERED")
                                ? qEnvironmentVariable("CHAINLAB_BENCH_BUFFERED").toDouble()
                                : 1e7;
    const int fillSeconds = qEnvironmentVariableIsSet("CHAINLAB_BENCH_FILL_S")
                                ? qEnvironmentVariableIntValue("CHAINLAB_BENCH_FILL_S")
                                : 300;
    QElapsedTimer fillClock;
    fillClock.start();
    if (buffered > 0) {
        window.controller().run();
        const TraceStore& st = window.controller().store();
        runLoop(fillSeconds * 1000,
                [&] { return static_cast<double>(st.receivedSamples()) >= buffered; });
    }
    const std::uint64_t bufferedAtStart = window.controller().store().receivedSamples();
    const double fillSecondsTaken = fillClock.nsecsElapsed() / 1e9;

    std::vector<double> gaps;
    QElapsedTimer probeClock;
    qint64 lastProbe = -1;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    // Besides the wall-clock gap, the GUI thread's own CPU time between two ticks: what our
    // code costs the GUI, whatever the load of the machine adds on top (descheduled time).
    // And the time it was runnable but queued behind other threads: what is left of a gap is
    // the GUI thread asleep (waiting for a lock, the GPU or the kernel).
    std::vector<double> cpuGaps;
    double lastCpu = -1.0, lastQueued = -1.0;
    const QueueWait queueWait;
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = probeClock.nsecsElapsed();
        const double cpu = threadCpuMs(), queued = queueWait.ms();
        if (lastProbe >= 0) {
            gaps.push_back((now - lastProbe) / 1e6);
            cpuGaps.push_back(cpu - lastCpu);
            noteGap(gaps.back(), cpuGaps.back(),
                    queued >= 0.0 && lastQueued >= 0.0 ? queued - lastQueued : -1.0);
        }
        lastProbe = now;
        lastCpu = cpu;
        lastQueued = queued;
    });
    std::vector<double> refreshTimes;
    QElapsedTimer wall;
    QObject::connect(&window, &MainWindow::refreshed,
                     [&] { refreshTimes.push_back(wall.nsecsElapsed() / 1e9); });

    window.controller().run();  // (already running when the store was filled)
    wall.start();
    probeClock.start();
    probe.start();
    const double cpuStart = threadCpuMs();
    const long switchesStart = involuntarySwitches();
    const long faultsStart = minorFaults();
    const std::uint64_t blocksStart = window.controller().store().blocksTaken();
    const double loadStart = loadAverage();
    worstGaps.clear();
    costliestGaps.clear();
    window.session().frames().resetStepStats();
    // Visit every plot tab in turn so each one's redraw cost is included.
    int tab = 0;
    QTimer tabs;
    QObject::connect(&tabs, &QTimer::timeout, [&] {
        const double cpu0 = threadCpuMs();
        window.raisePlot(++tab % 5);
        if (qEnvironmentVariableIsSet("CHAINLAB_BENCH_SLOW"))
            std::fprintf(stderr, "raise plot %d: %.1f ms CPU\n", tab % 5, threadCpuMs() - cpu0);
    });
    // CHAINLAB_BENCH_TAB=k stays on plot k instead, to tell a raised tab's first paint apart.
    if (qEnvironmentVariableIsSet("CHAINLAB_BENCH_TAB"))
        window.raisePlot(qEnvironmentVariableIntValue("CHAINLAB_BENCH_TAB"));
    else
        tabs.start(qEnvironmentVariableIsSet("CHAINLAB_BENCH_TAB_MS")
                       ? qEnvironmentVariableIntValue("CHAINLAB_BENCH_TAB_MS")
                       : static_cast<int>(seconds * 1000 / 5));
    runLoop(static_cast<int>(seconds * 1000), nullptr);
    probe.stop();
    std::vector<FrameScheduler::StepStats> steps = window.session().frames().stepStats();
    const double guiCpuMs = threadCpuMs() - cpuStart;
    const long switches = involuntarySwitches() - switchesStart;
    const long faults = minorFaults() - faultsStart;
    const std::uint64_t blocks = window.controller().store().blocksTaken() - blocksStart;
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

    // The frame steps of the measured seconds, the costliest first.
    std::sort(steps.begin(), steps.end(),
              [](const auto& a, const auto& b) { return a.longestMs > b.longestMs; });
    std::printf("  frame steps (longest / mean ms wall, count):");
    for (const auto& st : steps)
        if (st.count > 0)
            std::printf(" %s %.1f/%.2f %zu;", qPrintable(st.name), st.longestMs,
                        st.totalMs / static_cast<double>(st.count), st.count);
    std::printf("\n");
    std::sort(steps.begin(), steps.end(),
              [](const auto& a, const auto& b) { return a.cpuLongestMs > b.cpuLongestMs; });
    std::printf("  frame steps (longest / mean ms GUI CPU):");
    for (const auto& st : steps)
        if (st.count > 0)
            std::printf(" %s %.1f/%.2f;", qPrintable(st.name), st.cpuLongestMs,
                        st.cpuTotalMs / static_cast<double>(st.count));
    std::printf("\n");
    // Where a frame's time goes: each plot redrawn and painted, and the chain view.
    std::printf("  per-frame cost (ms wall/cpu):");
    for (PlotBase* p : window.plots()) {
        p->setLive(true);
        QElapsedTimer c;
        c.start();
        const double cpu0 = threadCpuMs();
        p->replot(QCustomPlot::rpImmediateRefresh);
        std::printf(" %s %.1f/%.1f;", qPrintable(p->title()), c.nsecsElapsed() / 1e6,
                    threadCpuMs() - cpu0);
    }
    {
        ChainFrame frame;
        const TraceStore& st = window.controller().store();
        st.latest(frame.tau, frame.x0, frame.X, frame.V);
        QElapsedTimer c;
        c.start();
        const double cpu0 = threadCpuMs();
        for (int k = 0; k < 10; ++k) {
            frame.tau += 0.01;
            window.chainView()->showFrame(frame);
            window.chainView()->repaint();
        }
        std::printf(" chain view %.1f/%.1f\n", c.nsecsElapsed() / 1e7, (threadCpuMs() - cpu0) / 10);
    }

    const auto printGaps = [](const char* which, const std::vector<GapRecord>& records) {
        for (const GapRecord& g : records) {
            std::printf("  %s gap %.1f ms wall, %.1f ms GUI CPU", which, g.wallMs, g.cpuMs);
            if (g.queuedMs >= 0.0) std::printf(", %.1f ms waiting for a core", g.queuedMs);
            std::printf(":");
            for (const EventCost& e : g.events)
                std::printf(" [%s %.1f]", qPrintable(e.what), e.cpuMs);
            std::printf("\n");
        }
    };
    printGaps("longest", worstGaps);
    printGaps("costliest", costliestGaps);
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
    std::sort(cpuGaps.begin(), cpuGaps.end());
    const double burstMax = cpuGaps.empty() ? 0.0 : cpuGaps.back();
    const double burstP99 = cpuGaps.empty() ? 0.0 : cpuGaps[cpuGaps.size() * 99 / 100];
    std::printf(
        "  GUI thread: %.0f ms CPU in %.0f ms (%.0f%% of a core), %ld involuntary switches, "
        "load average %.1f; its CPU time between probe ticks: longest %.2f ms, p99 %.2f ms\n",
        guiCpuMs, seconds * 1e3, 100.0 * guiCpuMs / (seconds * 1e3), switches, loadStart, burstMax,
        burstP99);
    std::printf("  GUI thread page faults %ld; history blocks taken %llu (now %zu spare)\n", faults,
                static_cast<unsigned long long>(blocks), window.controller().store().spareBlocks());
    std::printf("  plot refresh: %.1f Hz (%zu refreshes), longest interval %.1f ms\n", refreshHz,
                refreshTimes.size(), worstFrame * 1e3);
    std::printf("  pause latency %.1f ms, cancel+restart latency %.1f ms\n", pauseMs, cancelMs);
    std::printf("  targets: stall <= 16 ms: %s; refresh >= 30 Hz: %s; cancel <= 100 ms: %s\n",
                stall <= 16 ? "met" : "MISSED", refreshHz >= 30 ? "met" : "MISSED",
                cancelMs <= 100 ? "met" : "MISSED");
    std::printf(
        "  60 Hz (frame clock %.1f Hz): %.3g samples buffered at the start (filled in %.1f s); "
        "refresh %.1f Hz >= 58: %s; stall %.1f ms <= 8: %s\n",
        window.session().frames().refreshRate(), static_cast<double>(bufferedAtStart),
        fillSecondsTaken, refreshHz, refreshHz >= 58 ? "met" : "MISSED", stall,
        stall <= 8 ? "met" : "MISSED");
    std::printf(
        "  summary n = %zu: stall %.1f ms, p99 %.2f ms, refresh %.1f Hz, %llu samples, "
        "store %.1f MB, VmHWM %.1f MB; GUI CPU between ticks longest %.1f ms, p99 %.2f ms\n",
        n, stall, p99, refreshHz, static_cast<unsigned long long>(samples), memory / 1048576.0,
        procStatusMB("VmHWM"), burstMax, burstP99);
    std::fflush(stdout);
}

}  // namespace

// CHAINLAB_BENCH_SLOW=ms: names every GUI-thread event whose own CPU time (not wall time,
// which a busy machine inflates) is longer: what stalls the GUI. notify() runs in every thread
// with an event loop: the worker's (its whole run() is one event) is not the GUI's.
class TimedApplication : public QApplication {
  public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        if (slowMs_ <= 0 || depth_ > 0 || QThread::currentThread() != thread())
            return QApplication::notify(receiver, event);
        const int type = event->type();
        const QString name = QString::fromLatin1(receiver->metaObject()->className()) +
                             QLatin1Char(' ') + receiver->objectName();
        const double cpuStart = threadCpuMs();
        ++depth_;
        const bool handled = QApplication::notify(receiver, event);
        --depth_;
        const double ms = threadCpuMs() - cpuStart;
        if (ms > 0.3)
            eventsSinceProbe.push_back({QString::number(type) + QLatin1Char(' ') + name, ms});
        if (ms > slowMs_)
            std::fprintf(stderr, "slow event: %.1f ms CPU, type %d, %s\n", ms, type,
                         qPrintable(name));
        return handled;
    }

  private:
    double slowMs_ = qEnvironmentVariableIntValue("CHAINLAB_BENCH_SLOW");
    int depth_ = 0;  // GUI thread's outermost events only: nested ones are part of them
};

int main(int argc, char** argv) {
    TimedApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("ChainLabBench"));
    if (QFontDatabase::families().contains(QStringLiteral("DejaVu Sans")))
        QApplication::setFont(QFont(QStringLiteral("DejaVu Sans"), 9));
    if (argc > 1 && std::strcmp(argv[1], "rss") == 0) {
        const std::uint64_t samples =
            argc > 2 ? static_cast<std::uint64_t>(std::atof(argv[2])) : 10'000'000;
        const std::size_t n = argc > 3 ? static_cast<std::size_t>(std::atoi(argv[3])) : 3;
        return rssMode(samples, n);
    }
    const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
    std::vector<std::size_t> sizes;
    for (int a = 2; a < argc; ++a) sizes.push_back(static_cast<std::size_t>(std::atoi(argv[a])));
    if (sizes.empty()) sizes = {100, 3};
    for (std::size_t n : sizes) benchOnce(seconds, n);
    return 0;
}
