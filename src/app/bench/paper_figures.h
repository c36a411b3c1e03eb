#pragma once
// The paper's own speedup figures (Tables 1-9), one row per algorithm row of a table.

#include <array>
#include <string_view>
#include <vector>

namespace vfc {

struct PaperFigure {
    int table;                   // 1..9
    std::string_view scene;      // case1 (factory), case2 (cell), case3 (shopfloor)
    std::string_view bv;         // aabb or sphere
    std::string_view algorithm;  // the paper's row label
    std::array<double, 4> speedup;  // general, random user, pure rotation, pure translation
};

[[nodiscard]] const std::vector<PaperFigure>& paperFigures();

}  // namespace vfc
