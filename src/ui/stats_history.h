#pragma once
// A fixed-length history of one per-frame measurement (frame ms, cull us) for the plots, with the
// mean and 95th percentile over what it holds. No ImGui here, so it is testable on its own.

#include <cstddef>
#include <vector>

namespace vfc {

// The nearest-rank quantile (q in (0, 1]) of `values`, reordering them; 0 when empty.
[[nodiscard]] double nearestRankQuantile(std::vector<float>& values, double q);

class StatsHistory {
public:
    explicit StatsHistory(size_t capacity = 240) : values_(capacity, 0.0f) {}

    void push(double v);
    void clear() { count_ = 0, next_ = 0; }
    [[nodiscard]] size_t size() const { return count_; }
    [[nodiscard]] size_t capacity() const { return values_.size(); }
    // Oldest first, for a plot that scrolls from right to left.
    [[nodiscard]] std::vector<float> ordered() const;
    [[nodiscard]] double mean() const;
    [[nodiscard]] double p95() const;  // nearest-rank; 0 when empty
    [[nodiscard]] double latest() const { return count_ ? values_[(next_ + values_.size() - 1) % values_.size()] : 0.0; }

private:
    std::vector<float> values_;
    size_t count_ = 0, next_ = 0;
};

}  // namespace vfc
