// The pixel-column decimation of the live line plots: for a known signal every column keeps
// exactly its first, lowest, highest and last sample (nothing else, nothing invented), in time
// order, so the decimated polyline paints the same columns as the full one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "plots/ColumnDecimation.hpp"

using namespace chainlab::ui;

namespace {

struct Column {
    std::size_t first = 0, min = 0, max = 0, last = 0;
    bool any = false;
};

TEST(ColumnDecimation, KeepsEveryColumnsFirstMinMaxAndLastExactly) {
    constexpr std::size_t kSamples = 100000;
    constexpr int kColumns = 173;
    const double lower = 0.1, upper = 0.9;
    std::vector<double> t(kSamples), y(kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) {
        t[k] = static_cast<double>(k) / kSamples;
        y[k] = std::sin(37.0 * t[k]) + 0.3 * std::sin(900.0 * t[k] + 0.2);
    }
    ColumnDecimator d(lower, upper, kColumns);
    for (std::size_t k = 0; k < kSamples; ++k) d.add(t[k], y[k]);
    d.finish();

    // The reference: each sample's column by the same rule, then the extremes by a plain scan.
    auto columnOf = [&](double x) -> std::int64_t {
        const double c = std::floor((x - lower) * (kColumns / (upper - lower)));
        if (c < 0) return -1;
        if (c >= kColumns) return kColumns;
        return static_cast<std::int64_t>(c);
    };
    std::map<std::int64_t, Column> ref;
    for (std::size_t k = 0; k < kSamples; ++k) {
        Column& c = ref[columnOf(t[k])];
        if (!c.any) c = {k, k, k, k, true};
        if (y[k] < y[c.min]) c.min = k;
        if (y[k] > y[c.max]) c.max = k;
        c.last = k;
    }
    std::set<std::pair<double, double>> expected;
    for (const auto& [column, c] : ref)
        for (std::size_t k : {c.first, c.min, c.max, c.last}) expected.insert({t[k], y[k]});

    ASSERT_EQ(d.t().size(), d.y().size());
    std::set<std::pair<double, double>> got;
    for (int k = 0; k < d.t().size(); ++k) {
        if (k > 0) {
            EXPECT_LT(d.t()[k - 1], d.t()[k]);  // time order, each point once
        }
        got.insert({d.t()[k], d.y()[k]});
    }
    EXPECT_EQ(got, expected);
    EXPECT_EQ(ref.size(), static_cast<std::size_t>(kColumns) + 2);
    EXPECT_LE(d.t().size(), 4 * (kColumns + 2));
}

TEST(ColumnDecimation, SparseColumnsKeepTheirSamples) {
    // Fewer samples than columns: nothing to merge, the curve comes out as it went in.
    ColumnDecimator d(0.0, 10.0, 1000);
    const std::vector<double> t{0.0, 1.0, 2.5, 7.0, 10.0}, y{3.0, -1.0, 4.0, 1.0, -5.0};
    for (std::size_t k = 0; k < t.size(); ++k) d.add(t[k], y[k]);
    d.finish();
    EXPECT_EQ(std::vector<double>(d.t().begin(), d.t().end()), t);
    EXPECT_EQ(std::vector<double>(d.y().begin(), d.y().end()), y);
}

TEST(ColumnDecimation, NoColumnsKeepsEverySample) {
    ColumnDecimator d(0.0, 1.0, 0);
    for (int k = 0; k < 1000; ++k) d.add(k / 1000.0, (k * 7919) % 13);
    d.finish();
    ASSERT_EQ(d.t().size(), 1000);
    for (int k = 0; k < 1000; ++k) {
        EXPECT_EQ(d.t()[k], k / 1000.0);
        EXPECT_EQ(d.y()[k], (k * 7919) % 13);
    }
}

}  // namespace
