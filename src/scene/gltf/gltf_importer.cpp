#include "scene/gltf/gltf_importer.h"

#include "scene/gltf/confined_fs.h"
#include "scene/gltf/glb_container.h"
#include "scene/gltf/material_import.h"
#include "scene/gltf/mesh_decoder.h"
#include "scene/gltf/model_validation.h"
#include "scene/gltf/node_reader.h"
#include "scene/gltf/scene_assembly.h"
#include "scene/huge_pages.h"

#include <tiny_gltf.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>

namespace vfc {
namespace {

namespace fs = std::filesystem;

constexpr uintmax_t kMaxFileBytes = uintmax_t(2) << 30;  // tinygltf takes 32-bit sizes

std::optional<std::string> readFile(const fs::path& file, std::vector<uint8_t>& out) {
    std::error_code ec;
    const auto status = fs::status(file, ec);
    if (!fs::exists(status)) return "cannot open (" + std::string(std::strerror(ENOENT)) + ")";
    if (fs::is_directory(status)) return "cannot open (" + std::string(std::strerror(EISDIR)) + ")";
    const auto size = fs::file_size(file, ec);
    if (ec) return "cannot open (" + ec.message() + ")";
    if (size > kMaxFileBytes) return "file is too large (" + std::to_string(size) + " bytes)";
    std::ifstream in(file, std::ios::binary);
    if (!in) return "cannot open (" + std::string(std::strerror(errno)) + ")";
    out.reserve(static_cast<size_t>(size));
    adviseHugePages(out);
    out.resize(static_cast<size_t>(size));
    if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size())))
        return "cannot read (" + std::string(std::strerror(errno)) + ")";
    return std::nullopt;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(line);
    return out;
}

// tinygltf reports a missing external file as "File not found : PATH"; our file system knows
// the real reason (outside the folder, a directory, a URI scheme, ...).
bool aboutFiles(const std::string& line) {
    return line.starts_with("File not found") || line.starts_with("File read error") ||
           line.find("Failed to load external") != std::string::npos;
}

// tinygltf's remark on a GLB chunk that does not end on a 4-byte boundary: checkGlbContainer has
// already warned about it, in words that name the chunk's length.
bool repeatsContainerCheck(const std::string& line) {
    return line.find("Chunk end does not aligned to a 4-byte boundary") != std::string::npos;
}

std::optional<std::string> parse(std::span<const uint8_t> bytes, bool binary, ConfinedFileSystem& files,
                                 tinygltf::Model& model, std::vector<std::string>& warnings) {
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(files.callbacks());
    loader.SetImageLoader(&storeEncodedImage, nullptr);
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                  static_cast<unsigned int>(bytes.size()), files.baseDir())
                    : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                 static_cast<unsigned int>(bytes.size()), files.baseDir());
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        return std::string("invalid glTF: ") + e.what();
    }
    const auto errLines = lines(err);
    for (const auto& line : lines(warn))
        if (!aboutFiles(line)) warnings.push_back(line);
    if (!ok) {
        std::vector<std::string> ignored;
        if (auto err = checkRequirements(model, ignored)) return err;
        // A failed external file is the cause when tinygltf's message is about one.
        for (const auto& line : errLines)
            if (aboutFiles(line) && !files.refusals().empty()) return files.refusals().back();
        if (!errLines.empty()) return "invalid glTF: " + errLines.front();
        return std::string("invalid glTF (tinygltf gave no reason)");
    }
    for (const auto& line : errLines)  // non-fatal remarks on success
        if (!repeatsContainerCheck(line)) warnings.push_back(line);
    for (const auto& r : files.refusals()) warnings.push_back(r);
    return std::nullopt;
}

// The JSON text inside the file's bytes: all of them, or a GLB's first chunk (the container has
// been checked: it is there and fits).
std::span<char> jsonText(std::vector<uint8_t>& bytes, bool binary) {
    char* data = reinterpret_cast<char*>(bytes.data());
    if (!binary) return {data, bytes.size()};
    uint32_t length = 0;
    std::memcpy(&length, data + 12, 4);
    return {data + 20, length};
}

// `bytes` are the file's, and are changed (the nodes blanked out of the JSON) and released.
std::optional<std::string> importBytes(const fs::path& file, std::vector<uint8_t>& bytes, Scene& out,
                                       std::vector<std::string>& warnings, GltfImportStats& stats) {
    const bool binary = looksLikeGlb(bytes);
    if (binary) {
        if (auto err = checkGlbContainer(bytes, warnings)) return err;
    } else if (file.extension() == ".glb") {
        if (auto err = checkGlbContainer(bytes, warnings)) return err;  // reports the bad header
    } else {
        if (bytes.empty()) return std::string("empty file (no JSON)");
        if (bytes.size() >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF)
            return std::string("JSON starts with a byte order mark, which glTF forbids");
    }
    // The nodes first, by our own reader: tinygltf then parses a text without them (or, when
    // they are refused, the whole text, so that a broken file or one that is no glTF 2.0 gets
    // tinygltf's reason and the version and extension checks come first, as they always did).
    GltfNodes nodes;
    const NodeReadResult read = readNodes(jsonText(bytes, binary), nodes);
    ConfinedFileSystem files(file.parent_path().empty() ? fs::path(".") : file.parent_path());
    tinygltf::Model model;
    if (auto err = parse(bytes, binary, files, model, warnings)) return err;
    if (read.error) {
        std::vector<std::string> ignored;
        if (auto err = checkRequirements(model, ignored)) return err;
        return read.error;
    }
    // tinygltf accepted a text that is not one JSON object by our reading: its nodes are unknown.
    if (!read.scanned) return std::string("invalid glTF: the JSON text could not be read");
    std::vector<uint8_t>().swap(bytes);  // tinygltf's model holds the buffers it decoded
    if (auto err = validateModel(model, nodes, warnings)) return err;
    std::vector<DecodedMesh> meshes;
    if (auto err = decodeMeshes(model, meshes, warnings)) return err;

    stats.nodes = static_cast<uint32_t>(nodes.size());
    stats.meshes = static_cast<uint32_t>(model.meshes.size());
    for (size_t m = 0; m < meshes.size(); ++m) {
        stats.primitives += static_cast<uint32_t>(model.meshes[m].primitives.size());
        stats.skippedPrimitives += meshes[m].skippedPrimitives;
        for (const auto& p : meshes[m].primitives) stats.uniqueTriangles += p.indices.size() / 3;
    }
    out.name = file.filename().string();
    out.source = file.string();
    out.sideFiles = files.filesRead();
    const uint32_t defaultMaterial = importMaterials(model, out, warnings);
    // Meshes and images are decoded: the file's buffers are no longer needed.
    for (auto& buffer : model.buffers) std::vector<unsigned char>().swap(buffer.data);
    return assembleScene(model, nodes, meshes, defaultMaterial, out, warnings, stats);
}

// `bytes` are at most kMaxFileBytes (both callers check before they hold them).
std::optional<std::string> importOwnedBytes(const fs::path& file, std::vector<uint8_t>& bytes, Scene& out,
                                            std::vector<std::string>& warnings, GltfImportStats* stats) {
    out = Scene{};
    GltfImportStats local;
    std::optional<std::string> err;
    try {
        err = importBytes(file, bytes, out, warnings, local);
    } catch (const std::bad_alloc&) {
        err = "out of memory while importing";
    } catch (const std::exception& e) {
        err = std::string("import failed: ") + e.what();
    }
    if (err) out = Scene{};
    if (stats) *stats = local;
    return err;
}

}  // namespace

std::optional<std::string> importGltfBytes(const fs::path& file, std::span<const uint8_t> bytes, Scene& out,
                                           std::vector<std::string>& warnings, GltfImportStats* stats) {
    out = Scene{};
    if (stats) *stats = GltfImportStats{};
    // Checked before the copy, as readFile checks a file before reading it.
    if (bytes.size() > kMaxFileBytes) return "file is too large (" + std::to_string(bytes.size()) + " bytes)";
    std::vector<uint8_t> owned;
    try {
        owned.assign(bytes.begin(), bytes.end());
    } catch (const std::bad_alloc&) {
        return std::string("out of memory while reading the file");
    }
    return importOwnedBytes(file, owned, out, warnings, stats);
}

std::optional<std::string> importGltf(const fs::path& file, Scene& out, std::vector<std::string>& warnings,
                                      GltfImportStats* stats) {
    out = Scene{};
    if (stats) *stats = GltfImportStats{};
    std::vector<uint8_t> bytes;
    try {
        if (auto err = readFile(file, bytes)) return err;
    } catch (const std::bad_alloc&) {
        return std::string("out of memory while reading the file");
    }
    return importOwnedBytes(file, bytes, out, warnings, stats);
}

}  // namespace vfc
