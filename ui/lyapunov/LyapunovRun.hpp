// One Lyapunov computation in the background: core lyapunovExponents as a DockRun (a QThread with
// a cancel flag); the periods done are read by its GUI-thread timer and the result is handed
// over when the thread ends (finished() is emitted on the GUI thread, never per period).
#pragma once

#include <QObject>
#include <memory>

#include "DockRun.hpp"
#include "chainlab/analyse/lyapunov.hpp"

namespace chainlab::ui {

class LyapunovRun : public QObject {
    Q_OBJECT
  public:
    explicit LyapunovRun(QObject* parent = nullptr);
    ~LyapunovRun() override;  // cancels and waits for a running computation

    // False while one is running. The settings must have passed validateLyapunov.
    bool start(const Scenario& scenario, const LyapunovSettings& settings);
    void cancel();
    bool isRunning() const;
    // Blocks until the running computation ends (tests); true when it did within the time.
    bool wait(int milliseconds);

    const LyapunovResult& result() const { return result_; }
    const Scenario& scenario() const { return scenario_; }
    const LyapunovSettings& settings() const { return settings_; }

  signals:
    void progress(int done, int total);  // forcing periods, transient included
    void finished();                     // result() holds the outcome (done, cancelled, failed)

  private:
    struct Periods {
        int done = 0, total = 0;  // forcing periods, transient included
    };
    using Worker = DockRun<LyapunovResult, NoUpdate, Periods>;
    Scenario scenario_;
    LyapunovSettings settings_;
    LyapunovResult result_;
    Periods periods_;
    std::unique_ptr<Worker> worker_;  // last: destroyed (cancelled and joined) first
};

}  // namespace chainlab::ui
