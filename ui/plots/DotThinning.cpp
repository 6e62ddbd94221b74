#include "DotThinning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace chainlab::ui {

void thinDotsToCells(const DotGrid& grid, QVector<double>& t, QVector<double>& v) {
    if (grid.widthPx <= 0.0 || grid.heightPx <= 0.0 || grid.cellPx <= 0.0 ||
        grid.xUpper <= grid.xLower || grid.yUpper <= grid.yLower)
        return;
    const double perColumn = grid.widthPx / (grid.cellPx * (grid.xUpper - grid.xLower));
    const double perRow = grid.heightPx / (grid.cellPx * (grid.yUpper - grid.yLower));
    const auto rows = static_cast<long long>(std::ceil(grid.heightPx / grid.cellPx)) + 1;
    std::vector<char> taken(static_cast<std::size_t>(rows), 0);
    std::vector<long long> touched;  // the rows taken in the current column, to clear
    long long column = std::numeric_limits<long long>::min();
    int kept = 0;
    for (int k = 0; k < t.size(); ++k) {
        const double row = std::floor((v[k] - grid.yLower) * perRow);
        bool keep = !(row >= 0.0 && row < static_cast<double>(rows));  // NaN and outside: kept
        if (!keep) {
            const double x = std::floor((t[k] - grid.xLower) * perColumn);
            const auto c = static_cast<long long>(std::clamp(x, -1e18, 1e18));
            if (c != column) {
                for (long long r : touched) taken[static_cast<std::size_t>(r)] = 0;
                touched.clear();
                column = c;
            }
            const auto r = static_cast<long long>(row);
            keep = !taken[static_cast<std::size_t>(r)];
            if (keep) {
                taken[static_cast<std::size_t>(r)] = 1;
                touched.push_back(r);
            }
        }
        if (keep) {
            t[kept] = t[k];
            v[kept] = v[k];
            ++kept;
        }
    }
    t.resize(kept);
    v.resize(kept);
}

}  // namespace chainlab::ui
