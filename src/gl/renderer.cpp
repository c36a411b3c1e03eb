#include "gl/renderer.h"

#include "draw/leaf_draw_items.h"
#include "draw/submit_support.h"
#include "gl/gl_loader.h"
#include "gl/submit_caps.h"
#include "vfc/math/frustum.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <limits>

namespace vfc {

bool Renderer::init(const Scene& scene, SubmitMode mode, std::string& error) {
    const std::optional<SubmitMode> resolved = resolveSubmitMode(mode, currentIndirectSupport(), scene, error);
    if (!resolved) return false;
    const bool indirect = *resolved != SubmitMode::PerLeaf;
    const bool textured = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const Material& m) { return m.texture >= 0; });
    if (!program_.build("scene.vert.glsl", "scene.frag.glsl", error, indirect ? kIndirectVertexVariant : "",
                        textured ? "" : kNoTexturesFragmentVariant))
        return false;
    if (!seedPass_.init(error)) return false;
    if (!gpu_.upload(scene, *resolved, error)) return false;
    gpuCuller_.reset();
    gpuCulled_ = false;  // no draw of this upload yet: nothing for readGpuCounters
    if (*resolved == SubmitMode::Gpu) {
        gpuCuller_ = std::make_unique<GpuCuller>();
        if (!gpuCuller_->init(error)) return false;
    }
    scene_ = &scene;
    u_ = {program_.uniform("uViewProjection"), program_.uniform("uModel"),    program_.uniform("uNormalMatrix"),
          program_.uniform("uBaseColor"),      program_.uniform("uHasTexture"), program_.uniform("uTexture"),
          program_.uniform("uLightDir"),      program_.uniform("uClipPlane")};
    timer_.init(!currentGlInfo().softwareRenderer());
    return true;
}

size_t Renderer::streamBufferBytes() const {
    return gpuCuller_ ? static_cast<size_t>(gpuCuller_->bufferBytes()) : submitter_.bufferBytes();
}

void Renderer::objectsMoved(const SceneHierarchy& h, const std::vector<glm::mat4>& transforms,
                            std::span<const uint32_t> moved, std::span<const uint32_t> changed) {
    gpu_.updateTransforms(transforms, moved);
    if (gpuCuller_) gpuCuller_->leafBoxesChanged(h, changed);
}

void Renderer::motionReset() {
    gpu_.updateTransforms(scene_->transforms, scene_->animation.animatedTransforms());
    if (gpuCuller_) gpuCuller_->dropTables();
}

void Renderer::draw(const SceneHierarchy& h, const VisibleSet& visible, const CameraPose& pose,
                    const Projection& projection, DrawCounters& counters, const DepthSeed* seed) {
    const auto t0 = std::chrono::steady_clock::now();
    timer_.begin();
    // gpu: the compute passes first (they bind programs of their own), against the frustum the CPU
    // cullers would be given for this view: its float planes and rounding slack make the test
    // conservative (docs/drawing.md). A degenerate view has none: the set is drawn as indirect.
    Frustum frustum;
    gpuCulled_ = gpuCuller_ && !makeFrustum(pose, projection, h.bvh.coordinateBound, frustum);
    if (gpuCulled_) gpuCuller_->cull(*scene_, h, visible.ranges(), frustum, true);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    // Coverage at pixel centres even where a driver gives the window multisampled storage: the
    // occluders' depth pass and their test assume it (docs/occlusion.md, "Why it is exact").
    glDisable(GL_MULTISAMPLE);
    glClearColor(0.62f, 0.68f, 0.75f, 1.0f);
    // The seed knows nothing of a clip plane: what it clips away could be what the seed holds.
    const bool trySeed = seed && !clipPlane_;
    glClear(trySeed ? GL_COLOR_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    counters.depthSeeded = trySeed && seedPass_.apply(*seed) != SeedApplied::No;
    if (trySeed && !counters.depthSeeded) glClear(GL_DEPTH_BUFFER_BIT);

    program_.use();
    const glm::mat4 viewProjection{projection.matrix() * pose.viewMatrix()};
    glUniformMatrix4fv(u_.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
    const glm::vec3 lightDir = glm::normalize(glm::vec3(0.35f, 0.85f, 0.4f));
    glUniform3fv(u_.lightDir, 1, glm::value_ptr(lightDir));
    glUniform1i(u_.texture, 0);
    glActiveTexture(GL_TEXTURE0);
    // Enabled only when asked, so frames without a cut-away are rasterized exactly as before.
    if (clipPlane_) {
        glEnable(GL_CLIP_DISTANCE0);
        glUniform4fv(u_.clipPlane, 1, glm::value_ptr(*clipPlane_));
    }

    counters.drawCalls = counters.commands = counters.triangles = counters.gpuCulledLeaves = 0;
    const auto bindTexture = [&](int32_t texture) {
        if (texture >= 0) glBindTexture(GL_TEXTURE_2D, gpu_.texture(texture));
    };
    if (gpuCulled_) {
        gpuCuller_->draw(gpu_, bindTexture, counters);
    } else if (gpu_.hasIndirectRecords()) {
        submitter_.draw(*scene_, gpu_, h, visible.ranges(), bindTexture, counters);
    } else {
        drawPerLeaf(h, visible, counters);
    }
    glBindVertexArray(0);
    if (clipPlane_) glDisable(GL_CLIP_DISTANCE0);
    timer_.end();
    counters.submitMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Renderer::drawPerLeaf(const SceneHierarchy& h, const VisibleSet& visible, DrawCounters& counters) {
    gpu_.bind();
    const Scene& scene = *scene_;
    // State is set only when it changes between consecutive draw items.
    uint32_t lastTransform = std::numeric_limits<uint32_t>::max();
    uint32_t lastMaterial = std::numeric_limits<uint32_t>::max();
    uint64_t drawCalls = 0, triangles = 0;
    for (const LeafRange& r : visible.ranges()) {
        forEachLeafDrawItem(scene, h, r.begin, r.end, [&](uint32_t, const DrawItem& d) {
            if (d.transform != lastTransform) {
                const auto& t = gpu_.transforms()[d.transform];
                glUniformMatrix4fv(u_.model, 1, GL_FALSE, glm::value_ptr(t.model));
                glUniformMatrix3fv(u_.normalMatrix, 1, GL_FALSE, glm::value_ptr(t.normal));
                lastTransform = d.transform;
            }
            if (d.material != lastMaterial) {
                const Material& m = scene.materials[d.material];
                glUniform4fv(u_.baseColor, 1, glm::value_ptr(m.baseColor));
                const uint32_t tex = gpu_.texture(m.texture);
                glUniform1i(u_.hasTexture, tex != 0);
                if (tex) glBindTexture(GL_TEXTURE_2D, tex);
                lastMaterial = d.material;
            }
            gpu_.draw(d);
            ++drawCalls;
            triangles += d.indexCount / 3;
        });
    }
    counters.drawCalls = counters.commands = drawCalls;
    counters.triangles = triangles;
}

}  // namespace vfc
