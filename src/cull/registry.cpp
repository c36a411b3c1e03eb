#include "vfc/cull/registry.h"

#include "cull/baseline_cullers.h"
#include "cull/vfc_culler.h"
#include "vfc/cull/vfc_options.h"

#include <utility>

namespace vfc {
namespace {

constexpr std::pair<VolumeKind, std::string_view> kVolumeKindNames[] = {
    {VolumeKind::None, "none"},     {VolumeKind::Aabb, "aabb"},   {VolumeKind::Obb, "obb"},
    {VolumeKind::Sphere, "sphere"}, {VolumeKind::Dop14, "dop14"}, {VolumeKind::Dop18, "dop18"}};

}  // namespace

std::string_view volumeKindName(VolumeKind kind) {
    for (const auto& [k, name] : kVolumeKindNames)
        if (k == kind) return name;
    return "none";
}

std::optional<VolumeKind> parseVolumeKind(std::string_view name) {
    for (const auto& [k, n] : kVolumeKindNames)
        if (n == name) return k;
    return std::nullopt;
}

const std::vector<CullerInfo>& cullerRegistry() {
    using V = VolumeKind;
    constexpr bool kPaper = true, kOther = false;
    static const std::vector<CullerInfo> registry = {
        {"none", "no culling: every leaf is drawn (reference)", V::None, kOther, 0,
         [](uint32_t) { return makeNoneCuller(); }},
        {"clip-aabb", "baseline (DirectModel): AABB corners to clip space, outcodes", V::Aabb, kOther, 0,
         [](uint32_t) { return makeClipAabbCuller(); }},
        {"exact-sphere", "baseline (Cosmo3D): sphere-plane loop plus exact edge/corner test", V::Sphere, kOther, 0,
         [](uint32_t) { return makeExactSphereCuller(); }},
        {"plane-sphere", "baseline (Performer): sphere-plane loop in Performer's plane order", V::Sphere, kOther, 0,
         [](uint32_t) { return makePlaneSphereCuller(); }},
        {"vfc-aabb", "Assarsson-Moller basic n/p-vertex test on AABBs", V::Aabb, kPaper,
         VfcCuller<AabbKind>::kAllowedOptions, makeVfcAabbCuller},
        {"vfc-obb", "Assarsson-Moller basic test on OBBs (normal projected on the box axes)", V::Obb, kPaper,
         VfcCuller<ObbKind>::kAllowedOptions, makeVfcObbCuller},
        {"vfc-sphere", "Assarsson-Moller basic test on bounding spheres, world space", V::Sphere, kPaper,
         VfcCuller<SphereKind>::kAllowedOptions, makeVfcSphereCuller},
        {"simd-aabb", "beyond the paper: centre/extent AABB test, all six planes at once in SIMD lanes", V::Aabb,
         kOther, 0, [](uint32_t) { return makeSimdAabbCuller(); }},
        {"simple-sphere", "section 2.4 Simple: view-space spheres, symmetric frustum shortcuts", V::Sphere, kOther, 0,
         [](uint32_t) { return makeSimpleSphereCuller(SimpleSphereVariant::Symmetric); }},
        {"simple-sphere-octant", "section 2.4 Simple + Octant: three outer planes of the centre's octant", V::Sphere,
         kOther, 0, [](uint32_t) { return makeSimpleSphereCuller(SimpleSphereVariant::Octant); }},
        {"simple-sphere-nonsym", "section 2.4 Simple + Non-symmetric: any frustum", V::Sphere, kOther, 0,
         [](uint32_t) { return makeSimpleSphereCuller(SimpleSphereVariant::NonSymmetric); }},
        // Appended, so that the viewer's keys 1-9 keep their cullers.
        {"wide4-aabb", "beyond the paper: 4-wide tree, a node's children tested per plane in SIMD lanes, masking",
         V::Aabb, kOther, 0, [](uint32_t) { return makeWideAabbCuller(4); }},
        {"wide8-aabb", "beyond the paper: 8-wide tree (AVX2 when the CPU has it), children per plane in lanes, masking",
         V::Aabb, kOther, 0, [](uint32_t) { return makeWideAabbCuller(8); }},
        {"flat-aabb", "beyond the paper: no hierarchy, every leaf box in one SIMD batch, a bit per leaf", V::Aabb,
         kOther, 0, [](uint32_t) { return makeFlatAabbCuller(); }},
        {"frontier-aabb", "beyond the paper: last frame's cut kept and updated from the motion; walks when that costs more; "
         "in a long translation, the leaves' distances to each plane in buckets, swept; a view at rest reuses the last set",
         V::Aabb, kOther, 0, [](uint32_t) { return makeFrontierAabbCuller(FrontierPolicy::Adaptive); }},
        {"simd-aabb-mt", "beyond the paper: simd-aabb with subtrees walked on all cores, merged in leaf order",
         V::Aabb, kOther, 0, [](uint32_t) { return makeParallelSimdAabbCuller(); }},
        {"vfc-dop14", "section 5 (future work): the paper's test on 14-DOPs (box and cube-diagonal slabs), own n/p selection",
         V::Dop14, kPaper, VfcCuller<Dop14Kind>::kAllowedOptions, makeVfcDop14Culler},
        {"vfc-dop18", "section 5 (future work): the paper's test on 18-DOPs (box and face-diagonal slabs), own n/p selection",
         V::Dop18, kPaper, VfcCuller<Dop18Kind>::kAllowedOptions, makeVfcDop18Culler},
    };
    return registry;
}

const CullerInfo* findCuller(std::string_view name) {
    for (const auto& c : cullerRegistry())
        if (c.name == name) return &c;
    return nullptr;
}

const CullerInfo* findPaperCuller(VolumeKind kind) {
    for (const auto& c : cullerRegistry())
        if (c.paperFamily && c.volume == kind) return &c;
    return nullptr;
}

std::string_view cullerNameOf(std::string_view spec) { return spec.substr(0, spec.find(':')); }

std::vector<std::string> allCullerConfigs() {
    std::vector<std::string> specs;
    for (const CullerInfo& info : cullerRegistry()) {
        const uint32_t paper = info.options & kPaperVfcOptions;
        for (uint32_t bits = 0; bits <= kPaperVfcOptions; ++bits)
            if (!(bits & ~paper)) specs.push_back(formatCullerSpec(info.name, bits));
        // Section 5's variants: each alone and on top of every paper option (all combinations
        // would be 2^9 per culler, for options that are independent of each other by design).
        for (const VfcOptionInfo& o : kVfcOptionInfo)
            if ((o.bit & kFutureVfcOptions) && (o.bit & info.options)) {
                specs.push_back(formatCullerSpec(info.name, o.bit));
                specs.push_back(formatCullerSpec(info.name, paper | o.bit));
            }
    }
    return specs;
}

std::unique_ptr<Culler> createCuller(std::string_view spec, std::string& error) {
    const size_t colon = spec.find(':');
    const std::string_view name = cullerNameOf(spec);
    const CullerInfo* info = findCuller(name);
    if (!info) {
        error = "unknown culler '" + std::string(name) + "' (see --list-cullers)";
        return nullptr;
    }
    uint32_t bits = 0;
    if (colon != std::string_view::npos) {
        // "vfc-aabb:" would otherwise run as vfc-aabb under a name of its own.
        if (colon + 1 == spec.size()) {
            error = "culler '" + std::string(name) + "': nothing after ':' (give options, or leave out the ':')";
            return nullptr;
        }
        std::string why;
        const auto parsed = parseVfcOptions(spec.substr(colon + 1), info->options, why);
        if (!parsed) {
            error = "culler '" + std::string(name) + "': " + why;
            return nullptr;
        }
        bits = *parsed;
    }
    return info->make(bits);
}

std::string describeCullers() {
    std::string out;
    for (const auto& c : cullerRegistry()) {
        out += std::string(c.name) + "\t" + std::string(c.description);
        if (c.options) {
            out += " [options:";
            for (const auto& o : kVfcOptionInfo)
                if (c.options & o.bit) out += " " + std::string(o.key);
            out += "]";
        }
        out += "\n";
    }
    return out;
}

}  // namespace vfc
