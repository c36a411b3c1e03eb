// libFuzzer target: the command-line parser every vfcview command uses (CLI11 underneath) with
// each kind of option value the commands share. The input is the argument list, split at NUL
// bytes. A usage error must say why (fail() prints it as one line, cli::oneLine).
#include "app/cli/command_parser.h"
#include "app/cli/option_values.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> args(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0)
            args.emplace_back();
        else
            args.back() += static_cast<char>(data[i]);
    }
    std::vector<std::string_view> views(args.begin(), args.end());

    int frames = 0, width = 0, height = 0;
    std::optional<uint64_t> seed;
    double fraction = 0.0;
    vfc::HierarchyKind hierarchy{};
    vfc::SubmitMode submit{};
    std::string culler, output, scene;
    bool quiet = false;
    vfc::cli::CommandParser parser("usage");
    parser.option("--frames", vfc::cli::wholeNumber<int>(frames, 1, 1000000));
    parser.option("--seed", vfc::cli::wholeNumber<uint64_t>(seed));
    parser.option("--fraction", vfc::cli::realNumber(fraction, "a fraction in [0, 1]", [](double v) { return v >= 0 && v <= 1; }));
    parser.option("--hierarchy", vfc::cli::hierarchyKind(hierarchy));
    parser.option("--submit", vfc::cli::submitMode(submit));
    parser.option("--resolution", vfc::cli::resolution(width, height));
    parser.option("--culler", vfc::cli::cullerSpec(culler));
    parser.option("-o,--output", output);
    parser.flag("--quiet", quiet);
    parser.positional("SCENE", scene);
    const vfc::cli::ParseResult result = parser.parse(views);
    if (result.error && result.error->empty()) std::abort();
    return 0;
}
