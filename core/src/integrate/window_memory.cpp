#include "chainlab/integrate/window_memory.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "chainlab/analyse/analysis.hpp"

namespace chainlab {

namespace {

std::string gigabytes(double bytes) {
    char text[32];
    if (bytes >= 1e9) {
        std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
    } else {
        std::snprintf(text, sizeof text, bytes >= 1e7 ? "%.0f MB" : "%.2f MB", bytes / 1e6);
    }
    return text;
}

}  // namespace

double windowBytes(std::size_t n, std::size_t samples, WindowContents contents) {
    const double series =
        contents == WindowContents::Positions ? double(n) + 1.0 : 2.0 * (double(n) + 1.0);
    return double(samples) * (1.0 + series) * double(sizeof(double));
}

double windowBytes(const Scenario& scenario, WindowContents contents) {
    return windowBytes(scenario.size(), windowSamplesExpected(scenario), contents);
}

double windowMemoryLimit() {
    if (const char* forced = std::getenv("CHAINLAB_WINDOW_MEMORY_LIMIT")) {
        char* end = nullptr;
        const double bytes = std::strtod(forced, &end);
        if (end != forced && bytes > 0.0) return bytes;
    }
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || pageSize <= 0) return INFINITY;  // unknown: no limit
    // The run's trace, stages and the rest of the system need the other half.
    return 0.5 * double(pages) * double(pageSize);
}

std::string windowTooLarge(std::size_t n, int samplesPerPeriod, int windowPeriods,
                           std::size_t samples, WindowContents contents, double limit) {
    const double bytes = windowBytes(n, samples, contents);
    if (!(bytes > limit)) return {};
    // The largest K ≥ 1 whose (K + 1) S + 3 samples (windowSamplesExpected) fit, if any.
    const double perSample = windowBytes(n, 1, contents);
    const double fitting = std::floor(limit / perSample) - 3.0;
    const long maxPeriods =
        samplesPerPeriod > 0 ? static_cast<long>(std::floor(fitting / samplesPerPeriod)) - 1 : 0;
    std::string text = "the analysis window needs " + gigabytes(bytes) + " (" +
                       std::to_string(windowPeriods) + " + 1 periods × " +
                       std::to_string(samplesPerPeriod) + " samples × " + std::to_string(n) +
                       " oscillators), more than the limit of " + gigabytes(limit) +
                       " (half the physical memory; CHAINLAB_WINDOW_MEMORY_LIMIT sets it): ";
    if (maxPeriods >= 1) {
        text += "set analysis.window_periods to at most " + std::to_string(maxPeriods) +
                " or lower run.samples_per_period";
    } else {
        text += "lower run.samples_per_period (analysis.window_periods = 1 does not fit either)";
    }
    return text;
}

std::string windowTooLarge(const Scenario& scenario, WindowContents contents, double limit) {
    return windowTooLarge(scenario.size(), scenario.run.samplesPerPeriod,
                          scenario.analysis.windowPeriods, windowSamplesExpected(scenario),
                          contents, limit);
}

}  // namespace chainlab
