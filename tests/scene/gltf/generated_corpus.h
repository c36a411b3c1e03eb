#pragma once
// Malformed glTF files the tests generate from the hand-made model (handmade_model.h): one per
// error class of Khronos' glTF-Validator corpus that ../shared/gltf-invalid holds, named like the
// corpus file it stands for, so that the importer's refusals and warnings are tested in a clone
// without ../shared. The shared corpus test checks that every one of its files has a
// counterpart here.

#include <string>
#include <utility>
#include <vector>

namespace vfc::test {

// What loading a damaged file must do (gltf_test_support.h checks it).
enum class Outcome { Fatal, Recoverable };

struct GeneratedCase {
    std::string name;  // the corpus file it stands for ("node/node_loop.gltf")
    Outcome outcome;
    std::string reason;  // in the refusal, or in one warning
    std::string bytes;   // the file
    std::vector<std::pair<std::string, std::string>> companions;  // files beside it: name, bytes
};

[[nodiscard]] std::vector<GeneratedCase> generatedCorpus();

}  // namespace vfc::test
