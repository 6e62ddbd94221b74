// Steady-state analysis of the running trace off the GUI thread: over the last K periods,
// core::analyseSteadyState (amplitudes, phases, Δτ_max, r_max, regime, response class), the
// correlation curves r_i0(Δτ) (Eq. 39) of the chosen oscillators and the amplitude spectra of
// X_1..X_n (one FFT of K·S samples each). A job takes shared pointers to the immutable chunks,
// so the GUI thread copies nothing.
//
// One job at a time, on one of two lanes of one thread each. The quiet lane runs in the idle
// scheduling class, so that the GUI thread, woken for a frame on the core the analysis holds,
// gets the core at once. An idle-class thread gets no time while other work fills the cores (a
// sweep, other programs, a single core): a quiet job that has not finished after the patience
// is given up, and the next job runs on the ordinary lane (nice, like the other background
// work) until the quiet lane is free again.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QThreadPool>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "TraceStore.hpp"
#include "chainlab/analyse/analysis.hpp"
#include "chainlab/analyse/correlation.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

struct AnalysisResult {
    quint64 generation = 0;
    double tauFrom = 0.0, tauTo = 0.0;
    double Omega = 0.0;
    SteadyStateSummary summary;
    std::vector<std::size_t> curveOscillators;  // 1..n
    std::vector<CorrelationCurve> curves;       // r_i0 for each of curveOscillators
    AmplitudeSpectrum spectrum;                 // of the last K whole periods, no bins if fewer
};
using AnalysisResultPtr = std::shared_ptr<const AnalysisResult>;

class LiveAnalysis : public QObject {
    Q_OBJECT
  public:
    struct LanePolicy {
        bool quietLane = true;  // used only where the process may run on several cores
        int patienceMs = 1000;  // a quiet job older than this is given up
        // Called on the quiet lane's thread as each of its jobs starts (tests hold it there).
        std::function<void()> onQuietJobStart;
    };

    explicit LiveAnalysis(QObject* parent = nullptr);
    LiveAnalysis(LanePolicy policy, QObject* parent = nullptr);
    ~LiveAnalysis() override;

    // Starts a job on the latest K periods unless one is running. Returns whether it started.
    bool request(const TraceStore& store, const Excitation& excitation, int windowPeriods,
                 const std::vector<std::size_t>& oscillators, quint64 generation);
    // A job is running whose result is still wanted.
    bool busy() const;
    void clear();
    const AnalysisResultPtr& latest() const { return latest_; }
    bool quietLaneInUse() const { return quietLaneUsable_; }

  signals:
    void resultReady();

  private:
    struct Lane {
        QThreadPool pool;
        quint64 job = 0;  // in flight on this lane (0: none)
        QElapsedTimer started;
        std::shared_ptr<std::atomic<bool>> givenUp;  // the running job's: its result is not wanted
    };
    void finished(Lane& lane, quint64 job, AnalysisResultPtr result);

    LanePolicy policy_;
    bool quietLaneUsable_ = false;
    Lane quiet_, ordinary_;
    quint64 clearedAt_ = 0, jobs_ = 0, latestJob_ = 0;
    AnalysisResultPtr latest_;
};

}  // namespace chainlab::ui
