#pragma once
// A history plot with a fixed scale (so heights compare across frames and cullers) and optional
// horizontal budget lines, e.g. at 16.7 and 33.3 ms (60 and 30 fps).

#include "ui/stats_history.h"

#include <initializer_list>

namespace vfc {

void plotWithBudgets(const char* label, const StatsHistory& h, float scaleMax, std::initializer_list<float> budgets,
                     const char* unit);

}  // namespace vfc
