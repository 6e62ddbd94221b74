// Compute threads (the simulation worker, the slow flow, the live analysis, sweeps) run at a
// lower priority than the GUI thread, so that on a busy machine (2 cores: the worker on one,
// the GUI, the slow flow and the analysis sharing the other) the scheduler runs the GUI first
// and its timers and input stay on time. Qt's QThread::setPriority does nothing for ordinary
// threads on Linux (SCHED_OTHER has one static priority), so the thread's nice value is raised
// instead; Linux keeps one per thread, and threads started from it (OpenMP's) inherit it.
#pragma once

#if defined(__linux__)
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace chainlab::ui {

// How much less than the GUI thread a background thread gets. The chain view's renderer draws
// every frame too, so it stays just below the GUI thread (with the rasteriser threads that
// llvmpipe starts from it), which then wins the core when both are due.
enum class BackgroundWork { Render = 2, Simulation = 4, Auxiliary = 8 };

// Lowers the calling thread's priority to `work` below the process's base (idempotent: the
// nice value is absolute, so a pooled thread that runs the call again stays where it was).
inline void lowerThreadPriority(BackgroundWork work) {
#if defined(__linux__)
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    static const int base = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::getpid()));
    const int target = base + static_cast<int>(work);
    if (::getpriority(PRIO_PROCESS, tid) < target)
        ::setpriority(PRIO_PROCESS, tid, target > 19 ? 19 : target);
#else
    (void)work;
#endif
}

// Moves the calling thread to the idle scheduling class. A thread that wakes on its core takes
// the core at once, where a niced thread may keep it until the scheduler's next tick and so
// delay the GUI thread's frame by milliseconds. But an idle-class thread gets almost no time
// while other work fills every core, and an unprivileged thread cannot leave the class again:
// only for work that can be given up and done elsewhere. Returns false where there is no such
// class (then the thread keeps its priority).
inline bool enterIdleClass() {
#if defined(__linux__)
    const sched_param none{};
    return ::sched_setscheduler(0, SCHED_IDLE, &none) == 0;
#else
    return false;
#endif
}

// Whether the process may run on more than one core: on a single core an idle-class thread
// would run only when every other thread of the process sleeps.
inline bool mayUseSeveralCores() {
#if defined(__linux__)
    cpu_set_t cores;
    CPU_ZERO(&cores);
    return ::sched_getaffinity(0, sizeof cores, &cores) == 0 && CPU_COUNT(&cores) >= 2;
#else
    return false;
#endif
}

}  // namespace chainlab::ui
