#pragma once
// Where a glTF accessor's elements lie, proven to be inside their buffers before anything reads
// them: tinygltf 2.7 checks none of this. Every offset is computed in 64 bits with overflow
// checks, so a hostile file cannot make a bounds test wrap around.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace vfc {

// Largest element count accepted for an accessor without a bufferView (all zeros): such an
// accessor costs no file bytes, so without a cap a 100-byte file could ask for gigabytes.
inline constexpr uint64_t kMaxZeroFilledElements = uint64_t(1) << 24;

struct AccessorView {
    uint32_t count = 0;
    int componentType = 0;  // TINYGLTF_COMPONENT_TYPE_*
    int components = 0;     // 1 (SCALAR) .. 16 (MAT4)
    bool normalized = false;
    bool isMatrix = false;
    size_t elementSize = 0;         // bytes of one element, column padding included
    const uint8_t* data = nullptr;  // element 0; nullptr means every base element is zero
    size_t stride = 0;
    // Sparse substitution: `sparseCount` element indices, strictly increasing and < count, and
    // their replacement values, tightly packed.
    uint32_t sparseCount = 0;
    int sparseIndexType = 0;
    const uint8_t* sparseIndices = nullptr;
    const uint8_t* sparseValues = nullptr;
};

[[nodiscard]] int componentSize(int componentType);  // bytes, 0 for an invalid type
[[nodiscard]] int componentCount(int type);          // 0 for an invalid type
[[nodiscard]] const char* accessorTypeName(int type);
[[nodiscard]] const char* componentTypeName(int componentType);

// The bytes of bufferView `view`, or why they do not fit their buffer.
[[nodiscard]] std::optional<std::string> bufferViewBytes(const tinygltf::Model& model, int view,
                                                         std::span<const uint8_t>& out);

// Checks accessor `index` completely (types, normalization, alignment, bounds of the base data
// and of the sparse indices and values, sparse index order) and describes it.
[[nodiscard]] std::optional<std::string> makeAccessorView(const tinygltf::Model& model, int index, AccessorView& out);

// Decodes the first `components` components of every element to float (normalized integers are
// mapped as the glTF spec says, others converted), sparse substitution applied. Matrices are
// not supported (asserted). out.size() becomes count * components; missing components are 0.
void readFloats(const AccessorView& view, int components, std::vector<float>& out);
// Decodes a SCALAR integer accessor (indices), sparse substitution applied.
void readIndices(const AccessorView& view, std::vector<uint32_t>& out);

}  // namespace vfc
