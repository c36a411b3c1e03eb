#pragma once
// The core-profile versions every context (window, OSMesa, EGL) is asked for, newest first, the
// first one the driver accepts taken. Asking for the floor alone would do on Mesa, which gives its
// newest version whatever is asked, but NVIDIA's driver gives exactly the version asked for and
// hides the extensions of newer ones: a 3.3 request there would turn off batched submission and
// GPU culling. 3.3 is vfcview's floor (docs/toolchain.md).

namespace vfc {

struct GlCoreVersion {
    int major, minor;
};
inline constexpr GlCoreVersion kCoreVersions[] = {{4, 6}, {4, 5}, {4, 3}, {3, 3}};

}  // namespace vfc
