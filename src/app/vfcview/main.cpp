// vfcview entry point: parses the command line and hands over to the chosen mode.
#include "app/vfcview/cli.h"

#include <malloc.h>

int main(int argc, char** argv) {
    // glibc raises its mmap threshold each time a large block is freed, after which blocks of that
    // size come from the heap, where the freed ones stay resident: over a long walk the resident set
    // then climbs to the largest frame's transient buffers (visible sets, occluder lists of a
    // frame with 50,000 leaves) and stays there. A fixed threshold keeps every block over 1 MiB in
    // its own mapping, returned when freed (tests/soak: the resident set over 10,000 frames).
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    return vfc::runCli(argc, argv);
}
