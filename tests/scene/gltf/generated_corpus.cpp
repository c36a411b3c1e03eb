#include "generated_corpus.h"

#include "handmade_model.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace vfc::test {
namespace {

constexpr Outcome F = Outcome::Fatal;
constexpr Outcome R = Outcome::Recoverable;

std::string text(const std::vector<uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

// `json` with each `from` replaced by its `to` (each must occur).
std::string edited(std::string json, std::initializer_list<std::pair<std::string, std::string>> edits) {
    for (const auto& [from, to] : edits) {
        const auto at = json.find(from);
        if (at == std::string::npos) throw std::logic_error("generated corpus: no '" + from + "' in the model");
        json.replace(at, from.size(), to);
    }
    return json;
}
std::string embeddedEdited(std::initializer_list<std::pair<std::string, std::string>> edits) {
    return edited(embeddedModelJson(), edits);
}

// The model with a different buffer, embedded.
std::string withBuffer(const std::vector<uint8_t>& buffer) {
    return modelJson("data:application/octet-stream;base64," + base64(buffer));
}

void patch32(std::vector<uint8_t>& bytes, size_t at, uint32_t value) { std::memcpy(bytes.data() + at, &value, 4); }

}  // namespace

std::vector<GeneratedCase> generatedCorpus() {
    const std::string good = embeddedModelJson();
    const std::vector<uint8_t> glb = glbBytes();
    // GLB layout: header (magic, version, length) | JSON chunk (length, type, data) | BIN chunk.
    const uint32_t jsonChunk = static_cast<uint32_t>(glb[12] | glb[13] << 8 | glb[14] << 16 | glb[15] << 24);
    std::vector<GeneratedCase> c;
    auto add = [&](std::string name, Outcome o, std::string reason, std::string bytes,
                   std::vector<std::pair<std::string, std::string>> companions = {}) {
        c.push_back({std::move(name), o, std::move(reason), std::move(bytes), std::move(companions)});
    };

    add("json/invalid_syntax.gltf", F, "parse error", R"({"asset":{"version":"2.0"},,})");
    add("json/empty_file.gltf", F, "empty file", "");
    add("json/bom.gltf", F, "byte order mark", "\xEF\xBB\xBF" + good);
    add("json/invalid_object.gltf", F, "Root element is not a JSON object", "[1, 2, 3, 4]");
    add("asset/1_0_version.gltf", F, "glTF version 1.0 is not supported", edited(good, {{R"("version":"2.0")", R"("version":"1.0")"}}));
    add("asset/invalid_version.gltf", F, "is not of the form MAJOR.MINOR", edited(good, {{R"("version":"2.0")", R"("version":"2")"}}));

    add("glb/empty_file.glb", F, "unexpected end of GLB header", "");
    {
        auto b = glb;
        b[0] = 'x';
        add("glb/invalid_magic.glb", F, "invalid GLB magic", text(b));
        b = glb;
        patch32(b, 4, 0);
        add("glb/invalid_version.glb", F, "unsupported GLB version 0", text(b));
        b = glb;
        patch32(b, 8, static_cast<uint32_t>(b.size() + 4));
        add("glb/length_mismatch.glb", F, "does not match the file size", text(b));
        b = glb;
        patch32(b, 12, 1u << 20);
        add("glb/chunk_too_big.glb", F, "does not fit the declared GLB length", text(b));
        b.assign(glb.begin(), glb.begin() + 16);
        patch32(b, 8, 16);
        add("glb/truncated_chunk_header.glb", F, "unexpected end of GLB chunk header", text(b));
        b.assign(glb.begin(), glb.begin() + 20 + jsonChunk / 2);  // the header still declares it all
        add("glb/truncated_chunk_data.glb", F, "unexpected end of GLB JSON chunk data", text(b));
        b = glb;
        patch32(b, 16, 0x004E4942);  // "BIN" first
        add("glb/only_bin_chunk.glb", F, "first GLB chunk must be JSON", text(b));
        // The JSON chunk one byte short of its padding: the BIN chunk starts unaligned.
        std::string json = modelJson("");
        while (json.size() % 4 != 3) json += ' ';
        std::vector<uint8_t> u;
        const auto bin = bufferBytes();
        put<uint32_t>(u, {0x46546C67, 2, uint32_t(12 + 8 + json.size() + 8 + bin.size())});
        put<uint32_t>(u, {uint32_t(json.size()), 0x4E4F534A});
        u.insert(u.end(), json.begin(), json.end());
        put<uint32_t>(u, {uint32_t(bin.size()), 0x004E4942});
        u.insert(u.end(), bin.begin(), bin.end());
        add("glb/unaligned_chunk.glb", R, "is not a multiple of 4", text(u));
    }
    add("glb/invalid_json_chunk.glb", F, "parse error", text(glbOf(R"({"asset":{"version":"2.0"},,})", bufferBytes())));

    add("buffer/not_found.gltf", F, "cannot open 'not_found.bin' (No such file or directory)", modelJson("not_found.bin"));
    add("buffer/invalid_uri_scheme.gltf", F, "is not a relative file reference", modelJson(":"));
    add("buffer/invalid_uri_data.gltf", F, "is not a relative file reference", modelJson("data:application/octet-stream,AAAA"));
    add("buffer/invalid_uri_data_bytelength.gltf", F, "Failed to decode 'uri'",
        edited(good, {{R"("byteLength":120})", R"("byteLength":240})"}}));
    add("buffer/wrong_bytelength.glb", F, "byteLength",
        text(glbOf(edited(modelJson(""), {{R"("byteLength":120})", R"("byteLength":240})"}}), bufferBytes())));
    add("buffer/no_bin_chunk.glb", F, "BIN chunk", text(glbOf(modelJson(""), {})));
    {
        // Not in the validator's corpus: an external .bin shorter than the buffer's byteLength.
        const auto b = bufferBytes();
        add("buffer/short_external_bin.gltf", F, "requestedBytes 120, but got 100", modelJson("short.bin"),
            {{"short.bin", std::string(b.begin(), b.begin() + 100)}});
    }
    add("buffer/non_relative_uri.gltf", F, "URI 'http://example.com/buffer.bin' is not a relative file reference",
        modelJson("http://example.com/buffer.bin"));

    add("buffer_view/invalid_length.gltf", F, "bufferView 5 (byteOffset 96, byteLength 28) does not fit buffer 0",
        edited(good, {{R"("byteOffset":96,"byteLength":24)", R"("byteOffset":96,"byteLength":28)"}}));
    add("buffer_view/unresolved_buffer.gltf", F, "unresolved reference to buffer 1",
        edited(good, {{R"({"buffer":0,"byteOffset":96)", R"({"buffer":1,"byteOffset":96)"}}));
    add("buffer_view/invalid_stride_too_big.gltf", F, "byteStride (12) is greater than byteLength (6)",
        edited(good, {{R"("byteOffset":36,"byteLength":6})", R"("byteOffset":36,"byteLength":6,"byteStride":12})"}}));

    add("accessor/unresolved_bufferviews.gltf", F, "accessor[1] invalid bufferView",
        edited(good, {{R"({"bufferView":1,"componentType":5123)", R"({"bufferView":9,"componentType":5123)"}}));
    add("accessor/alignment.gltf", F, "accessor 0: byteOffset 2 is not a multiple of the component size 4",
        edited(good, {{R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})",
                       R"({"bufferView":0,"byteOffset":2,"componentType":5126,"count":3,"type":"VEC3"})"}}));
    add("accessor/invalid_sparse_count_and_stride.gltf", F, "accessor 2: sparse count 4 is out of range",
        edited(good, {{R"("sparse":{"count":1)", R"("sparse":{"count":4)"}}));
    {
        auto b = bufferBytes();
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(b.data() + 60, &nan, 4);  // the non-indexed primitive's first position
        add("accessor_data/invalid_elements_float.gltf", R, "accessor 3: element 0 is not finite", withBuffer(b));
    }
    add("accessor_data/out_of_range_elements_float.gltf", R, "declared min/max do not match the data",
        edited(good, {{R"("min":[0,0,1],"max":[1,1,1])", R"("min":[0,0,1],"max":[0.5,1,1])"}}));

    add("mesh/unresolved_positions.gltf", F, "unresolved reference to accessor 9",
        edited(good, {{R"({"attributes":{"POSITION":0},"indices":1})", R"({"attributes":{"POSITION":9},"indices":1})"}}));
    add("mesh/unresolved_indices.gltf", F, "primitive indices accessor out of bounds",
        edited(good, {{R"({"attributes":{"POSITION":0},"indices":1})", R"({"attributes":{"POSITION":0},"indices":9})"}}));
    add("mesh/position_accessor_no_bounds.gltf", R, "POSITION accessor has no min/max",
        edited(good, {{R"("count":3,"type":"VEC3","min":[0,0,1],"max":[1,1,1])", R"("count":3,"type":"VEC3")"}}));
    add("mesh/accessor_unequal_count.gltf", F, "unequal counts",
        edited(good, {{R"({"attributes":{"POSITION":0},"indices":1})", R"({"attributes":{"POSITION":0,"NORMAL":4},"indices":1})"}}));
    add("mesh/indices_invalid_format.gltf", F, "has the invalid format {SCALAR, UNSIGNED_SHORT}",
        edited(good, {{R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"})",
                       R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR","normalized":true})"}}));
    {
        auto b = bufferBytes();
        const uint16_t oob = 5, restart = 0xFFFF;
        std::memcpy(b.data() + 40, &oob, 2);  // the third index
        add("mesh_data/index_buffer_oob.gltf", F, "index 2 has value 5, greater than the last vertex 2", withBuffer(b));
        std::memcpy(b.data() + 40, &restart, 2);
        add("mesh_data/index_buffer_primitive_restart.gltf", F, "index 2 is the primitive restart value 65535",
            withBuffer(b));
    }

    add("node/node_loop.gltf", F, "node loop", edited(good, {{R"({"name":"plain","mesh":2})", R"({"name":"plain","mesh":2,"children":[0]})"}}));
    add("node/node_loop_scene.gltf", F, "node loop",
        edited(good, {{R"("nodes":[0]})", R"("nodes":[0,3]})"},
                      {R"({"name":"plain","mesh":2}])", R"({"name":"plain","mesh":2},{"children":[4]},{"children":[3]}])"}}));
    add("node/node_parent_override.gltf", F, "node 2 has several parents (nodes 0 and 1)",
        edited(good, {{R"("scale":[2,2,2],"mesh":1})", R"("scale":[2,2,2],"mesh":1,"children":[2]})"}}));
    add("node/unresolved_child_node.gltf", F, "unresolved reference to child node 9",
        edited(good, {{R"("children":[1,2])", R"("children":[1,9])"}}));
    add("node/unresolved_mesh.gltf", F, "node 2: unresolved reference to mesh 7", edited(good, {{R"("mesh":2})", R"("mesh":7})"}}));
    add("node/infinite_transform.gltf", F, "number overflow",
        edited(good, {{R"("translation":[0,2,0])", R"("translation":[0,2e400,0])"}}));
    add("node/matrix_indecomposable.gltf", R, "matrix is not decomposable to TRS",
        edited(good, {{R"("matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1])", R"("matrix":[1,1,1,1, 1,1,1,1, 1,1,1,1, 1,1,1,1])"}}));

    add("scene/non_root_node.gltf", R, "which is not a root node", edited(good, {{R"("nodes":[0]})", R"("nodes":[0,1]})"}}));
    add("scene/unresolved_default_scene.gltf", F, "unresolved reference to default scene 5",
        edited(good, {{R"("scene":0)", R"("scene":5)"}}));
    add("camera/perspective_z.gltf", R, "zfar must be greater than znear",
        edited(good, {{R"({"name":"plain","mesh":2})", R"({"name":"plain","mesh":2,"camera":0})"},
                      {R"("buffers":)", R"("cameras":[{"type":"perspective","perspective":{"yfov":1,"znear":10,"zfar":1}}],"buffers":)"}}));
    add("image/not_found.gltf", R, "cannot open 'not_found.png' (No such file or directory)", texturedModelJson("not_found.png"));
    add("image/invalid_image_data.gltf", R, "is not a decodable image", texturedModelJson("invalid_image_data.png"),
        {{"invalid_image_data.png", "\x89PNG\r\n\x1a\n this is no image"}});
    add("root/undefined_used_extensions.gltf", F, "requires extension KHR_extension, which vfcview does not support",
        edited(good, {{R"({"asset":)", R"({"extensionsUsed":["KHR_extension"],"extensionsRequired":["KHR_extension"],"asset":)"}}));
    return c;
}

}  // namespace vfc::test
