// Steady-state analysis of the running trace off the GUI thread: over the last K periods,
// core::analyseSteadyState (amplitudes, phases, Δτ_max, r_max, regime, response class), the
// correlation curves r_i0(Δτ) (Eq. 39) of the chosen oscillators and the amplitude spectra of
// X_1..X_n (one FFT of K·S samples each). One job at a time on a private pool; a
// job takes shared pointers to the immutable chunks, so the GUI thread copies nothing.
#pragma once

#include <QObject>
#include <QThreadPool>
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
    explicit LiveAnalysis(QObject* parent = nullptr);
    ~LiveAnalysis() override;

    // Starts a job on the latest K periods unless one is running. Returns whether it started.
    bool request(const TraceStore& store, const Excitation& excitation, int windowPeriods,
                 const std::vector<std::size_t>& oscillators, quint64 generation);
    bool busy() const { return busy_; }
    void clear();
    const AnalysisResultPtr& latest() const { return latest_; }
    bool waitForIdle(int msecs) { return pool_.waitForDone(msecs); }

  signals:
    void resultReady();

  private:
    QThreadPool pool_;
    bool busy_ = false;
    quint64 clearedAt_ = 0, jobs_ = 0;
    AnalysisResultPtr latest_;
};

}  // namespace chainlab::ui
