#include "LyapunovRun.hpp"

#include <QThread>
#include <atomic>
#include <mutex>

#include "BackgroundPriority.hpp"

namespace chainlab::ui {

struct LyapunovRun::Worker {
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    std::atomic<int> periodsDone{0};
    std::atomic<int> periodsTotal{0};
    std::mutex mutex;
    LyapunovResult result;
    QThread* thread = nullptr;

    ~Worker() {
        if (thread == nullptr) return;
        cancel = true;
        thread->wait();
        delete thread;
    }
};

LyapunovRun::LyapunovRun(QObject* parent) : QObject(parent) {
    poll_.setInterval(100);
    connect(&poll_, &QTimer::timeout, this, &LyapunovRun::pollWorker);
}

LyapunovRun::~LyapunovRun() = default;

bool LyapunovRun::start(const Scenario& scenario, const LyapunovSettings& settings) {
    if (isRunning()) return false;
    worker_ = std::make_unique<Worker>();
    scenario_ = scenario;
    settings_ = settings;
    result_ = LyapunovResult{};
    Worker* w = worker_.get();
    w->periodsTotal = settings.transientPeriods + settings.periods;
    w->thread = QThread::create([w, scenario, settings] {
        lowerThreadPriority(BackgroundWork::Simulation);
        LyapunovResult r = lyapunovExponents(scenario, settings, &w->cancel,
                                             [w](int done, int) { w->periodsDone = done; });
        std::lock_guard<std::mutex> lock(w->mutex);
        w->result = std::move(r);
        w->done = true;
    });
    w->thread->start();
    poll_.start();
    return true;
}

void LyapunovRun::cancel() {
    if (worker_) worker_->cancel = true;
}

bool LyapunovRun::isRunning() const {
    return worker_ && !worker_->done;
}

bool LyapunovRun::wait(int milliseconds) {
    if (!worker_) return true;
    return worker_->thread->wait(QDeadlineTimer(milliseconds));
}

void LyapunovRun::pollWorker() {
    if (!worker_) return;
    if (!worker_->done) {
        emit progress(worker_->periodsDone, worker_->periodsTotal);
        return;
    }
    poll_.stop();
    worker_->thread->wait();
    {
        std::lock_guard<std::mutex> lock(worker_->mutex);
        result_ = std::move(worker_->result);
    }
    emit progress(worker_->periodsDone, worker_->periodsTotal);
    worker_.reset();
    emit finished();
}

}  // namespace chainlab::ui
