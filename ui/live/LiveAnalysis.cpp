#include "LiveAnalysis.hpp"

#include "BackgroundPriority.hpp"

#include <QMetaObject>
#include <cmath>

namespace chainlab::ui {

namespace {

// Correlation curves are drawn for at most this many oscillators: beyond, a plot is unreadable.
constexpr std::size_t kMaxCurves = 12;

}  // namespace

LiveAnalysis::LiveAnalysis(QObject* parent) : QObject(parent) {
    pool_.setMaxThreadCount(1);
}

LiveAnalysis::~LiveAnalysis() {
    pool_.waitForDone();
}

void LiveAnalysis::clear() {
    latest_.reset();
    clearedAt_ = jobs_;
}

bool LiveAnalysis::request(const TraceStore& store, const Excitation& excitation, int windowPeriods,
                           const std::vector<std::size_t>& oscillators, quint64 generation) {
    if (busy_ || store.empty() || store.gridStep() <= 0.0) return false;
    const double h = store.gridStep();
    // Lags of one period at the current Ω (the grid keeps the step of the initial Ω).
    const int lags = static_cast<int>(std::lround(excitation.period() / h));
    if (lags < 4) return false;
    const double tauTo = store.lastTau();
    const double tauFrom = tauTo - (windowPeriods + 1) * excitation.period();
    std::vector<TraceChunkPtr> chunks = store.recentChunks(tauFrom);
    if (chunks.empty()) return false;
    busy_ = true;
    const quint64 job = ++jobs_;
    std::vector<std::size_t> chosen;
    for (std::size_t i : oscillators)
        if (i >= 1 && i <= store.n() && chosen.size() < kMaxCurves) chosen.push_back(i);
    const std::size_t n = store.n();
    // The destructor waits for the pool, so the job may post back to `self` safely; a queued
    // call to a deleted object would be dropped by Qt anyway.
    LiveAnalysis* self = this;
    pool_.start([self, chunks = std::move(chunks), chosen, n, h, lags, tauFrom, excitation,
                 windowPeriods, generation, job] {
        lowerThreadPriority(BackgroundWork::Auxiliary);
        auto result = std::make_shared<AnalysisResult>();
        result->generation = generation;
        result->Omega = excitation.Omega;
        WindowCollector collector(n, tauFrom, h);
        for (const TraceChunkPtr& c : chunks) collector.add(*c);
        const SeriesWindow& w = collector.window();
        if (w.samples() > 0) {
            result->tauFrom = w.tau.front();
            result->tauTo = w.tau.back();
        }
        result->summary =
            analyseSteadyState(w, lags, windowPeriods, excitation.Omega, excitation.phase);
        result->spectrum = amplitudeSpectrum(w, lags, windowPeriods, excitation.Omega);
        const std::size_t L = static_cast<std::size_t>(lags);
        if (w.samples() >= 2 * L) {
            // Whole periods after one period of history for the delayed X_0.
            const std::size_t periods = std::min<std::size_t>(
                static_cast<std::size_t>(windowPeriods), (w.samples() - (L - 1)) / L);
            const std::size_t windowSamples = periods * L;
            for (std::size_t i : chosen) {
                result->curveOscillators.push_back(i);
                result->curves.push_back(
                    crossCorrelation(w.X[i].data(), w.X[0].data(), w.samples(), windowSamples, L));
            }
        }
        QMetaObject::invokeMethod(
            self,
            [self, result, job] {
                self->busy_ = false;
                if (job <= self->clearedAt_) return;  // cleared (new run) while it ran
                self->latest_ = result;
                emit self->resultReady();
            },
            Qt::QueuedConnection);
    });
    return true;
}

}  // namespace chainlab::ui
