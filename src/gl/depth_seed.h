#pragma once
// Seeding a frame's depth buffer from depth an occluder already drew in the same view, so the
// frame's hidden fragments fail the depth test before they are shaded (docs/occlusion.md,
// "Seeding the frame's depth"). What the frame shows does not change: each seed texel lies a
// margin behind the depth of a fragment that a leaf of the drawn set itself writes at that pixel,
// so the nearest fragment of every pixel still passes GL_LESS against the seed, and the ones behind
// it lose as they would against a cleared buffer.

#include <cstdint>
#include <string>
#include <vector>

#include "gl/shader_program.h"

namespace vfc {

// An occluder's depth image of the view the frame is drawn in, valid for that frame and view only:
// the occluder vouches that each texel is the window depth of a fragment of a leaf the frame draws,
// or the far plane where none was drawn.
struct DepthSeed {
    enum class Format : uint8_t {
        Packed,  // a DEPTH24_STENCIL8 texture whose depths already lie the margin behind: copied as it is
        Float,   // a float depth texture: drawn into the frame's depth with `margin` added
    };
    uint32_t texture = 0;
    int width = 0, height = 0;
    Format format = Format::Float;
    float margin = 0.0f;  // window depth still to add (0 for Packed: added when packing)
};

// Makes a Packed seed on the CPU from a depth image an occluder has there or reads back
// (occlusion/frame_depth_seed.h): on software GL the copy costs a tenth of the pass that a Float
// seed needs (docs/occlusion.md).
class PackedDepthSeed {
public:
    PackedDepthSeed() = default;
    PackedDepthSeed(const PackedDepthSeed&) = delete;
    PackedDepthSeed& operator=(const PackedDepthSeed&) = delete;
    ~PackedDepthSeed();
    // Packs width x height window depths (rows bottom first), each `margin` behind (clamped to the
    // far plane), and uploads them into the seed's texture, (re)made at that size.
    void upload(const float* depth, int width, int height, float margin);
    [[nodiscard]] DepthSeed seed() const { return {texture_, width_, height_, DepthSeed::Format::Packed, 0.0f}; }

private:
    std::vector<uint32_t> packed_;
    uint32_t texture_ = 0;
    int width_ = 0, height_ = 0;
};

// Whether frames start from their occluder's depth: Auto where it pays, on a hardware GPU (on
// software GL the seed costs about what it saves, docs/occlusion.md); On and Off whatever the GL.
enum class DepthSeedMode : uint8_t { Auto, On, Off };
// `mode` resolved for the current context.
[[nodiscard]] bool depthSeedWanted(DepthSeedMode mode);

// How DepthSeedPass::apply put a seed in: not at all, by a copy, or by a full-view pass.
enum class SeedApplied : uint8_t { No, Copied, Drawn };

// The renderer's side: puts a seed into the bound draw framebuffer's depth.
class DepthSeedPass {
public:
    DepthSeedPass() = default;
    DepthSeedPass(const DepthSeedPass&) = delete;
    DepthSeedPass& operator=(const DepthSeedPass&) = delete;
    ~DepthSeedPass();

    // Builds the Float seeds' program in the current context. False with a one-line `error`.
    bool init(std::string& error);
    // Writes `seed` into the depth of the current viewport, colour untouched: a Packed seed by a
    // copy where the framebuffer's depth can take one (a single-sample DEPTH24_STENCIL8
    // renderbuffer, GL 4.3), else, and a Float seed always, by a pass over the view. Changes
    // nothing and returns No when the seed does not fit: a viewport not at the origin or of
    // another size, or a depth buffer of fewer than 24 bits (it would swallow the margin). The
    // pass leaves GL_LESS depth testing on and depth and colour writes enabled; a copy changes no
    // state.
    SeedApplied apply(const DepthSeed& seed) const;

private:
    // The copy into the bound draw framebuffer (`framebuffer`, its depth attachment of object type
    // `type`, as apply() found them), where it can take one.
    [[nodiscard]] bool copyPacked(const DepthSeed& seed, const int viewport[4], int32_t framebuffer, int32_t type) const;
    void drawFloat(const DepthSeed& seed, const int viewport[4]) const;
    ShaderProgram program_;
    int32_t uDepth_ = -1, uOrigin_ = -1, uMargin_ = -1;
    uint32_t emptyVao_ = 0;
};

}  // namespace vfc
