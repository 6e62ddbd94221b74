#include "LiveAnalysis.hpp"

#include "BackgroundPriority.hpp"

#include <QMetaObject>
#include <cmath>

namespace chainlab::ui {

namespace {

// Correlation curves are drawn for at most this many oscillators: beyond, a plot is unreadable.
constexpr std::size_t kMaxCurves = 12;

}  // namespace

LiveAnalysis::LiveAnalysis(QObject* parent) : LiveAnalysis(QuietLanes::Policy{}, parent) {}

LiveAnalysis::LiveAnalysis(QuietLanes::Policy lanes, QObject* parent)
    : QObject(parent), lanes_(std::move(lanes), BackgroundWork::Auxiliary) {}

LiveAnalysis::~LiveAnalysis() {
    if (running_) running_->giveUp();
    lanes_.waitForDone();
}

bool LiveAnalysis::busy() const {
    return running_ != nullptr;
}

void LiveAnalysis::clear() {
    latest_.reset();
    clearedAt_ = jobs_;
}

void LiveAnalysis::finished(quint64 job, AnalysisResultPtr result) {
    if (job == runningJob_) running_.reset();
    // Dropped when cleared (new run) while it ran, given up, or older than the one shown.
    if (!result || job <= clearedAt_ || job <= latestJob_) return;
    latest_ = std::move(result);
    latestJob_ = job;
    emit resultReady();
}

bool LiveAnalysis::request(const TraceStore& store, const Excitation& excitation, int windowPeriods,
                           const std::vector<std::size_t>& oscillators, quint64 generation) {
    if (store.empty() || store.gridStep() <= 0.0) return false;
    if (busy() && !lanes_.starved(*running_)) return false;
    const double h = store.gridStep();
    // Lags of one period at the current Ω (the grid keeps the step of the initial Ω).
    const int lags = static_cast<int>(std::lround(excitation.period() / h));
    if (lags < 4) return false;
    const double tauTo = store.lastTau();
    const double tauFrom = tauTo - (windowPeriods + 1) * excitation.period();
    std::vector<TraceChunkPtr> chunks = store.recentChunks(tauFrom);
    if (chunks.empty()) return false;
    if (running_) running_->giveUp();
    const quint64 job = ++jobs_;
    std::vector<std::size_t> chosen;
    for (std::size_t i : oscillators)
        if (i >= 1 && i <= store.n() && chosen.size() < kMaxCurves) chosen.push_back(i);
    const std::size_t n = store.n();
    // The destructor waits for both lanes, so the job may post back to `self` safely.
    LiveAnalysis* self = this;
    runningJob_ = job;
    running_ = lanes_.start([self, chunks = std::move(chunks), chosen, n, h, lags, tauFrom,
                             excitation, windowPeriods, generation,
                             job](QuietLanes::Ticket& ticket) {
        const auto post = [&](AnalysisResultPtr result) {
            QMetaObject::invokeMethod(
                self, [self, job, result] { self->finished(job, result); }, Qt::QueuedConnection);
        };
        // Checked between the stages, so that a starved quiet job stops soon once it runs.
        const auto wanted = [&] { return !ticket.givenUp(); };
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
        if (!wanted()) return post(nullptr);
        result->summary =
            analyseSteadyState(w, lags, windowPeriods, excitation.Omega, excitation.phase);
        if (!wanted()) return post(nullptr);
        result->spectrum = amplitudeSpectrum(w, lags, windowPeriods, excitation.Omega);
        const std::size_t L = static_cast<std::size_t>(lags);
        if (w.samples() >= 2 * L) {
            // Whole periods after one period of history for the delayed X_0.
            const std::size_t periods = std::min<std::size_t>(
                static_cast<std::size_t>(windowPeriods), (w.samples() - (L - 1)) / L);
            const std::size_t windowSamples = periods * L;
            for (std::size_t i : chosen) {
                if (!wanted()) return post(nullptr);
                result->curveOscillators.push_back(i);
                result->curves.push_back(
                    crossCorrelation(w.X[i].data(), w.X[0].data(), w.samples(), windowSamples, L));
            }
        }
        post(std::move(result));
    });
    return true;
}

}  // namespace chainlab::ui
