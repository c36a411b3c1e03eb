#include "ui/stats_history.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vfc {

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
    if (count_ == 0) return 0.0;
    auto v = ordered();
    const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
    const size_t k = std::clamp<size_t>(rank, 1, v.size()) - 1;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

}  // namespace vfc
