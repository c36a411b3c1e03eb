#pragma once
// File-system callbacks for tinygltf that read only regular files inside the model's folder.
// tinygltf 2.7 would follow "../" and absolute URIs, expand "~" and "$VAR" with wordexp, and
// abort on a URI that names a directory; these callbacks refuse all of that and remember why,
// so the importer can report the real reason instead of tinygltf's "File not found".

#include <tiny_gltf.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vfc {

class ConfinedFileSystem {
public:
    // `folder`: the folder of the model file (made absolute and canonical here).
    explicit ConfinedFileSystem(const std::filesystem::path& folder);
    ConfinedFileSystem(const ConfinedFileSystem&) = delete;
    ConfinedFileSystem& operator=(const ConfinedFileSystem&) = delete;

    // Callbacks bound to this object; it must outlive the tinygltf loader using them.
    [[nodiscard]] tinygltf::FsCallbacks callbacks();
    // The base directory to hand tinygltf (no trailing slash).
    [[nodiscard]] const std::string& baseDir() const { return base_; }
    // One line per refused or unreadable URI, in the order tinygltf asked for them.
    [[nodiscard]] const std::vector<std::string>& refusals() const { return refusals_; }
    // The files read (a .gltf's buffers and images), in the order tinygltf asked for them.
    [[nodiscard]] const std::vector<std::string>& filesRead() const { return read_; }

private:
    static bool fileExists(const std::string& path, void* self);
    static std::string expandFilePath(const std::string& path, void* self);
    static bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self);
    static bool writeWholeFile(std::string* err, const std::string& path, const std::vector<unsigned char>& data,
                               void* self);

    // Why `path` (as tinygltf joined it) may not be read, or nothing.
    [[nodiscard]] std::optional<std::string> refusal(const std::string& path) const;
    [[nodiscard]] bool isUnderBase(const std::string& path) const;
    void remember(const std::string& reason);

    std::filesystem::path root_;  // canonical
    std::string base_;
    std::vector<std::string> refusals_;
    std::vector<std::string> read_;
};

}  // namespace vfc
