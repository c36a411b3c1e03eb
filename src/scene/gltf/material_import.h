#pragma once
// Materials (base colour factor and base colour texture) and the images they use, decoded to
// RGBA8. Images are kept encoded while tinygltf parses (storeEncodedImage) and decoded here, so
// that a missing or corrupt image is a warning rather than a failed load.

#include "vfc/scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
struct Image;
}  // namespace tinygltf

namespace vfc {

// A tinygltf image-loader callback that decodes nothing: it keeps the bytes of images given by
// URI and leaves images in bufferViews alone (tinygltf hands those over without checking that
// the bufferView fits its buffer; we read them after validation).
bool storeEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int reqWidth,
                       int reqHeight, const unsigned char* bytes, int size, void* userData);

// Appends one Scene material per glTF material plus a default one (returned: the index for
// primitives without a material) and one Scene texture per decodable image used by a material.
// Scene material i is glTF material i, so `out` must have no materials yet. Requires
// validateModel() to have passed.
uint32_t importMaterials(const tinygltf::Model& model, Scene& out, std::vector<std::string>& warnings);

// Why a `width` x `height` image is not decoded when the images decoded before it take
// `decodedBytes` as RGBA (the end of a warning: "has unsupported dimensions ...", "has more than
// 64 Mpixel", "would take the decoded images past 1024 MiB"), or nothing. Decided from the
// image's header, before anything is allocated: at most 16384 a side, 2^26 pixels an image and
// 1 GiB for all images of a file.
[[nodiscard]] std::optional<std::string> imageRefusal(int width, int height, uint64_t decodedBytes);

}  // namespace vfc
