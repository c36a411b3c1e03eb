#include "scene/builtin/factory_kit.h"

#include <cmath>

namespace vfc {

int32_t FactoryKit::hallSection(int32_t parent, float x0, float x1, float width, float height, float bay,
                                bool closeStart, bool closeEnd) {
    const int32_t g = a_.group(parent);
    const float len = x1 - x0;
    const float hw = width * 0.5f;
    const std::string dims = std::to_string(static_cast<int>(len * 10)) + "x" + std::to_string(static_cast<int>(width * 10)) +
                             "x" + std::to_string(static_cast<int>(height * 10));
    // The section's own frame starts at x0, so equal sections share every mesh.
    const uint32_t xf = a_.transform(translation({x0, 0, 0}));
    part(g, xf, key("floor" + dims), pal_.concrete,
         [&](MeshBuilder& b) { b.box(translation({len / 2, -0.1f, 0}), {len, 0.2f, width}); });
    part(g, xf, key("aisle-marking" + dims), pal_.marking, [&](MeshBuilder& b) {
        for (float z : {-4.0f, 4.0f}) b.box(translation({len / 2, 0.005f, z}), {len, 0.01f, 0.12f});
    });
    part(g, xf, key("roof" + dims), pal_.roof,
         [&](MeshBuilder& b) { b.box(translation({len / 2, height + 0.15f, 0}), {len, 0.3f, width}); });
    for (float side : {-1.0f, 1.0f})
        part(g, xf, key(side < 0 ? "wall-left" + dims : "wall-right" + dims), pal_.wall,
             [&](MeshBuilder& b) { b.box(translation({len / 2, height / 2, side * (hw + 0.1f)}), {len, height, 0.2f}); });
    if (closeStart)
        part(g, xf, key("end-wall-start" + dims), pal_.wall,
             [&](MeshBuilder& b) { b.box(translation({-0.1f, height / 2, 0}), {0.2f, height, width + 0.4f}); });
    if (closeEnd)
        part(g, xf, key("end-wall-end" + dims), pal_.wall,
             [&](MeshBuilder& b) { b.box(translation({len + 0.1f, height / 2, 0}), {0.2f, height, width + 0.4f}); });

    const int pillars = std::max(1, static_cast<int>(std::lround(len / bay)));
    const float step = len / static_cast<float>(pillars);
    for (int k = 0; k < pillars; ++k) {
        const float x = x0 + step * (static_cast<float>(k) + 0.5f);
        // I-beam pillars along both walls.
        for (float side : {-1.0f, 1.0f}) {
            const uint32_t px = a_.transform(translation({x, 0, side * (hw - 0.4f)}));
            part(g, px, key("pillar", height), pal_.pillar, [&](MeshBuilder& b) {
                b.box(translation({0, height / 2, -0.18f}), {0.4f, height, 0.04f});
                b.box(translation({0, height / 2, 0.18f}), {0.4f, height, 0.04f});
                b.box(translation({0, height / 2, 0}), {0.04f, height, 0.32f});
            });
        }
        // Roof truss between the pillar pair: chords plus a vertical every 4 m.
        const uint32_t tx = a_.transform(translation({x, height - 1.6f, 0}));
        part(g, tx, key("truss", width), pal_.steel, [&](MeshBuilder& b) {
            b.box(translation({0, 1.5f, 0}), {0.2f, 0.2f, width - 0.8f});
            b.box(translation({0, 0.1f, 0}), {0.2f, 0.2f, width - 0.8f});
            const int verticals = static_cast<int>(width / 4.0f);
            for (int i = 0; i <= verticals; ++i) {
                const float z = -hw + 0.4f + (width - 0.8f) * static_cast<float>(i) / static_cast<float>(verticals);
                b.box(translation({0, 0.8f, z}), {0.12f, 1.4f, 0.12f});
            }
        });
        // Two hanging lamps per truss, over the lines on each side of the aisle.
        for (float z : {-hw * 0.5f, hw * 0.5f}) {
            const uint32_t lx = a_.transform(translation({x, height - 1.6f, z}));
            part(g, lx, key("lamp"), pal_.lamp, [&](MeshBuilder& b) {
                b.cylinder(translation({0, -1.3f, 0}), 0.45f, 0.12f, 0.3f, detail_.round);
                b.cylinder(translation({0, -1.0f, 0}), 0.02f, 0.02f, 1.0f, 4, false);
            });
        }
    }
    return g;
}

}  // namespace vfc
