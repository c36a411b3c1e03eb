// Writes the fuzzers' seed corpora from what the project makes itself: the hand-made glTF model
// (.gltf with its buffer embedded, and .glb) and the generated corpus of damaged variants
// (tests/scene/gltf), every culler spec the registry lists, and argument lists of the shared
// command-line parser, and the first lines of the committed camera paths (as CSV and as OSG
// `.path`, with camera_path_fuzz.cpp's selector byte), and the viewer test scripts.
// Usage: vfc_fuzz_seeds OUTDIR PATHS_DIR SCRIPTS_DIR (one folder per target below OUTDIR).
#include "scene/gltf/generated_corpus.h"
#include "scene/gltf/handmade_model.h"
#include "vfc/cull/registry.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

bool write(const std::filesystem::path& file, const std::string& bytes) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << bytes;
    return static_cast<bool>(out);
}

// A string literal with its embedded NULs (not its terminating one).
template <size_t N>
std::string withNuls(const char (&literal)[N]) {
    return {literal, N - 1};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: vfc_fuzz_seeds OUTDIR PATHS_DIR SCRIPTS_DIR\n");
        return 2;
    }
    const std::filesystem::path out = argv[1];
    bool ok = write(out / "gltf" / "handmade.gltf", vfc::test::embeddedModelJson());
    const auto glb = vfc::test::glbBytes();
    ok = ok && write(out / "gltf" / "handmade.glb", std::string(glb.begin(), glb.end()));
    ok = ok && write(out / "gltf" / "textured.gltf", vfc::test::texturedModelJson("tiny.png"));
    int n = 0;
    for (const auto& c : vfc::test::generatedCorpus()) ok = ok && write(out / "gltf" / ("generated-" + std::to_string(n++)), c.bytes);
    n = 0;
    for (const std::string& spec : vfc::allCullerConfigs()) ok = ok && write(out / "culler_spec" / std::to_string(n++), spec);
    // Argument lists, NUL-separated as command_line_fuzz.cpp splits them.
    const std::string commandLines[] = {
        withNuls("factory\0--frames\0" "60\0--resolution\0" "640x360\0--culler\0vfc-aabb:pc,mask,np"),
        withNuls("--seed=7\0--hierarchy\0rebuilt\0--submit=indirect\0-o\0out.csv\0--quiet"),
        withNuls("--fraction\0" "0.5\0--\0-x.glb"),
    };
    n = 0;
    for (const std::string& line : commandLines) ok = ok && write(out / "command_line" / std::to_string(n++), line);
    // Camera paths: a header and a dozen keyframes of each committed path, then the same
    // keyframes as OSG control points (time px py pz qx qy qz qw).
    n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(argv[2])) {
        if (entry.path().extension() != ".csv") continue;
        std::ifstream in(entry.path());
        std::string csv(1, '\0'), osg(1, '\1'), line;
        for (int k = 0; k < 13 && std::getline(in, line); ++k) {
            csv += line + "\n";
            if (k == 0) continue;
            std::string fields = line;
            for (char& ch : fields)
                if (ch == ',') ch = ' ';
            osg += fields + "\n";
        }
        ok = ok && write(out / "camera_path" / ("csv-" + std::to_string(n)), csv);
        ok = ok && write(out / "camera_path" / ("osg-" + std::to_string(n++)), osg);
    }
    for (const auto& entry : std::filesystem::directory_iterator(argv[3])) {
        const std::string name = entry.path().filename().string();
        if (!name.ends_with(".vfcs") && !name.ends_with(".vfcs.in")) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        ok = ok && write(out / "viewer_script" / name, std::string(std::istreambuf_iterator<char>(in), {}));
    }
    if (!ok) {
        std::fprintf(stderr, "vfc_fuzz_seeds: cannot write below %s\n", out.string().c_str());
        return 1;
    }
    return 0;
}
