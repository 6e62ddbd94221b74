// Internal: FFTW's planner (plan creation and destruction) is not thread-safe, its execution of
// existing plans is. Every module of the core that plans holds this one mutex while it does.
#pragma once

#include <mutex>

namespace chainlab::detail {

std::mutex& fftwPlannerMutex();

}  // namespace chainlab::detail
