#pragma once
// The cullers the paper compares against (section 4), the Simple sphere variants (section 2.4),
// and the no-op reference. All share the traversal skeleton of traversal.h.

#include "vfc/cull/culler.h"

#include <memory>

namespace vfc {

class ForkJoinPool;

// DirectModel: 8 AABB corners to homogeneous clip space, outcodes (AND != 0 -> OUTSIDE,
// OR == 0 -> INSIDE), never dividing by w.
std::unique_ptr<Culler> makeClipAabbCuller();
// Cosmo3D: sphere against the planes with early out, plus an exact distance test near the
// frustum's edges and corners, so no sphere that misses the frustum is reported INTERSECTING.
std::unique_ptr<Culler> makeExactSphereCuller();
// Performer: plain sphere-plane loop in Performer's order (left, right, near, far, top, bottom).
std::unique_ptr<Culler> makePlaneSphereCuller();

enum class SimpleSphereVariant { Symmetric, Octant, NonSymmetric };
// Section 2.4: centres in view space, where the side planes pass through the origin with one zero
// normal component and near/far normals are (0, 0, +-1).
std::unique_ptr<Culler> makeSimpleSphereCuller(SimpleSphereVariant v);
// Beyond the paper: the centre/extent AABB test against all six planes at once in SIMD lanes.
std::unique_ptr<Culler> makeSimdAabbCuller();
// Beyond the paper: the hierarchy collapsed into a 4- or 8-wide tree tested in SIMD lanes
// (SSE2, AVX2 chosen at run time, scalar twin), with masking per lane.
std::unique_ptr<Culler> makeWideAabbCuller(int width);
// Beyond the paper: no hierarchy, every leaf's AABB in one SIMD batch, one bit per leaf.
std::unique_ptr<Culler> makeFlatAabbCuller();
// Beyond the paper: last frame's cut through the hierarchy, updated from the camera's motion.
// Adaptive (the registry's): walks like simd-aabb while keeping the cut costs more than walking,
// and sweeps sorted lists of the leaves once a translation has lasted long enough to pay for them.
// AlwaysKeepCut: keeps the cut whenever the motion allows, never sweeps (for tests and
// measurements). SweepsAtOnce: the registry's, but with the sweep built on the first frame of a
// translation (for tests and measurements).
enum class FrontierPolicy { Adaptive, AlwaysKeepCut, SweepsAtOnce };
std::unique_ptr<Culler> makeFrontierAabbCuller(FrontierPolicy policy);
// Beyond the paper: simd-aabb's traversal with subtrees walked in parallel on `pool` (null: the
// process's shared pool, else one that outlives the culler). One thread below 40,000 nodes (an
// estimate). Adaptive (the registry's): also for 32-1,024 culls after a fork no worker joined.
// AlwaysFork: forks whenever a cull reaches two pieces (for tests of the forked walk).
enum class ForkPolicy { Adaptive, AlwaysFork };
std::unique_ptr<Culler> makeParallelSimdAabbCuller(ForkJoinPool* pool = nullptr,
                                                   ForkPolicy policy = ForkPolicy::Adaptive);
// Everything visible.
std::unique_ptr<Culler> makeNoneCuller();

}  // namespace vfc
