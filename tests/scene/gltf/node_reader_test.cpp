// The importer's own reader of the "nodes" array (scene/gltf/node_reader.h): it must read what
// tinygltf reads (compared node by node with tinygltf's parse of the same text), leave a text
// that tinygltf parses to the same everything-else, and refuse what the JSON parser behind
// tinygltf refuses, with the node and the reason.

#include "scene/gltf/node_reader.h"
#include "scene/gltf/gltf_importer.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <string>
#include <vector>

namespace vfc {
namespace {

NodeReadResult read(std::string& text, GltfNodes& nodes) { return readNodes({text.data(), text.size()}, nodes); }

std::string withNodes(const std::string& nodes, const std::string& before = "", const std::string& after = "") {
    return R"({"asset":{"version":"2.0"},)" + before + R"("nodes":)" + nodes + after + "}";
}

tinygltf::Model tinygltfParse(const std::string& text) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadASCIIFromString(&model, &err, &warn, text.data(), static_cast<unsigned>(text.size()), ""))
        << err;
    return model;
}

testing::AssertionResult contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::vector<double> values(std::span<const double> s) { return {s.begin(), s.end()}; }

// The same nodes as tinygltf reads from the untouched text, and a blanked text that tinygltf
// parses to no nodes and the same scenes.
void expectSameAsTinygltf(const std::string& original) {
    SCOPED_TRACE(original);
    const tinygltf::Model expected = tinygltfParse(original);
    std::string text = original;
    GltfNodes nodes;
    const NodeReadResult r = read(text, nodes);
    ASSERT_TRUE(r.scanned);
    ASSERT_FALSE(r.error) << *r.error;
    ASSERT_EQ(nodes.size(), expected.nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) {
        SCOPED_TRACE("node " + std::to_string(i));
        const tinygltf::Node& e = expected.nodes[i];
        EXPECT_EQ(nodes.nodes[i].mesh, e.mesh);
        EXPECT_EQ(nodes.nodes[i].camera, e.camera);
        const auto children = nodes.childrenOf(i);
        EXPECT_EQ(std::vector<int>(children.begin(), children.end()), e.children);
        const GltfNodeTransform t = nodes.transformOf(i);
        EXPECT_EQ(values(t.matrix), e.matrix);
        EXPECT_EQ(values(t.translation), e.translation);
        EXPECT_EQ(values(t.rotation), e.rotation);
        EXPECT_EQ(values(t.scale), e.scale);
    }
    EXPECT_EQ(text.size(), original.size());
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), std::count(original.begin(), original.end(), '\n'));
    const tinygltf::Model rest = tinygltfParse(text);
    EXPECT_TRUE(rest.nodes.empty());
    ASSERT_EQ(rest.scenes.size(), expected.scenes.size());
    for (size_t s = 0; s < rest.scenes.size(); ++s) EXPECT_EQ(rest.scenes[s].nodes, expected.scenes[s].nodes);
}

TEST(NodeReader, ReadsWhatTinygltfReads) {
    expectSameAsTinygltf(withNodes("[]"));
    expectSameAsTinygltf(withNodes(R"([{}])"));
    expectSameAsTinygltf(withNodes(
        R"([{"name":"a","mesh":0,"children":[1,2],"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,-2.5,3e2,1]},
            {"translation":[1.5,-0,2E-3],"rotation":[0,0.7071067811865476,0,0.7071067811865476],"scale":[2,2,2],"camera":0},
            {"scale":[1,1,1],"translation":[0,0,0],"mesh":-1,"skin":3,"weights":[0.5],
             "extras":{"deep":[[[{"x":[null,true,false,"s\"t\\r\u00e9\ud83d\ude00"]}]]]},"extensions":{}}])",
        R"("scenes":[{"nodes":[0]}],"scene":0,)", R"(,"cameras":[{"type":"perspective","perspective":{"yfov":1,"znear":0.1}}])"));
    // Whitespace anywhere, nodes before and after other members, a member name written with escapes.
    expectSameAsTinygltf(" \n\t{ \"\\u006eodes\" : [ { \"mesh\" : 0 } ,\r\n {} ] , \"asset\":{\"version\":\"2.0\"},"
                         "\"scenes\":[{\"nodes\":[0,1]}]}\n");
}

TEST(NodeReader, BlanksTheArrayAndKeepsLineBreaks) {
    std::string text = withNodes("[{\"mesh\":0},\n{\"mesh\":1}\n]", "", ",\"x\":1");
    GltfNodes nodes;
    ASSERT_TRUE(read(text, nodes).scanned);
    EXPECT_EQ(nodes.size(), 2u);
    // `[{"mesh":0},` and `{"mesh":1}` are 12 and 10 characters, then the closing bracket.
    EXPECT_EQ(text, withNodes("[]" + std::string(10, ' ') + "\n" + std::string(10, ' ') + "\n ", "", ",\"x\":1"));
}

TEST(NodeReader, ARefusedNodeStillBlanksAWellFormedArray) {
    // So that tinygltf parses only the rest before the importer reports the node (millions of
    // nodes would otherwise cost what the reader saves).
    std::string text = withNodes(R"([{"mesh":"x"},{"extras":[1,{"a":2}]}])");
    GltfNodes nodes;
    const NodeReadResult r = read(text, nodes);
    EXPECT_TRUE(r.scanned);
    EXPECT_EQ(r.error.value_or(""), "invalid glTF: node 0: mesh is not an integer");
    EXPECT_EQ(nodes.size(), 0u);
    EXPECT_NE(text.find(R"("nodes":[]  )"), std::string::npos) << text;
    // A syntax error after the refused node: nothing to blank by, the text stays, and the node's
    // reason is the one given.
    const std::string broken = withNodes(R"([{"mesh":"x"},{]])");
    std::string copy = broken;
    EXPECT_EQ(read(copy, nodes).error.value_or(""), "invalid glTF: node 0: mesh is not an integer");
    EXPECT_EQ(copy, broken);
}

TEST(NodeReader, DeepExtrasDoNotOverflowTheStack) {
    const size_t depth = 200000;
    std::string text = withNodes("[{\"extras\":" + std::string(depth, '[') + std::string(depth, ']') + ",\"mesh\":4}]");
    GltfNodes nodes;
    const NodeReadResult r = read(text, nodes);
    ASSERT_FALSE(r.error) << *r.error;
    ASSERT_EQ(nodes.size(), 1u);
    EXPECT_EQ(nodes.nodes[0].mesh, 4);
}

// The reason a nodes array is refused (empty when it is read).
std::string refusal(const std::string& nodesJson) {
    std::string text = withNodes(nodesJson);
    GltfNodes nodes;
    const NodeReadResult r = read(text, nodes);
    EXPECT_TRUE(r.scanned) << nodesJson;
    if (r.error) {
        EXPECT_EQ(nodes.size(), 0u) << "a refused array leaves no nodes";
    }
    return r.error.value_or("");
}

TEST(NodeReader, RefusesBadNodesWithTheNodeAndTheReason) {
    EXPECT_TRUE(contains(refusal(R"([{},{"translation":[1e999,0,0]}])"), "node 1: translation: number overflow (1e999)"));
    EXPECT_EQ(refusal(R"([{"translation":[1e-999,0,0]}])"), "") << "underflow reads as 0, as JSON parsers do";
    EXPECT_TRUE(contains(refusal(R"([{"matrix":[1,0,0]}])"), "node 0: matrix has 3 values, expected 16"));
    EXPECT_TRUE(contains(refusal(R"([{"rotation":[0,0,0,1,0]}])"), "node 0: rotation has 5 values, expected 4"));
    EXPECT_TRUE(contains(refusal(R"([{"scale":[]}])"), "node 0: scale has 0 values, expected 3"));
    EXPECT_TRUE(contains(refusal(R"([{"scale":[1,"2",3]}])"), "node 0: scale is not an array of numbers"));
    EXPECT_TRUE(contains(refusal(R"([{"translation":{}}])"), "node 0: translation is not an array of numbers"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":1.5}])"), "node 0: mesh is not an integer (1.5)"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":"0"}])"), "node 0: mesh is not an integer"));
    EXPECT_TRUE(contains(refusal(R"([{"camera":4294967296}])"), "node 0: camera 4294967296 is out of range"));
    EXPECT_TRUE(contains(refusal(R"([{"children":[1,2.0]}])"), "node 0: child is not an integer (2.0)"));
    EXPECT_TRUE(contains(refusal(R"([{"children":3}])"), "node 0: children is not an array"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":0,"mesh":1}])"), "node 0 has \"mesh\" twice"));
    EXPECT_TRUE(contains(refusal(R"([{},7])"), "node 1 is not an object"));
    EXPECT_TRUE(contains(refusal(R"({"0":{}})"), "\"nodes\" is not an array"));
}

TEST(NodeReader, RefusesWhatJsonRefusesWithItsPlace) {
    EXPECT_TRUE(contains(refusal("[{\"mesh\":0}\n,{\"mesh\" 1}]"), "nodes: expected ':' at line 2, column"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":0},])"), "node 1 is not an object"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":0}{}])"), "expected ',' or ']' after a node"));
    EXPECT_TRUE(contains(refusal(R"([{"mesh":01}])"), "expected ',' or '}' in a node"));
    EXPECT_TRUE(contains(refusal(R"([{"extras":[1,]}])"), "expected a value"));
    EXPECT_TRUE(contains(refusal(R"([{"extras":{"a":1,}}])"), "expected a member name"));
    EXPECT_TRUE(contains(refusal(R"([{"extras":tru}])"), "expected a value"));
    EXPECT_TRUE(contains(refusal(R"([{"extras":-}])"), "expected a number"));
    EXPECT_TRUE(contains(refusal(R"([{"extras":1.}])"), "expected digits after the decimal point"));
    EXPECT_TRUE(contains(refusal(R"([{"name":"a\qb"}])"), "invalid escape"));
    EXPECT_TRUE(contains(refusal(R"([{"name":"\ud800"}])"), "high surrogate"));
    EXPECT_TRUE(contains(refusal(R"([{"name":"\udc00"}])"), "low surrogate"));
    EXPECT_TRUE(contains(refusal(R"([{"name":"\u12"}])"), "four hex digits"));
    EXPECT_TRUE(contains(refusal("[{\"name\":\"a\tb\"}]"), "control character"));
    for (const char* bad : {"\xff", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xc3"})
        EXPECT_TRUE(contains(refusal(std::string("[{\"name\":\"") + bad + "\"}]"), "ill-formed UTF-8")) << bad;
    EXPECT_EQ(refusal("[{\"name\":\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\"}]"), "");
}

TEST(NodeReader, TruncatedArraysAreRefusedWithoutReadingPastTheEnd) {
    const std::string whole = R"({"nodes":[{"name":"ab\u00e9","mesh":12,"translation":[1.5e3,2,3],"extras":[{"k":true}]}]})";
    for (size_t n = std::string(R"({"nodes":)").size() + 1; n < whole.size() - 2; ++n) {
        // Exactly n bytes in their own allocation (a string's would hold its NUL as well): ASan
        // sees a read past them.
        std::vector<char> text(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n));
        GltfNodes nodes;
        const NodeReadResult r = readNodes({text.data(), text.size()}, nodes);
        EXPECT_TRUE(r.error.has_value()) << std::string(text.begin(), text.end());
        EXPECT_EQ(nodes.size(), 0u);
    }
}

TEST(NodeReader, ReadsNumbersAsTinygltfsParserDoes) {
    std::string text = withNodes(R"([{"translation":[-0,-0.0,1e-400],"rotation":[-1e-400,0,0,1],"scale":[1E+2,2e-2,4.9e-324]}])");
    GltfNodes nodes;
    ASSERT_FALSE(read(text, nodes).error);
    const GltfNodeTransform t = nodes.transformOf(0);
    EXPECT_FALSE(std::signbit(t.translation[0])) << "the integer -0 is 0";
    EXPECT_TRUE(std::signbit(t.translation[1])) << "the float -0.0 keeps its sign";
    EXPECT_EQ(t.translation[2], 0.0) << "underflow is 0";
    EXPECT_TRUE(std::signbit(t.rotation[0]));
    EXPECT_EQ(values(t.scale), (std::vector<double>{100.0, 0.02, 4.9e-324}));
    // An overflow is refused wherever it is, also in members culling skips (the JSON parser
    // behind tinygltf refuses the whole file).
    EXPECT_TRUE(contains(refusal(R"([{"extras":{"a":[1e999]}}])"), "nodes: number overflow at line 1"));
    EXPECT_TRUE(contains(refusal(R"([{"weights":[-1e400]}])"), "number overflow"));
    EXPECT_TRUE(contains(refusal("[{\"extras\":" + std::string(400, '9') + "}]"), "number overflow"));
    EXPECT_TRUE(contains(refusal("[{\"matrix\":[" + std::string(5000, '9') + "]}]"),
                         "node 0: matrix: number overflow (" + std::string(40, '9') + "...)"))
        << "the message quotes the start of a long number only";
}

TEST(NodeReader, AcceptsWhatTinygltfsParserAcceptsAroundTheObject) {
    // A byte order mark before it (a GLB's JSON chunk may have one), NUL padding after it.
    for (const std::string& text : {"\xEF\xBB\xBF" + withNodes("[{\"mesh\":3}]"), withNodes("[{\"mesh\":3}]") + "  " + std::string(3, '\0'),
                                    withNodes("[{\"mesh\":3}]") + std::string(1, '\0') + "anything"}) {
        std::string copy = text;
        GltfNodes nodes;
        const NodeReadResult r = read(copy, nodes);
        EXPECT_TRUE(r.scanned);
        ASSERT_EQ(nodes.size(), 1u);
        EXPECT_EQ(nodes.nodes[0].mesh, 3);
    }
}

TEST(NodeReader, LeavesATextThatIsNotOneObjectAsItWas) {
    for (std::string text : {std::string("[1]"), std::string(""), std::string("{\"a\":1} x"), std::string("{\"a\" 1}"),
                             std::string("{\"a\":[1,}")}) {
        const std::string before = text;
        GltfNodes nodes;
        const NodeReadResult r = read(text, nodes);
        EXPECT_FALSE(r.scanned) << before;
        EXPECT_FALSE(r.error) << before;
        EXPECT_EQ(text, before);
    }
    std::string twice = withNodes("[]", R"("nodes":[{}],)");
    GltfNodes nodes;
    EXPECT_EQ(read(twice, nodes).error.value_or(""), "invalid glTF: the top-level object has \"nodes\" twice");
}

}  // namespace
}  // namespace vfc

namespace vfc {
namespace {

// The reader inside the importer: the reasons it gave before the nodes were its own still come
// first, and what tinygltf loaded around the JSON still loads.
std::optional<std::string> import(const std::string& bytes, const char* name, GltfImportStats* stats = nullptr) {
    Scene scene;
    std::vector<std::string> warnings;
    return importGltfBytes(name, std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), scene,
                           warnings, stats);
}

std::string glb(std::string json, char pad) {
    while (json.size() % 4) json += pad;
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(static_cast<uint32_t>(20 + json.size())) + u32(static_cast<uint32_t>(json.size())) +
           "JSON" + json;
}

TEST(NodeReaderInImporter, VersionAndExtensionsAreStillJudgedFirst) {
    EXPECT_TRUE(contains(import(R"({"asset":{"version":"1.0"},"nodes":{"a":{}}})", "v1.gltf").value_or(""),
                         "glTF version 1.0 is not supported"));
    const std::string draco =
        R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],)"
        R"("extensionsRequired":["KHR_draco_mesh_compression"],"nodes":[{"matrix":[1]}]})";
    EXPECT_TRUE(contains(import(draco, "draco.gltf").value_or(""), "KHR_draco_mesh_compression"));
    EXPECT_TRUE(contains(import(R"({"asset":{"version":"2.0"},"nodes":[{"matrix":[1]}]})", "m.gltf").value_or(""),
                         "invalid glTF: node 0: matrix has 1 values, expected 16"));
}

TEST(NodeReaderInImporter, GlbJsonWithZeroPaddingOrAByteOrderMarkLoads) {
    const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{}]})";
    for (const std::string& bytes : {glb(json + " ", '\0'), glb(json, '\0'), glb("\xEF\xBB\xBF" + json, ' ')}) {
        GltfImportStats stats;
        const auto err = import(bytes, "padded.glb", &stats);
        EXPECT_FALSE(err) << *err;
        EXPECT_EQ(stats.nodes, 2u);
    }
}

}  // namespace
}  // namespace vfc
