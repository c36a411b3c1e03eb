// The generated corpus (generated_corpus.h): every damaged file is refused with one line naming
// it, or loaded with the expected warning and a consistent scene, exactly as the glTF-Validator
// corpus file it stands for; under the sanitizer build, with no out-of-bounds read. These need
// nothing beside the repository.

#include "generated_corpus.h"
#include "gltf_test_support.h"
#include "handmade_model.h"

#include "scene/gltf/gltf_importer.h"

#include <set>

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

}  // namespace
}  // namespace vfc
