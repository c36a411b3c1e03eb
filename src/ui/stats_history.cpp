#include "ui/stats_history.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vfc {

double nearestRankQuantile(std::vector<float>& values, double q) {
    if (values.empty()) return 0.0;
    const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    const size_t k = std::clamp<size_t>(rank, 1, values.size()) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

void StatsHistory::push(double v) {
    values_[next_] = static_cast<float>(v);
    next_ = (next_ + 1) % values_.size();
    count_ = std::min(count_ + 1, values_.size());
}

std::vector<float> StatsHistory::ordered() const {
    std::vector<float> out;
    out.reserve(count_);
    const size_t first = (next_ + values_.size() - count_) % values_.size();
    for (size_t i = 0; i < count_; ++i) out.push_back(values_[(first + i) % values_.size()]);
    return out;
}

double StatsHistory::mean() const {
    if (count_ == 0) return 0.0;
    const auto v = ordered();
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double StatsHistory::p95() const {
    auto v = ordered();
    return nearestRankQuantile(v, 0.95);
}

}  // namespace vfc
