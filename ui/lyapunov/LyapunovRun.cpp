#include "LyapunovRun.hpp"

namespace chainlab::ui {

LyapunovRun::LyapunovRun(QObject* parent) : QObject(parent) {
    Worker::Handlers handlers;
    handlers.progress = [this](std::vector<NoUpdate>&, const Periods& p) {
        periods_ = p;
        emit progress(p.done, p.total);
    };
    handlers.finished = [this](LyapunovResult&& result, bool) {
        result_ = std::move(result);
        emit progress(periods_.done, periods_.total);
        emit finished();
    };
    worker_ = std::make_unique<Worker>(RunControls{}, std::move(handlers));
}

LyapunovRun::~LyapunovRun() = default;

bool LyapunovRun::start(const Scenario& scenario, const LyapunovSettings& settings) {
    if (isRunning()) return false;
    scenario_ = scenario;
    settings_ = settings;
    result_ = LyapunovResult{};
    const int total = settings.transientPeriods + settings.periods;
    periods_ = {0, total};
    return worker_->start(
        [scenario, settings, total](Worker::Job& job) {
            return lyapunovExponents(scenario, settings, job.cancelFlag(),
                                     [&job, total](int done, int) {
                                         job.report({done, total});
                                     });
        },
        0, QString());
}

void LyapunovRun::cancel() {
    worker_->cancel();
}

bool LyapunovRun::isRunning() const {
    return worker_->isRunning();
}

bool LyapunovRun::wait(int milliseconds) {
    return worker_->wait(milliseconds);
}

}  // namespace chainlab::ui
