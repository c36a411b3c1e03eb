#include "handmade_model.h"

namespace vfc::test {

std::string base64(const std::vector<uint8_t>& data) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < data.size(); i += 3) {
        const uint32_t n = (uint32_t(data[i]) << 16) | (i + 1 < data.size() ? uint32_t(data[i + 1]) << 8 : 0) |
                           (i + 2 < data.size() ? data[i + 2] : 0);
        out += kAlphabet[(n >> 18) & 63];
        out += kAlphabet[(n >> 12) & 63];
        out += i + 1 < data.size() ? kAlphabet[(n >> 6) & 63] : '=';
        out += i + 2 < data.size() ? kAlphabet[n & 63] : '=';
    }
    return out;
}

std::vector<uint8_t> bufferBytes() {
    std::vector<uint8_t> b;
    put<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    put<uint16_t>(b, {0, 1, 2, 0});
    put<uint8_t>(b, {1, 0, 0, 0});
    put<float>(b, {5, 0, 0});
    put<float>(b, {0, 0, 1, 1, 0, 1, 0, 1, 1});
    put<float>(b, {0, 0, 0, 1, 1, 1});
    return b;
}

std::string modelJson(const std::string& bufferUri) {
    const std::string uri = bufferUri.empty() ? "" : R"("uri":")" + bufferUri + R"(",)";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"name":"matrix","matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1],"mesh":0,"children":[1,2]},
         {"name":"trs","translation":[0,2,0],"rotation":[0,0,0.70710678118654752,0.70710678118654752],"scale":[2,2,2],"mesh":1},
         {"name":"plain","mesh":2}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]},
          {"primitives":[{"attributes":{"POSITION":2},"indices":1}]},
          {"primitives":[{"attributes":{"POSITION":3}},{"attributes":{"POSITION":4},"mode":1}]}],
"buffers":[{)" + uri + R"("byteLength":120}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6},
               {"buffer":0,"byteOffset":44,"byteLength":1},{"buffer":0,"byteOffset":48,"byteLength":12},
               {"buffer":0,"byteOffset":60,"byteLength":36},{"buffer":0,"byteOffset":96,"byteLength":24}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
             {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
             {"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[5,1,0],
              "sparse":{"count":1,"indices":{"bufferView":2,"componentType":5121},"values":{"bufferView":3}}},
             {"bufferView":4,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,1],"max":[1,1,1]},
             {"bufferView":5,"componentType":5126,"count":2,"type":"VEC3","min":[0,0,0],"max":[1,1,1]}]})";
}

std::string embeddedModelJson() { return modelJson("data:application/octet-stream;base64," + base64(bufferBytes())); }

std::string texturedModelJson(const std::string& imageUri) {
    std::string json = embeddedModelJson();
    auto replace = [&](const std::string& from, const std::string& to) { json.replace(json.find(from), from.size(), to); };
    replace(R"({"attributes":{"POSITION":0},"indices":1})", R"({"attributes":{"POSITION":0},"indices":1,"material":0})");
    replace(R"("buffers":)", R"("images":[{"uri":")" + imageUri + R"("}],"textures":[{"source":0}],)"
                             R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],"buffers":)");
    return json;
}

std::vector<uint8_t> glbOf(std::string json, std::vector<uint8_t> bin) {
    while (json.size() % 4) json += ' ';
    while (bin.size() % 4) bin.push_back(0);
    std::vector<uint8_t> out;
    const size_t binChunk = bin.empty() ? 0 : 8 + bin.size();
    put<uint32_t>(out, {0x46546C67, 2, uint32_t(12 + 8 + json.size() + binChunk)});
    put<uint32_t>(out, {uint32_t(json.size()), 0x4E4F534A});
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
        put<uint32_t>(out, {uint32_t(bin.size()), 0x004E4942});
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

std::vector<uint8_t> glbBytes() { return glbOf(modelJson(""), bufferBytes()); }

std::string tinyPng() {
    static const char kPng[] =
        "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00"
        "\x02\x00\x00\x00\x02\x08\x06\x00\x00\x00\x72\xb6\x0d\x24\x00\x00\x00\x12\x49"
        "\x44\x41\x54\x78\x9c\x63\xf8\xcf\xc0\xf0\x1f\x0c\x81\x34\x18\x00\x00\x49\xc8"
        "\x09\xf7\xf9\xab\xb6\x0d\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
    return {kPng, sizeof kPng - 1};
}

}  // namespace vfc::test
