#include "scene/gltf/confined_fs.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace vfc {
namespace {

namespace fs = std::filesystem;

constexpr uintmax_t kMaxResourceBytes = uintmax_t(1) << 30;  // tinygltf sizes are 32-bit anyway

bool isInside(const fs::path& root, const fs::path& p) {
    auto [r, q] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
    return r == root.end();
}

}  // namespace

ConfinedFileSystem::ConfinedFileSystem(const fs::path& folder) {
    std::error_code ec;
    root_ = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    base_ = root_.string();
    while (base_.size() > 1 && base_.back() == '/') base_.pop_back();
}

tinygltf::FsCallbacks ConfinedFileSystem::callbacks() {
    return tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, this};
}

std::optional<std::string> ConfinedFileSystem::refusal(const std::string& path) const {
    const std::string prefix = base_ == "/" ? base_ : base_ + "/";
    if (path.compare(0, prefix.size(), prefix) != 0) return "'" + path + "' is outside the model's folder";
    const std::string uri = path.substr(prefix.size());
    if (uri.empty()) return "a buffer or image has an empty or missing URI";
    // A relative reference's first segment has no ':' (RFC 3986 4.2), so a ':' there means a
    // scheme (http:, file:, a malformed data: URI) that we do not fetch.
    const auto slash = uri.find('/');
    if (uri.find(':') < slash) return "URI '" + uri + "' is not a relative file reference (unsupported scheme)";
    if (uri.front() == '/') return "URI '" + uri + "' is an absolute path (only paths inside the model's folder)";
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(root_ / uri, ec);
    if (ec || !isInside(root_, resolved)) return "URI '" + uri + "' leaves the model's folder";
    const auto status = fs::status(resolved, ec);
    if (!fs::exists(status)) return "cannot open '" + uri + "' (" + std::strerror(ENOENT) + ")";
    if (!fs::is_regular_file(status)) return "URI '" + uri + "' is not a regular file";
    const auto size = fs::file_size(resolved, ec);
    if (ec) return "cannot open '" + uri + "' (" + ec.message() + ")";
    if (size > kMaxResourceBytes) return "'" + uri + "' is too large (" + std::to_string(size) + " bytes)";
    return std::nullopt;
}

bool ConfinedFileSystem::isUnderBase(const std::string& path) const {
    const std::string prefix = base_ == "/" ? base_ : base_ + "/";
    return path.compare(0, prefix.size(), prefix) == 0;
}

void ConfinedFileSystem::remember(const std::string& reason) {
    if (std::find(refusals_.begin(), refusals_.end(), reason) == refusals_.end()) refusals_.push_back(reason);
}

bool ConfinedFileSystem::fileExists(const std::string& path, void* self) {
    auto* me = static_cast<ConfinedFileSystem*>(self);
    // tinygltf also looks for every URI relative to the working directory ("./URI"); we never
    // allow that, and the reason worth reporting is the one for the model's folder.
    if (!me->isUnderBase(path)) return false;
    if (auto why = me->refusal(path)) {
        me->remember(*why);
        return false;
    }
    return true;
}

// Deliberately the identity: tinygltf's default runs wordexp(), which expands "~", "$VAR" and
// more in a file's URIs.
std::string ConfinedFileSystem::expandFilePath(const std::string& path, void*) { return path; }

bool ConfinedFileSystem::readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                                       void* self) {
    auto* me = static_cast<ConfinedFileSystem*>(self);
    if (auto why = me->refusal(path)) {
        me->remember(*why);
        if (err) *err += *why;
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    out->resize(ec ? 0 : static_cast<size_t>(size));
    if (!in || ec || !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(out->size()))) {
        const std::string why = "cannot read '" + path + "' (" + std::strerror(errno) + ")";
        me->remember(why);
        if (err) *err += why;
        return false;
    }
    me->read_.push_back(path);
    return true;
}

bool ConfinedFileSystem::writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                                        void*) {
    if (err) *err += "writing is not supported while importing";
    return false;
}

}  // namespace vfc
