// Steady-state analysis of the running trace off the GUI thread: over the last K periods,
// core::analyseSteadyState (amplitudes, phases, Δτ_max, r_max, regime, response class), the
// correlation curves r_i0(Δτ) (Eq. 39) of the chosen oscillators and the amplitude spectra of
// X_1..X_n (one FFT of K·S samples each). A job takes shared pointers to the immutable chunks,
// so the GUI thread copies nothing.
//
// One job at a time, on the quiet lane of QuietLanes when it can (a starved quiet job is given
// up and the job redone on the ordinary lane).
#pragma once

#include <QObject>
#include <memory>
#include <vector>

#include "QuietLanes.hpp"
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
    explicit LiveAnalysis(QObject* parent = nullptr);
    LiveAnalysis(QuietLanes::Policy lanes, QObject* parent = nullptr);
    ~LiveAnalysis() override;

    // Starts a job on the latest K periods unless one is running. Returns whether it started.
    bool request(const TraceStore& store, const Excitation& excitation, int windowPeriods,
                 const std::vector<std::size_t>& oscillators, quint64 generation);
    // A job is running (or its result on the way).
    bool busy() const;
    void clear();
    const AnalysisResultPtr& latest() const { return latest_; }
    bool quietLaneInUse() const { return lanes_.quietLaneInUse(); }

  signals:
    void resultReady();

  private:
    void finished(quint64 job, AnalysisResultPtr result);

    QuietLanes lanes_;
    QuietLanes::TicketPtr running_;  // the latest job, until its result has arrived
    quint64 runningJob_ = 0;
    quint64 clearedAt_ = 0, jobs_ = 0, latestJob_ = 0;
    AnalysisResultPtr latest_;
};

}  // namespace chainlab::ui
