#pragma once
// Debug line geometry, built on the CPU each frame (no GL here): the bounding boxes of the nodes
// a culler visited, coloured by its verdict, and of the leaves the occlusion stage removed (F3),
// and the edges of a frustum (F5).

#include "vfc/math/frustum.h"
#include "vfc/scene/cull_hierarchy.h"
#include "vfc/scene/visible_set.h"

#include <cstdint>
#include <vector>

namespace vfc {

struct LineVertex {
    glm::vec3 position;
    glm::vec4 color;
};

// Appends the 12 edges of each visited node's AABB: red outside, green inside, yellow
// intersecting. `verdicts` is what Culler::recordVerdicts wrote (kNotVisited: skipped). Only
// nodes up to `maxDepth` are drawn, so a deep tree stays readable.
void appendVerdictBoxes(const CullHierarchy& h, const std::vector<uint8_t>& verdicts, uint32_t maxDepth,
                        std::vector<LineVertex>& out);

// Appends the edges of the AABB of each leaf of `frustumVisible` that is not in `drawn`, blue: the
// occlusion stage's removals, as red marks the frustum stage's (appendVerdictBoxes).
void appendOccludedLeafBoxes(const CullHierarchy& h, const VisibleSet& frustumVisible, const VisibleSet& drawn,
                             std::vector<LineVertex>& out);

// Appends the 12 edges of the frustum plus the 4 lines from the eye to the near corners.
void appendFrustumLines(const Frustum& f, const glm::vec4& color, std::vector<LineVertex>& out);

}  // namespace vfc
