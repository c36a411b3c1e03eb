#pragma once
// Reads the top-level "nodes" array of a glTF JSON text into a GltfNodes table and blanks it out
// of the text (to "[]" and spaces, line breaks kept), so that tinygltf parses everything else and
// never builds its JSON tree and Node objects for millions of nodes: with them, a 2-million-node
// file needed 2.2 GB (docs/benchmarks.md, "Large glTF files").
//
// The array is parsed as strictly as the JSON parser behind tinygltf would (RFC 8259: grammar,
// string escapes, UTF-8, number overflow; like it, a byte order mark before the text and NUL
// bytes after it are accepted), and each node's properties are type-checked: an error names the
// node and the reason. An array that is not well-formed JSON leaves the text as it was; one
// that is, but holds a refused node, is blanked all the same (with `error` set), so that tinygltf
// parses only the rest and the importer's version and extension checks still come first. Members a node may have that culling does not use (name, skin,
// weights, extensions, extras) are checked as JSON and skipped.

#include "scene/gltf/node_table.h"

#include <optional>
#include <span>
#include <string>

namespace vfc {

struct NodeReadResult {
    // The top level was scanned to its end. When false the text is left as it was (it is not one
    // JSON object: tinygltf's parse reports why; should it accept the text all the same, the
    // importer refuses it, since its nodes are unknown) and `out` is empty.
    bool scanned = false;
    std::optional<std::string> error;  // a refused "nodes" array: the import fails with this
};

[[nodiscard]] NodeReadResult readNodes(std::span<char> json, GltfNodes& out);

}  // namespace vfc
