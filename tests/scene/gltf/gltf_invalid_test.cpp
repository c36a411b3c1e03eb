// Every file of ../shared/gltf-invalid (Khronos glTF-Validator cases, expected errors in its
// manifest.csv) is either refused with a one-line reason or loaded with a warning, as decided
// per row below. Under the sanitizer build this also proves no out-of-bounds read on any.

#include "generated_corpus.h"
#include "gltf_test_support.h"

#include "scene/loader/scene_loader.h"

#include <fstream>

namespace vfc {
namespace {

using test::Outcome;
constexpr Outcome F = Outcome::Fatal;
constexpr Outcome R = Outcome::Recoverable;

struct InvalidCase {
    const char* file;   // under gltf-invalid/
    Outcome outcome;
    const char* reason; // substring of the error line (fatal) or of one warning (recoverable)
};

// Decided from manifest.csv: structural damage, unresolved references, out-of-bounds data, loops
// and unsupported versions/extensions are fatal (nothing trustworthy to draw); problems that leave
// the geometry intact (a missing or corrupt image, wrong min/max, a bad camera, a non-TRS matrix,
// a non-root scene node, an unaligned GLB chunk) load with a warning. Where tinygltf refuses a
// file before our checks run (JSON under 4 bytes, an indices accessor without bufferView, a
// .gltf buffer without URI), its reason is the one expected; the checks those files aim at are
// exercised by hand-made files in gltf_handmade_test.cpp.
const InvalidCase kCases[] = {
    {"json/invalid_syntax.gltf", F, "JSON string too short"},
    {"json/empty_file.gltf", F, "empty file"},
    {"json/bom.gltf", F, "byte order mark"},
    {"json/invalid_object.gltf", F, "JSON string too short"},
    {"asset/1_0_version.gltf", F, "glTF version 1.0 is not supported"},
    {"asset/invalid_version.gltf", F, "is not of the form MAJOR.MINOR"},
    {"glb/empty_file.glb", F, "unexpected end of GLB header"},
    {"glb/invalid_magic.glb", F, "invalid GLB magic"},
    {"glb/invalid_version.glb", F, "unsupported GLB version 0"},
    {"glb/length_mismatch.glb", F, "declared GLB length 49 does not match the file size 48"},
    {"glb/chunk_too_big.glb", F, "does not fit the declared GLB length"},
    {"glb/truncated_chunk_header.glb", F, "unexpected end of GLB chunk header"},
    {"glb/truncated_chunk_data.glb", F, "unexpected end of GLB JSON chunk data"},
    {"glb/only_bin_chunk.glb", F, "first GLB chunk must be JSON"},
    {"glb/unaligned_chunk.glb", R, "is not a multiple of 4"},
    {"glb/invalid_json_chunk.glb", F, "parse error"},
    {"buffer/not_found.gltf", F, "cannot open 'not_found.bin' (No such file or directory)"},
    {"buffer/invalid_uri_scheme.gltf", F, "URI ':' is not a relative file reference"},
    {"buffer/invalid_uri_data.gltf", F, "is not a relative file reference"},
    {"buffer/invalid_uri_data_bytelength.gltf", F, "uri"},
    {"buffer/wrong_bytelength.glb", F, "byteLength"},
    {"buffer/no_bin_chunk.glb", F, "BIN chunk"},
    {"buffer/non_relative_uri.gltf", F, "URI 'http://example.com/buffer.bin' is not a relative file reference"},
    {"buffer_view/invalid_length.gltf", F, "bufferView 0 (byteOffset 0, byteLength 5) does not fit buffer 0"},
    {"buffer_view/unresolved_buffer.gltf", F, "unresolved reference to buffer 1"},
    {"buffer_view/invalid_stride_too_big.gltf", F, "byteStride (4) is greater than byteLength (1)"},
    {"accessor/unresolved_bufferviews.gltf", F, "unresolved reference to bufferView 0"},
    {"accessor/alignment.gltf", F, "empty or missing URI"},
    {"accessor/invalid_sparse_count_and_stride.gltf", F, "empty or missing URI"},
    {"accessor_data/invalid_elements_float.gltf", R, "accessor 0: element 0 is not finite"},
    {"accessor_data/out_of_range_elements_float.gltf", R, "declared min/max do not match the data"},
    {"mesh/unresolved_positions.gltf", F, "unresolved reference to accessor 0"},
    {"mesh/unresolved_indices.gltf", F, "indices accessor"},
    {"mesh/position_accessor_no_bounds.gltf", R, "POSITION accessor has no min/max"},
    {"mesh/accessor_unequal_count.gltf", F, "unequal counts"},
    {"mesh/indices_invalid_format.gltf", F, "accessor[1] invalid bufferView"},
    {"mesh_data/index_buffer_oob.gltf", F, "index 5 has value 5, greater than the last vertex 3"},
    {"mesh_data/index_buffer_primitive_restart.gltf", F, "index 2 is the primitive restart value 255"},
    {"node/node_loop.gltf", F, "node loop"},
    {"node/node_loop_scene.gltf", F, "node loop"},
    {"node/node_parent_override.gltf", F, "node 2 has several parents (nodes 0 and 1)"},
    {"node/unresolved_child_node.gltf", F, "unresolved reference to child node 1"},
    {"node/unresolved_mesh.gltf", F, "unresolved reference to mesh 0"},
    {"node/infinite_transform.gltf", F, "number overflow"},
    {"node/matrix_indecomposable.gltf", R, "matrix is not decomposable to TRS"},
    {"scene/non_root_node.gltf", R, "which is not a root node"},
    {"scene/unresolved_default_scene.gltf", F, "unresolved reference to default scene 0"},
    {"camera/perspective_z.gltf", R, "zfar must be greater than znear"},
    {"image/not_found.gltf", R, "cannot open 'not_found.png' (No such file or directory)"},
    {"image/invalid_image_data.gltf", R, "is not a decodable image"},
    {"root/undefined_used_extensions.gltf", F, "requires extension KHR_extension, which vfcview does not support"},
};

class InvalidFile : public testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidFile, BehavesAsDecided) {
    const InvalidCase& c = GetParam();
    VFC_REQUIRE_SHARED(std::string("gltf-invalid/") + c.file);
    test::expectLoadOutcome((test::sharedDir() / "gltf-invalid" / c.file).string(), c.outcome, c.reason);
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidFile, testing::ValuesIn(kCases), [](const auto& info) {
    std::string name = info.param.file;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
});

// The table covers the manifest exactly: a new corpus file must get a decision here.
TEST(InvalidCorpus, TableMatchesManifest) {
    VFC_REQUIRE_SHARED("gltf-invalid/manifest.csv");
    std::ifstream in(test::sharedDir() / "gltf-invalid/manifest.csv");
    std::vector<std::string> files;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        const auto comma = line.find(',');
        const std::string first = line.substr(0, comma);
        // Multi-line quoted messages continue on lines that are not "dir/file.ext,bytes,...".
        if (comma == std::string::npos || first.find('/') == std::string::npos || first.find(' ') != std::string::npos ||
            !(first.ends_with(".gltf") || first.ends_with(".glb")))
            continue;
        files.push_back(first);
    }
    std::vector<std::string> table;
    for (const auto& c : kCases) table.push_back(c.file);
    std::sort(files.begin(), files.end());
    std::sort(table.begin(), table.end());
    EXPECT_EQ(files, table);
    EXPECT_EQ(table.size(), 51u);
}

// The generated corpus stands for this one where ../shared is absent: each file here has a
// generated counterpart with the same outcome.
TEST(InvalidCorpus, EveryFileHasAGeneratedCounterpart) {
    const auto generated = test::generatedCorpus();
    for (const InvalidCase& c : kCases) {
        const auto it = std::find_if(generated.begin(), generated.end(), [&](const auto& g) { return g.name == c.file; });
        ASSERT_NE(it, generated.end()) << c.file << " has no generated counterpart (generated_corpus.cpp)";
        EXPECT_EQ(it->outcome, c.outcome) << c.file;
    }
}

}  // namespace
}  // namespace vfc
