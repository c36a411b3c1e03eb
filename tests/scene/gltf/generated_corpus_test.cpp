// The generated corpus (generated_corpus.h): every damaged file is refused with one line naming
// it, or loaded with the expected warning and a consistent scene, exactly as the glTF-Validator
// corpus file it stands for; under the sanitizer build, with no out-of-bounds read. These need
// nothing beside the repository.

#include "generated_corpus.h"
#include "gltf_test_support.h"
#include "handmade_model.h"

#include "scene/gltf/gltf_importer.h"
#include "scene/gltf/material_import.h"

#include <set>
#include <tuple>

namespace vfc {
namespace {

using test::GeneratedCase;

class GeneratedFile : public testing::TestWithParam<GeneratedCase> {};

TEST_P(GeneratedFile, BehavesAsTheCorpusFileItStandsFor) {
    const GeneratedCase& c = GetParam();
    test::TempDir dir;
    for (const auto& [name, bytes] : c.companions) dir.write(name, bytes);
    const auto file = dir.write(std::filesystem::path(c.name).filename().string(), c.bytes);
    test::expectLoadOutcome(file.string(), c.outcome, c.reason);
}

INSTANTIATE_TEST_SUITE_P(Corpus, GeneratedFile, testing::ValuesIn(test::generatedCorpus()), [](const auto& info) {
    std::string name = info.param.name;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
});

TEST(GeneratedCorpus, NamesAreUniqueAndEveryClassIsThere) {
    std::set<std::string> names, folders;
    for (const auto& c : test::generatedCorpus()) {
        EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
        folders.insert(c.name.substr(0, c.name.find('/')));
    }
    // The error classes of the glTF-Validator corpus (its folders).
    const std::set<std::string> classes = {"json",     "asset",     "glb",  "buffer", "buffer_view", "accessor",
                                           "accessor_data", "mesh", "mesh_data", "node", "scene", "camera",
                                           "image",    "root"};
    EXPECT_EQ(folders, classes);
}

// A GLB chunk that does not end on a 4-byte boundary is reported once, in our words (tinygltf
// remarks on it too).
TEST(GeneratedCorpus, AnUnalignedChunkIsReportedOnce) {
    for (const auto& c : test::generatedCorpus()) {
        if (c.name != "glb/unaligned_chunk.glb") continue;
        test::TempDir dir;
        const auto file = dir.write("unaligned_chunk.glb", c.bytes);
        Scene scene;
        std::vector<std::string> warnings;
        ASSERT_FALSE(importGltf(file, scene, warnings));
        int about = 0;
        for (const auto& w : warnings)
            about += w.find("multiple of 4") != std::string::npos || w.find("4-byte") != std::string::npos;
        EXPECT_EQ(about, 1) << testing::PrintToString(warnings);
        return;
    }
    FAIL() << "the generated corpus has no glb/unaligned_chunk.glb";
}

// The textured model with a real image: the texture is decoded and its material uses it.
TEST(GeneratedCorpus, AnImageThatIsThereIsDecoded) {
    test::TempDir dir;
    dir.write("tiny.png", test::tinyPng());
    const auto file = dir.write("textured.gltf", test::texturedModelJson("tiny.png"));
    Scene scene;
    std::vector<std::string> warnings;
    ASSERT_FALSE(importGltf(file, scene, warnings));
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].width, 2u);
    EXPECT_EQ(scene.textures[0].height, 2u);
    ASSERT_GE(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].texture, 0);
    test::expectConsistentScene(scene);
}

// A PNG signature and header chunk declaring `width` x `height`, and no image data: enough for the
// importer to read the size (stb does not check the CRC), never enough to decode.
std::string pngHeader(uint32_t width, uint32_t height) {
    std::string png = "\x89PNG\r\n\x1a\n";
    auto be32 = [&](uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) png += static_cast<char>((v >> shift) & 0xFF);
    };
    be32(13);
    png += "IHDR";
    be32(width);
    be32(height);
    png += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA
    be32(0);                                        // CRC
    return png;
}

// A texture declaring 60000x60000 (stb itself refuses past 2^30 bytes), 20000 pixels across or
// 9000x9000 loads untextured with a warning, without the allocation its size would need.
TEST(GeneratedCorpus, HugeImagesAreRefusedFromTheirHeader) {
    const std::tuple<uint32_t, uint32_t, std::string> cases[] = {
        {60000, 60000, "is not a decodable image"},
        {20000, 100, "has unsupported dimensions 20000x100"},
        {9000, 9000, "(9000x9000) has more than 64 Mpixel"},
    };
    for (const auto& [width, height, reason] : cases) {
        SCOPED_TRACE(reason);
        test::TempDir dir;
        dir.write("huge.png", pngHeader(width, height));
        const auto file = dir.write("textured.gltf", test::texturedModelJson("huge.png"));
        test::expectLoadOutcome(file.string(), test::Outcome::Recoverable, reason);
    }
}

TEST(ImageRefusal, CapsTheSideThePixelsAndAllImagesTogether) {
    EXPECT_FALSE(imageRefusal(2, 2, 0));
    EXPECT_FALSE(imageRefusal(8192, 8192, 0)) << "2^26 pixels is the limit, not over it";
    EXPECT_TRUE(imageRefusal(8192, 8193, 0));
    EXPECT_TRUE(imageRefusal(16385, 1, 0));
    EXPECT_TRUE(imageRefusal(0, 4, 0));
    EXPECT_TRUE(imageRefusal(4, -1, 0));
    // 1 GiB for all images of a file: three of 256 MiB and one more fit, a fifth does not.
    const uint64_t quarter = uint64_t(256) << 20;
    EXPECT_FALSE(imageRefusal(8192, 8192, 3 * quarter));
    const auto past = imageRefusal(8192, 8192, 4 * quarter);
    ASSERT_TRUE(past);
    EXPECT_NE(past->find("past 1024 MiB"), std::string::npos) << *past;
}

}  // namespace
}  // namespace vfc
