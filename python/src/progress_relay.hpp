// The progress of a computation whose cells finish on worker threads, relayed to a Python
// callback on the calling thread: the workers record the latest SweepProgress, the poll of
// runInterruptible calls progress(done, total, failed, elapsed_s, remaining_s) when a cell more
// is done than last reported.
#pragma once

#include <functional>
#include <mutex>

#include <pybind11/pybind11.h>

#include "chainlab/batch/sweep.hpp"

namespace chainlab::python {

class ProgressRelay {
  public:
    void record(const SweepProgress& progress) {
        const std::lock_guard<std::mutex> lock(mutex_);
        latest_ = progress;
    }

    // The poll for runInterruptible; empty (no polling) when callback is None.
    std::function<void()> poll(const pybind11::object& callback) {
        if (callback.is_none()) return {};
        return [this, callback] {
            SweepProgress p;
            {
                const std::lock_guard<std::mutex> lock(mutex_);
                p = latest_;
            }
            if (p.done == reported_) return;
            reported_ = p.done;
            callback(p.done, p.total, p.failed, p.elapsedSeconds, p.remainingSeconds);
        };
    }

  private:
    std::mutex mutex_;
    SweepProgress latest_;
    std::size_t reported_ = 0;  // a call once the first cell is done
};

}  // namespace chainlab::python
