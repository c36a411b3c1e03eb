#pragma once
// An off-screen framebuffer: a colour renderbuffer (RGBA8, or R32UI for the item-id oracle) and a
// 24-bit depth renderbuffer. Headless contexts draw here (OSMesa and EGL then share one code path);
// the viewer may use it for screenshots without overlays.

#include <cstdint>
#include <string>

namespace vfc {

// Rgba8: the renderer's colour. R32ui: one unsigned integer per pixel (item ids), never blended
// or filtered, so the value written is the value read back.
enum class ColorFormat : uint8_t { Rgba8, R32ui };

class RenderTarget {
public:
    RenderTarget() = default;
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;
    ~RenderTarget();

    // (Re)creates the buffers at `width` x `height` in the current context. False with `error` set
    // when the size exceeds the driver's limits or the framebuffer is incomplete.
    bool create(int width, int height, std::string& error, ColorFormat format = ColorFormat::Rgba8);
    void bind() const;  // as the draw and read framebuffer, with the viewport covering it
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] uint32_t framebuffer() const { return fbo_; }

private:
    void destroy();
    uint32_t fbo_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace vfc
