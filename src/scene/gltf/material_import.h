#pragma once
// Materials (base colour factor and base colour texture) and the images they use, decoded to
// RGBA8. Images are kept encoded while tinygltf parses (storeEncodedImage) and decoded here, so
// that a missing or corrupt image is a warning rather than a failed load.

#include "vfc/scene/scene.h"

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

}  // namespace vfc
