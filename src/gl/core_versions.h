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
// "4.6 down to 3.3": what the refusal messages say was asked for.
inline constexpr const char* kCoreVersionRange = "4.6 down to 3.3";
static_assert(kCoreVersions[0].major == 4 && kCoreVersions[0].minor == 6 && kCoreVersions[3].major == 3 &&
                  kCoreVersions[3].minor == 3,
              "kCoreVersionRange names the first and the last of kCoreVersions");

}  // namespace vfc
