#include "scene/gltf/accessor_view.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

namespace vfc {
namespace {

using std::to_string;

// a + b, or nothing when it overflows.
std::optional<uint64_t> add(uint64_t a, uint64_t b) {
    if (a > std::numeric_limits<uint64_t>::max() - b) return std::nullopt;
    return a + b;
}
std::optional<uint64_t> mul(uint64_t a, uint64_t b) {
    if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a) return std::nullopt;
    return a * b;
}

// Matrix columns of 1- and 2-byte components start on 4-byte boundaries (glTF 2.0, 3.6.2.4).
size_t elementBytes(int type, int componentType) {
    const size_t c = static_cast<size_t>(componentSize(componentType));
    switch (type) {
    case TINYGLTF_TYPE_MAT2: return c == 1 ? 8 : 4 * c;
    case TINYGLTF_TYPE_MAT3: return c == 1 ? 12 : c == 2 ? 24 : 9 * c;
    case TINYGLTF_TYPE_MAT4: return 16 * c;
    default: return static_cast<size_t>(componentCount(type)) * c;
    }
}

// Checks that `count` tightly packed items of `itemSize` bytes at `offset` fit bufferView `view`;
// returns a pointer to the first.
std::optional<std::string> packedRange(const tinygltf::Model& model, int view, uint64_t offset, uint64_t count,
                                       uint64_t itemSize, const std::string& what, const uint8_t*& out) {
    std::span<const uint8_t> bytes;
    if (auto err = bufferViewBytes(model, view, bytes)) return what + ": " + *err;
    const auto size = mul(count, itemSize);
    const auto end = size ? add(offset, *size) : std::nullopt;
    if (!end || *end > bytes.size())
        return what + " does not fit bufferView " + to_string(view) + " (byteLength " + to_string(bytes.size()) + ")";
    out = bytes.data() + offset;
    return std::nullopt;
}

uint32_t loadIndex(const uint8_t* p, int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

template <typename T>
float toFloat(const uint8_t* p, bool normalized) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<float>(v);
    } else {
        if (!normalized) return static_cast<float>(v);
        // glTF: unsigned c / max; signed max(c / max, -1).
        constexpr float kMax = static_cast<float>(std::numeric_limits<T>::max());
        return std::max(static_cast<float>(v) / kMax, -1.0f);
    }
}

// Calls fn(elementIndex, bytes) for every element, base data first, then the sparse
// substitutions (which therefore overwrite what the base wrote).
template <typename Fn>
void forEachElement(const AccessorView& v, Fn&& fn) {
    static const uint8_t kZeros[64] = {};
    for (uint32_t i = 0; i < v.count; ++i) fn(i, v.data ? v.data + size_t(i) * v.stride : kZeros);
    const size_t indexSize = static_cast<size_t>(componentSize(v.sparseIndexType));
    for (uint32_t k = 0; k < v.sparseCount; ++k)
        fn(loadIndex(v.sparseIndices + k * indexSize, v.sparseIndexType), v.sparseValues + size_t(k) * v.elementSize);
}

template <typename T>
void decodeFloats(const AccessorView& v, int components, std::vector<float>& out) {
    const int n = std::min(components, v.components);
    forEachElement(v, [&](uint32_t i, const uint8_t* p) {
        float* dst = out.data() + size_t(i) * components;
        for (int c = 0; c < n; ++c) dst[c] = toFloat<T>(p + c * sizeof(T), v.normalized);
    });
}

}  // namespace

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT (5124) and DOUBLE are not glTF 2.0 accessor types
    }
}

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

const char* accessorTypeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "invalid";
    }
}

const char* componentTypeName(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "invalid";
    }
}

std::optional<std::string> bufferViewBytes(const tinygltf::Model& model, int view, std::span<const uint8_t>& out) {
    if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size())
        return "unresolved reference to bufferView " + to_string(view);
    const auto& bv = model.bufferViews[static_cast<size_t>(view)];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
        return "bufferView " + to_string(view) + ": unresolved reference to buffer " + to_string(bv.buffer);
    const auto& data = model.buffers[static_cast<size_t>(bv.buffer)].data;
    const auto end = add(bv.byteOffset, bv.byteLength);
    if (!end || *end > data.size())
        return "bufferView " + to_string(view) + " (byteOffset " + to_string(bv.byteOffset) + ", byteLength " +
               to_string(bv.byteLength) + ") does not fit buffer " + to_string(bv.buffer) + " (byteLength " +
               to_string(data.size()) + ")";
    out = std::span<const uint8_t>(data.data() + bv.byteOffset, bv.byteLength);
    return std::nullopt;
}

std::optional<std::string> makeAccessorView(const tinygltf::Model& model, int index, AccessorView& out) {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
        return "unresolved reference to accessor " + to_string(index);
    const auto& a = model.accessors[static_cast<size_t>(index)];
    const std::string name = "accessor " + to_string(index);
    out = AccessorView{};
    const int csize = componentSize(a.componentType);
    if (csize == 0) return name + ": invalid componentType " + to_string(a.componentType);
    if (componentCount(a.type) == 0) return name + ": invalid type";
    if (a.count < 1) return name + ": count must be at least 1";
    if (a.count > std::numeric_limits<uint32_t>::max()) return name + ": count " + to_string(a.count) + " is too large";
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        return name + ": normalized is only allowed for byte and short components";
    out.count = static_cast<uint32_t>(a.count);
    out.componentType = a.componentType;
    out.components = componentCount(a.type);
    out.normalized = a.normalized;
    out.isMatrix = a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4;
    out.elementSize = elementBytes(a.type, a.componentType);

    if (a.bufferView >= 0) {
        std::span<const uint8_t> bytes;
        if (auto err = bufferViewBytes(model, a.bufferView, bytes)) return name + ": " + *err;
        const auto& bv = model.bufferViews[static_cast<size_t>(a.bufferView)];
        if (a.byteOffset % static_cast<size_t>(csize) != 0)
            return name + ": byteOffset " + to_string(a.byteOffset) + " is not a multiple of the component size " +
                   to_string(csize);
        const size_t stride = bv.byteStride ? bv.byteStride : out.elementSize;
        if (stride < out.elementSize)
            return name + ": bufferView " + to_string(a.bufferView) + " byteStride " + to_string(stride) +
                   " is smaller than the element size " + to_string(out.elementSize);
        // Last element ends at byteOffset + stride * (count - 1) + elementSize.
        const auto last = mul(stride, out.count - 1);
        const auto end = last ? add(*last, out.elementSize) : std::nullopt;
        const auto total = end ? add(a.byteOffset, *end) : std::nullopt;
        if (!total || *total > bytes.size())
            return name + " (byteOffset " + to_string(a.byteOffset) + ", count " + to_string(a.count) +
                   ", stride " + to_string(stride) + ") does not fit bufferView " + to_string(a.bufferView) +
                   " (byteLength " + to_string(bytes.size()) + ")";
        out.data = bytes.data() + a.byteOffset;
        out.stride = stride;
    } else if (out.count > kMaxZeroFilledElements) {
        return name + ": count " + to_string(a.count) + " is too large for an accessor without bufferView";
    } else {
        out.stride = out.elementSize;
    }

    if (!a.sparse.isSparse) return std::nullopt;
    const auto& s = a.sparse;
    if (s.count < 1 || static_cast<uint64_t>(s.count) > out.count)
        return name + ": sparse count " + to_string(s.count) + " is out of range (the accessor has " +
               to_string(a.count) + " elements)";
    if (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return name + ": invalid sparse indices componentType " + to_string(s.indices.componentType);
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) return name + ": negative sparse byteOffset";
    out.sparseCount = static_cast<uint32_t>(s.count);
    out.sparseIndexType = s.indices.componentType;
    if (auto err = packedRange(model, s.indices.bufferView, static_cast<uint64_t>(s.indices.byteOffset), out.sparseCount,
                               static_cast<uint64_t>(componentSize(s.indices.componentType)), name + " sparse indices",
                               out.sparseIndices))
        return err;
    if (auto err = packedRange(model, s.values.bufferView, static_cast<uint64_t>(s.values.byteOffset), out.sparseCount,
                               out.elementSize, name + " sparse values", out.sparseValues))
        return err;
    // Indices must be strictly increasing and inside the accessor: a reader writes element
    // `index`, so this check is what keeps the substitution in bounds.
    const size_t isize = static_cast<size_t>(componentSize(out.sparseIndexType));
    int64_t previous = -1;
    for (uint32_t k = 0; k < out.sparseCount; ++k) {
        const uint32_t idx = loadIndex(out.sparseIndices + k * isize, out.sparseIndexType);
        if (idx >= out.count)
            return name + ": sparse index " + to_string(idx) + " is out of range (count " + to_string(a.count) + ")";
        if (static_cast<int64_t>(idx) <= previous) return name + ": sparse indices are not strictly increasing";
        previous = idx;
    }
    return std::nullopt;
}

void readFloats(const AccessorView& v, int components, std::vector<float>& out) {
    assert(!v.isMatrix);
    out.assign(size_t(v.count) * size_t(components), 0.0f);
    // Fast path for the common case: tightly packed floats, no substitution.
    if (v.data && v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && v.sparseCount == 0 && components == v.components &&
        v.stride == v.elementSize) {
        std::memcpy(out.data(), v.data, out.size() * sizeof(float));
        return;
    }
    switch (v.componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: decodeFloats<int8_t>(v, components, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: decodeFloats<uint8_t>(v, components, out); break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: decodeFloats<int16_t>(v, components, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: decodeFloats<uint16_t>(v, components, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: decodeFloats<uint32_t>(v, components, out); break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: decodeFloats<float>(v, components, out); break;
    default: assert(false && "accessor view was not validated");
    }
}

void readIndices(const AccessorView& v, std::vector<uint32_t>& out) {
    out.assign(v.count, 0);
    forEachElement(v, [&](uint32_t i, const uint8_t* p) { out[i] = loadIndex(p, v.componentType); });
}

}  // namespace vfc
