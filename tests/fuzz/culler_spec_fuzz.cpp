// libFuzzer target: culler specs (NAME[:OPTIONS], as --culler, the bench and the viewer's script
// take them) and the vfc option lists alone. A refusal has a reason (the commands print it as one
// line, cli::oneLine); options that parse format back to options that parse.
#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string spec(reinterpret_cast<const char*>(data), size);
    std::string error;
    if (!vfc::createCuller(spec, error) && error.empty()) std::abort();  // a refusal says why
    const auto bits = vfc::parseVfcOptions(spec, ~0u, error);
    if (bits && !vfc::parseVfcOptions(vfc::formatVfcOptions(*bits), ~0u, error)) std::abort();
    return 0;
}
