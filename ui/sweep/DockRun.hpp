// One background job of an analysis dock: the work runs on a QThread with a cancel flag and a
// progress counter; a GUI-thread timer polls it, shows the progress in the dock's bar and label
// (progressText) and hands over what the worker posted (finished cells) and, once, the result.
// Run is disabled and Cancel enabled while it runs. The GUI redraws on the timer, never per
// cell. Destroying a DockRun cancels the job and waits for its thread.
#pragma once

#include <QDeadlineTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QString>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

#include "BackgroundPriority.hpp"
#include "chainlab/batch/batch.hpp"

namespace chainlab::ui {

// What a worker reports of its progress: items done of total, failed ones, the elapsed and the
// estimated remaining time (as the core's batches count them).
using RunProgress = BatchProgress;

// "12 / 40 cells, 1 failed — elapsed 0:03, remaining ~0:07", the failed part only when some
// failed.
QString progressText(const RunProgress& progress, const QString& unit);

// The widgets a run drives; any may be null.
struct RunControls {
    QPushButton* run = nullptr;
    QPushButton* cancel = nullptr;
    QProgressBar* progress = nullptr;
    QLabel* status = nullptr;
    QString unit = QStringLiteral("cells");  // what progressText counts
};

struct NoUpdate {};

// Result: what the work returns; Update: what it posts as it goes (e.g. a finished cell);
// Progress: what it reports (a RunProgress drives the bar and the default label).
template <typename Result, typename Update = NoUpdate, typename Progress = RunProgress>
class DockRun {
    static constexpr bool kCounted = std::is_same_v<Progress, RunProgress>;

  public:
    // The worker's side: the cancel flag to hand to the core, and thread-safe reporting.
    class Job {
      public:
        const std::atomic<bool>* cancelFlag() const { return &cancel_; }
        bool cancelled() const { return cancel_; }
        void report(const Progress& progress) {
            std::lock_guard<std::mutex> lock(mutex_);
            progress_ = progress;
            fresh_ = true;
        }
        void post(Update update, const Progress& progress) {
            std::lock_guard<std::mutex> lock(mutex_);
            updates_.push_back(std::move(update));
            progress_ = progress;
            fresh_ = true;
        }

      private:
        friend class DockRun;
        std::atomic<bool> cancel_{false};
        std::atomic<bool> done_{false};
        std::mutex mutex_;
        Progress progress_;
        bool fresh_ = false;
        std::vector<Update> updates_;
        Result result_;
        QThread* thread_ = nullptr;
    };
    using Work = std::function<Result(Job& job)>;

    struct Handlers {
        // On the GUI thread at a poll that has news: the updates posted since the last one.
        std::function<void(std::vector<Update>& updates, const Progress& progress)> progress;
        // On the GUI thread once the work returned; cancelled: Cancel was asked for.
        std::function<void(Result&& result, bool cancelled)> finished;
        // The label's text while running (default for a RunProgress: progressText with the
        // controls' unit).
        std::function<QString(const Progress& progress)> label;
    };

    DockRun(RunControls controls, Handlers handlers)
        : controls_(std::move(controls)), handlers_(std::move(handlers)) {
        poll_.setInterval(100);
        QObject::connect(&poll_, &QTimer::timeout, &poll_, [this] { poll(); });
        if (controls_.cancel != nullptr) controls_.cancel->setEnabled(false);
    }
    ~DockRun() {
        if (!job_) return;
        job_->cancel_ = true;
        join();
    }
    DockRun(const DockRun&) = delete;
    DockRun& operator=(const DockRun&) = delete;

    // Starts `work` on a worker thread; false while another job runs. `total` sets the
    // progress bar's range (0: no bar), `text` the label until the first report.
    bool start(Work work, std::size_t total, const QString& text,
               BackgroundWork priority = BackgroundWork::Simulation) {
        if (isRunning()) return false;
        join();
        job_ = std::make_unique<Job>();
        Job* job = job_.get();
        job->thread_ = QThread::create([job, priority, work = std::move(work)] {
            lowerThreadPriority(priority);
            Result r = work(*job);
            std::lock_guard<std::mutex> lock(job->mutex_);
            job->result_ = std::move(r);
            job->done_ = true;
        });
        if (controls_.progress != nullptr) {
            controls_.progress->setRange(0, static_cast<int>(std::min<std::size_t>(
                                                std::max<std::size_t>(total, 1), 2147483647)));
            controls_.progress->setValue(0);
        }
        if (controls_.status != nullptr) controls_.status->setText(text);
        if (controls_.run != nullptr) controls_.run->setEnabled(false);
        if (controls_.cancel != nullptr) controls_.cancel->setEnabled(true);
        job->thread_->start();
        poll_.start();
        return true;
    }

    void cancel() {
        if (job_) job_->cancel_ = true;
    }
    bool isRunning() const { return job_ && job_->thread_ != nullptr && !job_->done_; }
    // Blocks until the job ends (tests, scripts), then delivers it; true when it did in time.
    bool wait(int msecs) {
        if (!job_ || job_->thread_ == nullptr) return true;
        if (!job_->thread_->wait(QDeadlineTimer(msecs))) return false;
        poll();
        return true;
    }

  private:
    RunControls controls_;
    Handlers handlers_;
    std::unique_ptr<Job> job_;
    QTimer poll_;

    void join() {
        if (!job_ || job_->thread_ == nullptr) return;
        job_->thread_->wait();
        // QThread::wait orders the thread's end before this point through a futex of Qt's,
        // which ThreadSanitizer cannot see; the job's mutex, the last thing the thread
        // releases, states the same order in a way it can.
        { const std::lock_guard<std::mutex> lock(job_->mutex_); }
        delete job_->thread_;
        job_->thread_ = nullptr;
    }

    void poll() {
        if (!job_ || job_->thread_ == nullptr) {
            poll_.stop();
            return;
        }
        std::vector<Update> updates;
        Progress progress;
        bool fresh = false;
        const bool done = job_->done_;
        {
            std::lock_guard<std::mutex> lock(job_->mutex_);
            updates.swap(job_->updates_);
            progress = job_->progress_;
            fresh = job_->fresh_;
            job_->fresh_ = false;
        }
        if (fresh) show(updates, progress);
        if (!done) return;
        join();
        poll_.stop();
        if (controls_.run != nullptr) controls_.run->setEnabled(true);
        if (controls_.cancel != nullptr) controls_.cancel->setEnabled(false);
        if (controls_.progress != nullptr)
            controls_.progress->setValue(controls_.progress->maximum());
        Result result = std::move(job_->result_);
        const bool cancelled = job_->cancel_;
        if (handlers_.finished) handlers_.finished(std::move(result), cancelled);
    }

    void show(std::vector<Update>& updates, const Progress& progress) {
        if constexpr (kCounted) {
            if (controls_.progress != nullptr)
                controls_.progress->setValue(static_cast<int>(std::min<std::size_t>(
                    progress.done, static_cast<std::size_t>(controls_.progress->maximum()))));
        }
        if (controls_.status != nullptr) {
            if (handlers_.label) {
                controls_.status->setText(handlers_.label(progress));
            } else if constexpr (kCounted) {
                controls_.status->setText(progressText(progress, controls_.unit));
            }
        }
        if (handlers_.progress) handlers_.progress(updates, progress);
    }
};

}  // namespace chainlab::ui
