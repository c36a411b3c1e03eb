// vfcview entry point: parses the command line and hands over to the chosen mode.
#include "app/vfcview/cli.h"
#include "app/vfcview/memory_limit.h"
#include "app/cli/command_parser.h"

#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <new>
#include <system_error>

int main(int argc, char** argv) {
    // A reader that goes away part-way (`-o /dev/stdout | head`, a FIFO's reader) makes a write
    // fail with EPIPE, which the writer reports in one line, instead of killing the process
    // silently with SIGPIPE before its other results are written.
    std::signal(SIGPIPE, SIG_IGN);
    // glibc raises its mmap threshold each time a large block is freed, after which blocks of that
    // size come from the heap, where the freed ones stay resident: over a long walk the resident set
    // then climbs to the largest frame's transient buffers (visible sets, occluder lists of a
    // frame with 50,000 leaves) and stays there. A fixed threshold keeps every block over 1 MiB in
    // its own mapping, returned when freed (tests/soak: the resident set over 10,000 frames).
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    // Fixing the mmap threshold also freezes the trim threshold at 128 KiB: llvmpipe's per-draw
    // scratch blocks (hundreds of KiB, freed at the end of each draw) then give the top of the
    // heap back to the kernel and fault it in again on every one of a multi-draw's commands, which
    // cost the city's indirect frame three times its draw time (docs/drawing.md). 32 MiB of free
    // heap top may stay resident instead: a fixed amount, not growth.
    mallopt(M_TRIM_THRESHOLD, 32 << 20);
    // Memory that runs out outside an import (which reports it itself), for instance under
    // --max-memory: one line and exit 2, not an abort. The fork-join pool brings a worker's
    // failure here too, and the viewer's loader thread reports its own.
    try {
        return vfc::runCli(argc, argv);
    } catch (const std::bad_alloc&) {
        if (const uint64_t limit = vfc::memoryLimit())
            std::fprintf(stderr, "vfcview: out of memory (--max-memory %llu MiB)\n",
                         static_cast<unsigned long long>(limit >> 20));
        else
            std::fputs("vfcview: out of memory\n", stderr);
        return 2;
    } catch (const std::system_error& e) {
        // A thread that cannot start (the frame watchdog, the pool's worker: EAGAIN), whose stack
        // is data, so that a tight --max-memory ends here too; or another call the system refused.
        const std::string what = vfc::cli::oneLine(e.what());
        const uint64_t limit = vfc::memoryLimit();
        if (limit && e.code() == std::errc::resource_unavailable_try_again)
            std::fprintf(stderr, "vfcview: %s (--max-memory %llu MiB)\n", what.c_str(),
                         static_cast<unsigned long long>(limit >> 20));
        else
            std::fprintf(stderr, "vfcview: %s\n", what.c_str());
        return 2;
    }
}
