#pragma once
// Large arrays backed by transparent huge pages where the system offers them on request
// (/sys/kernel/mm/transparent_hugepage/enabled = madvise, Debian's default): call right after
// reserving an array of millions of elements and before writing it. On the virtual machines this
// project is measured on, a page fault and a TLB miss cost several times what they cost on bare
// metal; a 2-million-node glTF import spent about a third of its time faulting in 4 KiB pages and
// ran 1.5x faster with 2 MiB ones (docs/benchmarks.md, "Large glTF files"). Only advice: nothing
// changes where THP is off or the array is small, and nothing is allocated or touched.

#include <cstddef>
#include <vector>

namespace vfc {

void adviseHugePages(const void* data, size_t bytes);

// The vector's whole capacity.
template <class T>
void adviseHugePages(const std::vector<T>& v) {
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace vfc
