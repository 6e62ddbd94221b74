// Paces the live views to the screen's refresh and draws a frame in time-budgeted steps. Each
// view registers its steps: update (take the new data) and draw (replot or paint), and says
// whether it is on screen. New data marks views dirty; a frame updates and draws the dirty
// views that are on screen, and a view that is hidden stays dirty until it is shown, so it
// catches up on its first frame without the whole window being redrawn. A frame's steps run
// back to back while the step budget allows, then yield to the event loop (input, timers) and
// go on at its next pass: a step whose last run would overrun the budget waits for the next
// pass (the first step of a pass always runs).
//
// The frame clock ticks at the screen's refresh rate (QScreen::refreshRate(), 60 Hz when the
// screen reports none); each tick is due one interval after the previous one's due time, not
// after the tick itself, so the mean rate is the refresh rate whatever the timer's rounding.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <cstddef>
#include <functional>
#include <vector>

class QScreen;

namespace chainlab::ui {

class FrameScheduler : public QObject {
    Q_OBJECT
  public:
    struct View {
        QString name;
        std::function<bool()> onScreen;  // hidden views are not drawn (they stay dirty)
        std::function<void()> update;    // takes the new data; dirty views only
        std::function<void()> draw;      // paints what update prepared; may be empty
        // A draw wanted without new data (a zoom, a resize); empty: never.
        std::function<bool()> drawPending;
    };
    using ViewId = std::size_t;

    static constexpr double kDefaultRefreshHz = 60.0;
    // GUI time a frame's steps take in one pass of the event loop before they yield.
    static constexpr double kDefaultStepBudgetMs = 2.0;

    explicit FrameScheduler(QObject* parent = nullptr);

    ViewId addView(View view);
    void markDirty(ViewId view);
    void markAllDirty();
    bool isDirty(ViewId view) const { return views_[view].dirty; }
    std::size_t viewCount() const { return views_.size(); }

    // Called at every tick, first (the status bar; a check for new data that marks views
    // dirty).
    void setTickHook(std::function<void()> hook) { tickHook_ = std::move(hook); }
    // Called once before a frame's first update step (the data every view reads this frame).
    void setFrameStartHook(std::function<void()> hook) { frameStartHook_ = std::move(hook); }

    void start();
    void stop();
    bool isActive() const { return tickTimer_.isActive() || frameInProgress(); }
    void setRefreshRate(double hz);
    double refreshRate() const { return refreshHz_; }
    double frameIntervalMs() const { return frameIntervalMs(refreshHz_); }
    void setStepBudgetMs(double ms) { stepBudgetMs_ = ms; }

    // One tick now: plans a frame (when one is due to draw something) and runs its steps
    // within the budget; false when there was nothing to draw.
    bool tick();
    // Plans and draws a whole frame now, every step in this call (tests, screenshots).
    bool drawFrameNow();
    bool frameInProgress() const { return nextStep_ < steps_.size(); }
    quint64 framesDrawn() const { return frames_; }

    // What each kind of step has cost since the last reset, for the GUI bench: "frame start",
    // "<view> update", "<view> draw", "frame end". Wall time, and the GUI thread's CPU time,
    // which a busy machine does not inflate.
    struct StepStats {
        QString name;
        std::size_t count = 0;
        double totalMs = 0.0, longestMs = 0.0;
        double cpuTotalMs = 0.0, cpuLongestMs = 0.0;
    };
    std::vector<StepStats> stepStats() const;
    void resetStepStats();

    // The pacing, as pure functions. The interval of a refresh rate (the default rate when the
    // screen reports none or nonsense).
    static double frameIntervalMs(double refreshHz);
    // The rate a screen refreshes at; the default without a screen or a sensible rate.
    static double refreshRateOf(const QScreen* screen);
    // The tick after one due at previousDueMs, at `nowMs`: one interval later, or, when the
    // clock is more than an interval behind (a long frame, a busy machine), one interval after
    // now (the missed ticks are dropped, not run back to back).
    static double nextDueMs(double previousDueMs, double nowMs, double intervalMs);

  signals:
    void frameDrawn();  // after each frame that drew something

  private:
    struct Entry : View {
        bool dirty = true;
    };
    // A planned step and what it is (frame start, a view's update or draw, frame end), which
    // its measured cost is remembered under.
    struct Step {
        std::function<void()> run;
        std::size_t kind = 0;
    };
    bool plan();
    void runSteps(double budgetMs);
    void scheduleTick();

    std::vector<Entry> views_;
    std::vector<Step> steps_;
    std::vector<double> stepCostMs_;  // by Step::kind, the last run's wall time
    std::vector<StepStats> stats_;    // by Step::kind
    std::size_t nextStep_ = 0;
    std::function<void()> tickHook_, frameStartHook_;
    QTimer tickTimer_, stepTimer_;
    QElapsedTimer clock_;
    double dueMs_ = 0.0;
    double refreshHz_ = kDefaultRefreshHz;
    double stepBudgetMs_ = kDefaultStepBudgetMs;
    quint64 frames_ = 0;
    bool running_ = false;
};

}  // namespace chainlab::ui
