#pragma once
// Hardware occlusion queries against the depth buffer bound at the time: does any sample of what
// is drawn between begin() and end() pass the depth test? One query may cover several shapes (a
// CHC++ multiquery): bounding boxes drawn here, with depth and colour writes off and moved towards
// the viewer by a depth margin, and whatever else the caller draws the same way (chc++ draws
// leaves through DepthPass::bindForQueries). GL_ANY_SAMPLES_PASSED_CONSERVATIVE where the context
// has it (GL 4.3), GL_ANY_SAMPLES_PASSED otherwise (GL 3.3).

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <span>
#include <string>
#include <vector>

#include "gl/shader_program.h"
#include "vfc/math/bounds.h"

namespace vfc {

class BoxQueries {
public:
    BoxQueries() = default;
    BoxQueries(const BoxQueries&) = delete;
    BoxQueries& operator=(const BoxQueries&) = delete;
    ~BoxQueries();

    // False with a one-line `error` when the context has no occlusion queries. `sampleSpread`: how
    // far (pixels) a fragment's sample may lie from its exact position (occlusion/screen_box.h).
    bool init(double sampleSpread, std::string& error);
    // Whether the queries are GL_ANY_SAMPLES_PASSED_CONSERVATIVE.
    [[nodiscard]] bool conservative() const;

    // A box to query, and how far (window depth) to move it towards the viewer.
    struct Box {
        Aabb box;
        float depthMargin = 0.0f;
    };

    // Readies box drawing (program, no depth writes) for the frame's view-projection; the caller's
    // framebuffer and depth buffer are the ones queried.
    void bindForQueries(const glm::mat4& viewProjection);
    // Starts a query: what is drawn until end() counts (boxes by drawBoxes(), after
    // bindForQueries(), or anything else drawn without depth writes); returns its handle (valid
    // until release()). One query at a time.
    uint32_t begin();
    // Each box's faces that face the viewer, moved towards it by the box's margin and further by
    // four sample spreads of their depth slope (polygon offset): a fragment of geometry inside the
    // box samples the depth of a point up to the spread from its pixel, and the box's own fragment
    // another, and the slope's largest component is at least 1/sqrt(2) of the gradient
    // (docs/occlusion.md, "chc++"). The faces turned away are culled: behind the front ones, but
    // moved by their own steep slope they could come in front of them.
    void drawBoxes(std::span<const Box> boxes);
    void end();
    [[nodiscard]] bool available(uint32_t query) const;
    // Whether any sample passed; waits when the result is not available yet.
    [[nodiscard]] bool anySamplesPassed(uint32_t query) const;
    void release(uint32_t query);  // back to the pool

private:
    ShaderProgram program_;
    int32_t uViewProjection_ = -1, uBoxMin_ = -1, uBoxSize_ = -1, uDepthMargin_ = -1;
    uint32_t vao_ = 0;
    uint32_t target_ = 0;
    float slopeFactor_ = 0.0f;  // glPolygonOffset's factor, negative: towards the viewer
    std::vector<uint32_t> free_, all_;
};

}  // namespace vfc
