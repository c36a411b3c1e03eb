#pragma once
// Two independent pieces of an import's work on the two cores of a small machine: `beside` on a
// second thread while `here` runs on this one. Where no thread can be started, both run here, one
// after the other. What either throws (bad_alloc under --max-memory) comes out of this call, once
// both are done: neither outlives the data it works on.

#include <cstddef>
#include <future>
#include <system_error>

namespace vfc {

// From this many draw items (or BVH items) on, an import's large steps are split over two
// threads; below it, starting a thread costs more than it saves (docs/benchmarks.md, "Large
// glTF files").
inline constexpr size_t kParallelImportMinItems = 100000;

template <class Beside, class Here>
void inParallel(Beside&& beside, Here&& here) {
    std::future<void> done;
    try {
        done = std::async(std::launch::async, beside);
    } catch (const std::system_error&) {  // no thread to be had
    }
    here();  // if it throws, `done`'s destructor waits for `beside` first
    if (done.valid())
        done.get();
    else
        beside();
}

}  // namespace vfc
