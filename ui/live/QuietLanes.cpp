#include "QuietLanes.hpp"

#include <algorithm>

#if defined(__linux__)
#include <pthread.h>
#include <time.h>
#endif

namespace chainlab::ui {

QuietLanes::QuietLanes(Policy policy, BackgroundWork ordinaryPriority)
    : policy_(std::move(policy)), ordinaryPriority_(ordinaryPriority) {
    quietUsable_ = policy_.quietLane && mayUseSeveralCores();
    quiet_.setMaxThreadCount(1);
    ordinary_.setMaxThreadCount(1);
}

QuietLanes::~QuietLanes() {
    waitForDone();
}

void QuietLanes::waitForDone() {
    ordinary_.waitForDone();
    quiet_.waitForDone();
}

QuietLanes::TicketPtr QuietLanes::start(std::function<void(Ticket&)> job) {
    auto ticket = std::make_shared<Ticket>();
    ticket->quiet_ = quietUsable_ && !quietHeld_.load();
    ticket->interval_.start();
    if (ticket->quiet_) quietHeld_.store(true);
    const BackgroundWork ordinary = ordinaryPriority_;
    std::function<void()> onQuietStart = ticket->quiet_ ? policy_.onQuietJobStart : nullptr;
    (ticket->quiet_ ? quiet_ : ordinary_)
        .start([this, ticket, job = std::move(job), ordinary, onQuietStart] {
            if (!ticket->quiet_ || !enterIdleClass()) lowerThreadPriority(ordinary);
#if defined(__linux__)
            clockid_t clock;
            if (::pthread_getcpuclockid(::pthread_self(), &clock) == 0)
                ticket->threadClock_.store(static_cast<int>(clock));
            ticket->cpuAtStart_.store(ticket->cpuSeconds());
#endif
            if (onQuietStart) onQuietStart();
            job(*ticket);
            ticket->done_.store(true);
            if (ticket->quiet_) quietHeld_.store(false);
        });
    return ticket;
}

double QuietLanes::Ticket::cpuSeconds() const {
#if defined(__linux__)
    const int clock = threadClock_.load();
    timespec t{};
    if (clock != -1 && ::clock_gettime(static_cast<clockid_t>(clock), &t) == 0)
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
#endif
    return 0.0;
}

bool QuietLanes::starved(Ticket& ticket) const {
    if (!ticket.quiet_ || ticket.done()) return false;
    const qint64 wallMs = ticket.interval_.elapsed();
    if (wallMs < policy_.patienceMs) return false;
    const double cpu = ticket.cpuSeconds();
    const double from = std::max(ticket.intervalCpuStart_, ticket.cpuAtStart_.load());
    const bool starving = (cpu - from) * 1e3 < 0.1 * static_cast<double>(wallMs);
    ticket.interval_.start();
    ticket.intervalCpuStart_ = cpu;
    return starving;
}

}  // namespace chainlab::ui
