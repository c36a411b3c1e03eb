#include "scene/gltf/material_import.h"

#include "scene/gltf/accessor_view.h"

#include <tiny_gltf.h>

#include <stb_image.h>

#include <cmath>
#include <limits>

namespace vfc {
namespace {

using std::to_string;

// Decoded images are capped before anything is allocated (stb reads the size from the header):
// a file that declares a 60000x60000 texture, or hundreds of large ones, loads untextured with a
// warning instead of exhausting memory. 16384 is the largest side GL 4.x guarantees.
constexpr int kMaxImageSide = 16384;
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 26;  // 64 Mpixel: 256 MiB as RGBA
constexpr uint64_t kMaxTextureBytes = uint64_t(1) << 30;  // all decoded images together

// The encoded bytes of image `i`, or empty when tinygltf could not read its file.
std::span<const uint8_t> encodedBytes(const tinygltf::Model& model, size_t i) {
    const auto& img = model.images[i];
    if (img.bufferView >= 0) {
        std::span<const uint8_t> bytes;
        if (bufferViewBytes(model, img.bufferView, bytes)) return {};  // validated: cannot happen
        return bytes;
    }
    return img.as_is ? std::span<const uint8_t>(img.image) : std::span<const uint8_t>();
}

}  // namespace

std::optional<std::string> imageRefusal(int w, int h, uint64_t decodedBytes) {
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
        return "has unsupported dimensions " + to_string(w) + "x" + to_string(h);
    const uint64_t pixels = uint64_t(w) * uint64_t(h);
    if (pixels > kMaxImagePixels)
        return "(" + to_string(w) + "x" + to_string(h) + ") has more than " + to_string(kMaxImagePixels >> 20) + " Mpixel";
    if (decodedBytes + 4 * pixels > kMaxTextureBytes)
        return "would take the decoded images past " + to_string(kMaxTextureBytes >> 20) + " MiB";
    return std::nullopt;
}

namespace {

// Decodes image `i` into a Scene texture; false (with a warning) when it cannot. `decodedBytes`:
// what the images decoded so far take, counted against kMaxTextureBytes.
bool decodeImage(const tinygltf::Model& model, size_t i, Texture& out, uint64_t& decodedBytes,
                 std::vector<std::string>& warnings) {
    const auto& img = model.images[i];
    const std::string name = "image " + to_string(i) + (img.uri.empty() || img.uri.starts_with("data:") ? "" : " ('" + img.uri + "')");
    const auto bytes = encodedBytes(model, i);
    if (bytes.empty()) {
        warnings.push_back(name + " could not be read; its materials are untextured");
        return false;
    }
    if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
        warnings.push_back(name + " is too large; its materials are untextured");
        return false;
    }
    const int size = static_cast<int>(bytes.size());
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &comp)) {
        warnings.push_back(name + " is not a decodable image (" + stbi_failure_reason() + "); its materials are untextured");
        return false;
    }
    if (const auto why = imageRefusal(w, h, decodedBytes)) {
        warnings.push_back(name + " " + *why + "; its materials are untextured");
        return false;
    }
    stbi_uc* rgba = stbi_load_from_memory(bytes.data(), size, &w, &h, &comp, 4);
    if (!rgba) {
        warnings.push_back(name + " could not be decoded (" + stbi_failure_reason() + "); its materials are untextured");
        return false;
    }
    out.name = img.name.empty() ? (img.uri.starts_with("data:") ? "image " + to_string(i) : img.uri) : img.name;
    out.width = static_cast<uint32_t>(w);
    out.height = static_cast<uint32_t>(h);
    out.rgba.assign(rgba, rgba + size_t(w) * size_t(h) * 4);
    stbi_image_free(rgba);
    decodedBytes += out.rgba.size();
    return true;
}

glm::vec4 baseColorFactor(const tinygltf::Material& m, size_t i, std::vector<std::string>& warnings) {
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2]) || !std::isfinite(f[3])) {
        warnings.push_back("material " + to_string(i) + ": invalid baseColorFactor; white used");
        return glm::vec4(1.0f);
    }
    return glm::clamp(glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3])), 0.0f, 1.0f);
}

}  // namespace

bool storeEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                       const unsigned char* bytes, int size, void*) {
    if (image->bufferView >= 0) return true;  // `bytes` may point outside its buffer: not touched
    image->image.assign(bytes, bytes + std::max(size, 0));
    image->as_is = true;
    return true;
}

uint32_t importMaterials(const tinygltf::Model& model, Scene& out, std::vector<std::string>& warnings) {
    // Every image is decoded, used or not, so that a corrupt one is reported like the validator
    // does; only used ones are kept.
    std::vector<int32_t> imageTexture(model.images.size(), -1);
    std::vector<Texture> decoded(model.images.size());
    std::vector<bool> ok(model.images.size());
    uint64_t decodedBytes = 0;
    for (size_t i = 0; i < model.images.size(); ++i) ok[i] = decodeImage(model, i, decoded[i], decodedBytes, warnings);

    for (size_t i = 0; i < model.materials.size(); ++i) {
        const auto& m = model.materials[i];
        Material mat;
        mat.name = m.name.empty() ? "material " + to_string(i) : m.name;
        mat.baseColor = baseColorFactor(m, i, warnings);
        const auto& info = m.pbrMetallicRoughness.baseColorTexture;
        if (info.index >= 0) {
            if (info.texCoord != 0)
                warnings.push_back("material " + to_string(i) + ": base colour texture uses TEXCOORD_" +
                                   to_string(info.texCoord) + "; TEXCOORD_0 is used instead");
            const int source = model.textures[static_cast<size_t>(info.index)].source;
            if (source < 0) {
                warnings.push_back("texture " + to_string(info.index) + " has no image source (an extension's?)");
            } else if (ok[static_cast<size_t>(source)]) {
                auto& slot = imageTexture[static_cast<size_t>(source)];
                if (slot < 0) {
                    slot = static_cast<int32_t>(out.textures.size());
                    out.textures.push_back(std::move(decoded[static_cast<size_t>(source)]));
                }
                mat.texture = slot;
            }
        }
        out.materials.push_back(std::move(mat));
    }
    out.materials.push_back(Material{"default", glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), -1});
    return static_cast<uint32_t>(out.materials.size() - 1);
}

}  // namespace vfc
