#include "occlusion/occluder_registry.h"

#include <algorithm>

#include "occlusion/chc_occluder.h"
#include "occlusion/hiz_occluder.h"
#include "occlusion/none_occluder.h"

namespace vfc {
namespace {

struct Parsed {
    const OccluderInfo* info = nullptr;
    std::string option;  // empty: none given
};

std::optional<Parsed> parse(std::string_view spec, std::string& error) {
    const size_t colon = spec.find(':');
    const std::string name(spec.substr(0, colon));
    Parsed p;
    for (const OccluderInfo& i : occluderInfos())
        if (i.name == name) p.info = &i;
    if (!p.info) {
        error = "unknown occluder '" + name + "' (see --list-occluders)";
        return std::nullopt;
    }
    if (colon == std::string_view::npos) return p;
    p.option = std::string(spec.substr(colon + 1));
    if (std::find(p.info->options.begin(), p.info->options.end(), p.option) == p.info->options.end()) {
        error = "occluder '" + name + "': unknown option '" + p.option + "'";
        if (!p.info->options.empty()) {
            error += " (one of:";
            for (const std::string& o : p.info->options) error += " " + o;
            error += ")";
        } else {
            error += " (it takes none)";
        }
        return std::nullopt;
    }
    return p;
}

}  // namespace

const std::vector<OccluderInfo>& occluderInfos() {
    static const std::vector<OccluderInfo> infos = {
        {"none", "no occlusion culling: draw every leaf the frustum culler keeps", {}},
        {"hiz",
         "hierarchical depth, two-phase in time: last frame's leaves drawn as occluders, the hierarchy "
         "tested against their max-depth pyramid; cpu: pyramid built from a depth read-back, gpu: "
         "reduced by fragment passes, coarse levels read back (default: gpu on a hardware renderer, cpu on "
         "software GL)",
         {"cpu", "gpu"}},
        {"chc++",
         "coherent hierarchical culling (CHC++): front-to-back traversal with batched hardware occlusion "
         "queries, multiqueries for hidden nodes, randomized re-queries of visible leaves; a leaf, or a "
         "subtree of up to 4 leaves, queried with its leaves' triangles, larger nodes with their boxes; "
         "GL_ANY_SAMPLES_PASSED_CONSERVATIVE where the context has it; owners: the drawn leaves judged "
         "again every frame by the pixels they own in the finished depth (an item-id read-back) instead "
         "of by randomized re-queries",
         {"owners"}},
    };
    return infos;
}

std::optional<std::string> occluderSpecError(std::string_view spec) {
    std::string error;
    if (!parse(spec, error)) return error;
    return std::nullopt;
}

std::unique_ptr<Occluder> createOccluder(std::string_view spec, std::string& error) {
    const auto p = parse(spec, error);
    if (!p) return nullptr;
    if (p->info->name == "none") return std::make_unique<NoneOccluder>();
    if (p->info->name == "chc++")
        return std::make_unique<ChcOccluder>(std::string(spec),
                                             p->option == "owners" ? ChcRevisit::Owners : ChcRevisit::Requery);
    const PyramidBuild build = p->option == "cpu"   ? PyramidBuild::Cpu
                               : p->option == "gpu" ? PyramidBuild::Gpu
                                                    : PyramidBuild::Auto;
    return std::make_unique<HizOccluder>(std::string(spec), build);
}

std::vector<std::string> allOccluderSpecs() {
    std::vector<std::string> out;
    for (const OccluderInfo& i : occluderInfos()) {
        out.push_back(i.name);
        for (const std::string& o : i.options) out.push_back(i.name + ":" + o);
    }
    return out;
}

std::string occluderListText() {
    std::string out;
    for (const OccluderInfo& i : occluderInfos()) {
        out += i.name;
        if (!i.options.empty()) {
            out += " [:";
            for (size_t k = 0; k < i.options.size(); ++k) out += (k ? "|" : "") + i.options[k];
            out += "]";
        }
        out += "\n    " + i.description + "\n";
    }
    return out;
}

}  // namespace vfc
