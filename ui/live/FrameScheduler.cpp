#include "FrameScheduler.hpp"

#include <QScreen>
#include <algorithm>
#include <cmath>
#include <ctime>

namespace chainlab::ui {

namespace {

double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

}  // namespace

FrameScheduler::FrameScheduler(QObject* parent) : QObject(parent) {
    tickTimer_.setObjectName(QStringLiteral("frameClock"));  // named for the GUI bench
    tickTimer_.setSingleShot(true);
    tickTimer_.setTimerType(Qt::PreciseTimer);
    connect(&tickTimer_, &QTimer::timeout, this, [this] {
        tick();
        scheduleTick();
    });
    stepTimer_.setObjectName(QStringLiteral("frameSteps"));
    stepTimer_.setInterval(0);  // the rest of a frame on the next pass of the event loop
    connect(&stepTimer_, &QTimer::timeout, this, [this] { runSteps(stepBudgetMs_); });
}

double FrameScheduler::frameIntervalMs(double refreshHz) {
    if (!(refreshHz >= 1.0 && refreshHz <= 1000.0)) refreshHz = kDefaultRefreshHz;
    return 1000.0 / refreshHz;
}

double FrameScheduler::refreshRateOf(const QScreen* screen) {
    const double hz = screen != nullptr ? screen->refreshRate() : 0.0;
    return hz >= 1.0 && hz <= 1000.0 ? hz : kDefaultRefreshHz;
}

double FrameScheduler::nextDueMs(double previousDueMs, double nowMs, double intervalMs) {
    const double next = previousDueMs + intervalMs;
    // Late by less than an interval: at once, keeping the phase (the mean rate stays the
    // refresh rate); later: the missed ticks are dropped.
    if (next >= nowMs || nowMs - next < intervalMs) return next;
    return nowMs;
}

FrameScheduler::ViewId FrameScheduler::addView(View view) {
    Entry entry;
    static_cast<View&>(entry) = std::move(view);
    views_.push_back(std::move(entry));
    return views_.size() - 1;
}

void FrameScheduler::markDirty(ViewId view) {
    if (view < views_.size()) views_[view].dirty = true;
}

void FrameScheduler::markAllDirty() {
    for (Entry& v : views_) v.dirty = true;
}

void FrameScheduler::setRefreshRate(double hz) {
    refreshHz_ = hz >= 1.0 && hz <= 1000.0 ? hz : kDefaultRefreshHz;
}

void FrameScheduler::start() {
    if (running_) return;
    running_ = true;
    clock_.start();
    dueMs_ = -frameIntervalMs();
    scheduleTick();
}

void FrameScheduler::stop() {
    running_ = false;
    tickTimer_.stop();
}

void FrameScheduler::scheduleTick() {
    if (!running_) return;
    const double now = static_cast<double>(clock_.nsecsElapsed()) / 1e6;
    dueMs_ = nextDueMs(dueMs_, now, frameIntervalMs());
    // Rounded up: the timer never fires before the tick is due.
    tickTimer_.start(std::max(0, static_cast<int>(std::ceil(dueMs_ - now))));
}

bool FrameScheduler::tick() {
    if (tickHook_) tickHook_();
    // The last frame is still being drawn (a loaded machine): its remaining steps come first.
    if (frameInProgress()) return false;
    if (!plan()) return false;
    runSteps(stepBudgetMs_);
    return true;
}

bool FrameScheduler::drawFrameNow() {
    if (frameInProgress()) runSteps(-1.0);
    if (!plan()) return false;
    runSteps(-1.0);
    return true;
}

bool FrameScheduler::plan() {
    steps_.clear();
    nextStep_ = 0;
    // Kinds: 0 the frame start, 1 the end, 2 + 2k view k's update, 3 + 2k its draw.
    std::vector<std::size_t> drawn;
    for (std::size_t k = 0; k < views_.size(); ++k) {
        Entry& v = views_[k];
        if (v.onScreen && !v.onScreen()) continue;  // stays dirty until it is shown
        const bool update = v.dirty;
        if (!update && !(v.drawPending && v.drawPending())) continue;
        // Cleared when planned: data that arrive before the step runs mark it again for the
        // next frame.
        v.dirty = false;
        if (update && v.update) steps_.push_back({v.update, 2 + 2 * k});
        drawn.push_back(k);
    }
    if (drawn.empty()) return false;
    if (frameStartHook_ && !steps_.empty()) steps_.insert(steps_.begin(), {frameStartHook_, 0});
    // The draws after all updates: an update costs a few ms, a replot up to ~10.
    for (std::size_t k : drawn)
        if (views_[k].draw) steps_.push_back({views_[k].draw, 3 + 2 * k});
    steps_.push_back({[this] {
                          ++frames_;
                          emit frameDrawn();
                      },
                      1});
    stepCostMs_.resize(2 + 2 * views_.size(), 0.0);
    stats_.resize(stepCostMs_.size());
    return true;
}

void FrameScheduler::runSteps(double budgetMs) {
    QElapsedTimer spent;
    spent.start();
    bool first = true;
    while (nextStep_ < steps_.size()) {
        const std::size_t kind = steps_[nextStep_].kind;
        const double spentMs = static_cast<double>(spent.nsecsElapsed()) / 1e6;
        if (!first && budgetMs >= 0.0 && spentMs + stepCostMs_[kind] > budgetMs) break;
        first = false;
        // Moved out first: a step may run a nested event loop (a test) that ticks again.
        const std::function<void()> step = std::move(steps_[nextStep_++].run);
        const double cpuBefore = threadCpuMs();
        step();
        const double cpu = threadCpuMs() - cpuBefore;
        const double cost = static_cast<double>(spent.nsecsElapsed()) / 1e6 - spentMs;
        stepCostMs_[kind] = cost;
        StepStats& stats = stats_[kind];
        ++stats.count;
        stats.totalMs += cost;
        stats.longestMs = std::max(stats.longestMs, cost);
        stats.cpuTotalMs += cpu;
        stats.cpuLongestMs = std::max(stats.cpuLongestMs, cpu);
    }
    if (frameInProgress())
        stepTimer_.start();
    else
        stepTimer_.stop();
}

std::vector<FrameScheduler::StepStats> FrameScheduler::stepStats() const {
    std::vector<StepStats> out = stats_;
    for (std::size_t kind = 0; kind < out.size(); ++kind) {
        if (kind < 2) {
            out[kind].name =
                kind == 0 ? QStringLiteral("frame start") : QStringLiteral("frame end");
        } else {
            const std::size_t view = (kind - 2) / 2;
            out[kind].name = views_[view].name +
                             (kind % 2 == 0 ? QStringLiteral(" update") : QStringLiteral(" draw"));
        }
    }
    return out;
}

void FrameScheduler::resetStepStats() {
    for (StepStats& s : stats_) s = StepStats{};
}

}  // namespace chainlab::ui
