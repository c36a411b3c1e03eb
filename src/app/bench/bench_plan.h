#pragma once
// What `vfcview bench` measures: the rows of the paper's Tables 1-9 as culler specs, grouped by
// the baseline they are compared with, plus our additional rows.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vfc {

enum class BenchGroup : uint8_t { Aabb, Sphere, Simple };  // Tables 1-3, 4-6, 7-9

struct BenchRow {
    BenchGroup group;
    std::string_view label;  // the paper's row label, or ours for additional rows
    std::string_view spec;   // culler spec
    bool inPaper;            // false: an additional row (n/p indices, SIMD, Performer)
};

[[nodiscard]] const std::vector<BenchRow>& benchRows();
[[nodiscard]] std::string_view baselineSpec(BenchGroup g);  // clip-aabb or exact-sphere
[[nodiscard]] std::string_view groupTitle(BenchGroup g);
// The paper's table number for a group and a built-in scene (factory = case 1, ...), if any.
[[nodiscard]] std::optional<int> paperTable(BenchGroup g, std::string_view scene);
// The paper's figure for a row, table and navigation column (0..3), if it has one.
[[nodiscard]] std::optional<double> paperSpeedup(int table, std::string_view label, int column);

// Every distinct culler spec the plan runs (baselines included), in a stable order.
[[nodiscard]] std::vector<std::string> benchSpecs();

}  // namespace vfc
