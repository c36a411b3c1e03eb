#pragma once
// `vfcview bench --animate`: the paper's section 5 conjecture, that OBBs suit moving objects
// better than AABBs because they "do not have to be updated when the object rotates", measured.
// The built-in factory scenes' robots, forklifts and conveyor loads move (scene_animation.h);
// every frame the hierarchy's volumes that the culler reads are refit (HierarchyRefitter), the
// culler is told which nodes moved (Culler::volumesChanged) and the view is culled. Per culler and
// refit: µs per frame of the refit, of the culler's update and of the cull, over interleaved
// rounds, and what the tighter or looser volumes let through (docs/benchmarks.md "Moving objects").

#include "vfc/cull/cull_stats.h"
#include "vfc/math/frustum.h"
#include "vfc/scene/hierarchy_refit.h"

#include <optional>
#include <string>
#include <vector>

namespace vfc {

struct AnimatedVariant {
    std::string spec;   // the culler
    std::string refit;  // "AABB from vertices", "AABB from local box", "OBB transformed", ...
    RefitVolumes volumes;
    // Per round, summed over the path: the refit of the moved leaves, of their ancestors, the
    // culler's update (volumesChanged) and the cull.
    std::vector<double> leafMicros, ancestorMicros, updateMicros, cullMicros;
    CullStats totals;  // from one counting pass over the path
};

struct AnimatedCell {
    std::string scene, path;
    int frames = 0;
    uint32_t nodes = 0, leaves = 0;
    size_t joints = 0, movingLeaves = 0, movingPoints = 0, changedNodes = 0;
    std::vector<double> poseMicros;  // per round: posing the joints, once per frame (every variant shares it)
    std::vector<AnimatedVariant> variants;
};

// The paper's cullers with their four optimizations, simd-aabb and the frontier.
[[nodiscard]] std::vector<std::string> defaultAnimationSpecs();
// A variant per refit of the volume each spec reads: AABB cullers twice (from the vertices, from
// the local box), OBB and k-DOP cullers with the OBBs transformed, sphere cullers with the spheres.
// Returns an error line for an unknown spec or one that reads no volume.
[[nodiscard]] std::optional<std::string> animatedVariants(const std::vector<std::string>& specs,
                                                          std::vector<AnimatedVariant>& out);

// The largest coordinateBound the hierarchy reaches over the frames' times: the frusta of an
// animated path are made with it.
[[nodiscard]] float animatedCoordinateBound(const Scene& scene, const SceneHierarchy& h, int frames);

// Measures every variant along `frames` (frame k at k * kAnimationStepSeconds), `repeats`
// interleaved rounds after a counting pass that doubles as the warm-up.
[[nodiscard]] AnimatedCell measureAnimatedCell(const Scene& scene, const SceneHierarchy& h,
                                               const std::vector<Frustum>& frames,
                                               std::vector<AnimatedVariant> variants, int repeats);

}  // namespace vfc
