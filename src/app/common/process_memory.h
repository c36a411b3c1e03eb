#pragma once
// The process's memory, as reports show it: the resident set now (to see growth frame by frame)
// and its peak (getrusage). Linux; elsewhere both are 0.

#include <cstdint>

namespace vfc {

[[nodiscard]] uint64_t residentBytes();      // /proc/self/statm, resident pages
[[nodiscard]] uint64_t peakResidentBytes();  // getrusage(RUSAGE_SELF).ru_maxrss

}  // namespace vfc
