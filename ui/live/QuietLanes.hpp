// Two lanes of one thread each for background work that shares the cores with the GUI thread
// (the live analysis, the slow flow). The quiet lane runs in the idle scheduling class, so that
// the GUI thread, woken for a frame on the core such work holds, gets the core at once (a niced
// thread may keep it until the scheduler's next tick). An idle-class thread gets no time while
// other work fills the cores (a sweep, other programs), and cannot leave the class again: so a
// quiet job that gets almost no CPU time for longer than the patience can be given up by its
// owner and redone on the ordinary lane (niced like the other background work), which takes the
// jobs until the quiet lane is free again. On a single core every job runs on the ordinary lane.
#pragma once

#include <QElapsedTimer>
#include <QThreadPool>
#include <atomic>
#include <functional>
#include <memory>

#include "BackgroundPriority.hpp"

namespace chainlab::ui {

class QuietLanes {
  public:
    struct Policy {
        bool quietLane = true;  // used only where the process may run on several cores
        int patienceMs = 1000;  // a quiet job with almost no CPU time for this long is starved
        // Called on the quiet lane's thread as each of its jobs starts (tests hold it there).
        std::function<void()> onQuietJobStart;
    };

    // One job's state, shared by its owner and the job.
    class Ticket {
      public:
        bool quiet() const { return quiet_; }
        // Owner: the result is no longer wanted; the job stops at its next check.
        void giveUp() { givenUp_.store(true); }
        bool givenUp() const { return givenUp_.load(std::memory_order_relaxed); }
        const std::atomic<bool>* givenUpFlag() const { return &givenUp_; }
        bool done() const { return done_.load(); }

      private:
        friend class QuietLanes;
        double cpuSeconds() const;  // of the job's thread so far (0 before it starts)

        bool quiet_ = false;
        std::atomic<bool> givenUp_{false}, done_{false};
        std::atomic<int> threadClock_{-1};     // the job thread's CPU-time clock, once it runs
        std::atomic<double> cpuAtStart_{0.0};  // the (pooled) thread's CPU time then
        // The owner's: the interval starved() looks at.
        QElapsedTimer interval_;
        double intervalCpuStart_ = 0.0;
    };
    using TicketPtr = std::shared_ptr<Ticket>;

    QuietLanes(Policy policy, BackgroundWork ordinaryPriority);
    ~QuietLanes();  // waits for both lanes (the owner gives its jobs up first)

    bool quietLaneInUse() const { return quietUsable_; }
    // Starts `job` on the quiet lane when it is in use and free, else on the ordinary lane.
    TicketPtr start(std::function<void(Ticket&)> job);
    // Owner, called from time to time: a quiet job whose thread got less than a tenth of a core
    // over the last patience (or has not started in it).
    bool starved(Ticket& ticket) const;
    void waitForDone();

  private:
    Policy policy_;
    BackgroundWork ordinaryPriority_;
    bool quietUsable_ = false;
    std::atomic<bool> quietHeld_{false};
    QThreadPool quiet_, ordinary_;
};

}  // namespace chainlab::ui
