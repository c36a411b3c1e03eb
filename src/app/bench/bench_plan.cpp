#include "app/bench/bench_plan.h"

#include "app/bench/paper_figures.h"

#include <algorithm>

namespace vfc {

const std::vector<BenchRow>& benchRows() {
    using G = BenchGroup;
    static const std::vector<BenchRow> rows = {
        // Tables 1-3 (AABB, against DirectModel's clip-space culler).
        {G::Aabb, "only Basic intersection test", "vfc-aabb", true},
        {G::Aabb, "Masking", "vfc-aabb:mask", true},
        {G::Aabb, "Plane-coherency test", "vfc-aabb:pc", true},
        {G::Aabb, "Octant test", "vfc-aabb:oct", true},
        {G::Aabb, "Plane-coherency test + octant test", "vfc-aabb:pc,oct", true},
        {G::Aabb, "Plane-coherency test + masking", "vfc-aabb:pc,mask", true},
        {G::Aabb, "Plane-coherency test + TR coherency", "vfc-aabb:pc,tr", true},
        {G::Aabb, "Plane-coherency test + octant test + masking", "vfc-aabb:pc,oct,mask", true},
        {G::Aabb, "Plane-coherency test + octant test + TR coherency", "vfc-aabb:pc,oct,tr", true},
        {G::Aabb, "Plane-coherency test + masking + TR coherency", "vfc-aabb:pc,mask,tr", true},
        {G::Aabb, "Plane-coherency test + octant test + masking + TR coherency", "vfc-aabb:pc,oct,mask,tr", true},
        {G::Aabb, "Plane-coherency test + octant test + masking + TR coherency + OBB capacity",
         "vfc-obb:pc,oct,mask,tr", true},
        // Section 3.1: n/p-vertex indices precomputed once per frame.
        {G::Aabb, "Basic + precomputed n/p indices (3.1)", "vfc-aabb:np", false},
        {G::Aabb, "Plane-coherency test + precomputed n/p indices", "vfc-aabb:pc,np", false},
        {G::Aabb, "Plane-coherency test + TR coherency + precomputed n/p indices", "vfc-aabb:pc,tr,np", false},
        // Beyond the paper.
        {G::Aabb, "SIMD centre/extent test, all six planes at once", "simd-aabb", false},
        {G::Aabb, "4-wide tree, a node's children in SIMD lanes, masking", "wide4-aabb", false},
        {G::Aabb, "8-wide tree, a node's children in SIMD lanes, masking", "wide8-aabb", false},
        {G::Aabb, "Flat batch: every leaf in SIMD lanes, no hierarchy", "flat-aabb", false},
        {G::Aabb, "Temporal frontier: last frame's cut updated from the motion, translations swept", "frontier-aabb", false},
        {G::Aabb, "SIMD centre/extent test, subtrees on all cores", "simd-aabb-mt", false},
        // Section 5's future work, and Performer's plane order (2.1.2) against the index order.
        {G::Aabb, "Plane-coherency test, planes in index order instead of Performer's", "vfc-aabb:pc,io", false},
        {G::Aabb, "Plane-coherency test + near/far as one parallel pair (5)", "vfc-aabb:pc,nf", false},
        {G::Aabb, "Intersecting plane cached per node (5)", "vfc-aabb:ic", false},
        {G::Aabb, "Plane-coherency test + intersecting plane cached (5)", "vfc-aabb:pc,ic", false},
        {G::Aabb, "View cone pre-test (Shene, 5)", "vfc-aabb:cone", false},
        {G::Aabb, "All the paper's options + nf + ic", "vfc-aabb:pc,oct,mask,tr,np,nf,ic", false},
        {G::Aabb, "14-DOP, the paper's test with the DOP's n/p selection (5)", "vfc-dop14", false},
        {G::Aabb, "14-DOP + plane-coherency + octant + masking + TR coherency", "vfc-dop14:pc,oct,mask,tr", false},
        {G::Aabb, "18-DOP, the paper's test with the DOP's n/p selection (5)", "vfc-dop18", false},
        {G::Aabb, "18-DOP + plane-coherency + octant + masking + TR coherency", "vfc-dop18:pc,oct,mask,tr", false},
        // Tables 4-6 (spheres, against Cosmo3D's exact sphere culler).
        {G::Sphere, "only Basic intersection test", "vfc-sphere", true},
        {G::Sphere, "Plane-coherency test", "vfc-sphere:pc", true},
        {G::Sphere, "Octant", "vfc-sphere:oct", true},
        {G::Sphere, "Mask", "vfc-sphere:mask", true},
        {G::Sphere, "TR coherency", "vfc-sphere:tr", true},
        {G::Sphere, "Plane-coherency test + octant test", "vfc-sphere:pc,oct", true},
        {G::Sphere, "Plane-coherency test + masking", "vfc-sphere:pc,mask", true},
        {G::Sphere, "Plane-coherency test + TR coherency", "vfc-sphere:pc,tr", true},
        {G::Sphere, "Plane-coherency test + octant test + masking", "vfc-sphere:pc,oct,mask", true},
        {G::Sphere, "Plane-coherency test + octant test + TR coherency", "vfc-sphere:pc,oct,tr", true},
        {G::Sphere, "Plane-coherency test + octant test + masking + TR coherency", "vfc-sphere:pc,oct,mask,tr", true},
        {G::Sphere, "Performer's plane loop (section 4)", "plane-sphere", false},
        {G::Sphere, "View cone pre-test (Shene, 5)", "vfc-sphere:cone", false},
        {G::Sphere, "Plane-coherency test + near/far as one parallel pair (5)", "vfc-sphere:pc,nf", false},
        // Tables 7-9 (Simple sphere variants, against Cosmo3D).
        {G::Simple, "Simple", "simple-sphere", true},
        {G::Simple, "Simple + Octant Test", "simple-sphere-octant", true},
        {G::Simple, "Simple + Non-symmetric", "simple-sphere-nonsym", true},
    };
    return rows;
}

std::string_view baselineSpec(BenchGroup g) { return g == BenchGroup::Aabb ? "clip-aabb" : "exact-sphere"; }

std::string_view groupTitle(BenchGroup g) {
    switch (g) {
        case BenchGroup::Aabb: return "AABB/OBB against clip-aabb (DirectModel)";
        case BenchGroup::Sphere: return "Spheres against exact-sphere (Cosmo3D)";
        case BenchGroup::Simple: return "Simple sphere tests against exact-sphere (Cosmo3D)";
    }
    return "";
}

std::optional<int> paperTable(BenchGroup g, std::string_view scene) {
    const int caseIndex = scene == "factory" ? 0 : scene == "cell" ? 1 : scene == "shopfloor" ? 2 : -1;
    if (caseIndex < 0) return std::nullopt;
    return 1 + 3 * static_cast<int>(g) + caseIndex;
}

std::optional<double> paperSpeedup(int table, std::string_view label, int column) {
    for (const PaperFigure& f : paperFigures())
        if (f.table == table && f.algorithm == label) return f.speedup[column];
    return std::nullopt;
}

std::vector<std::string> benchSpecs() {
    std::vector<std::string> specs{std::string(baselineSpec(BenchGroup::Aabb)),
                                   std::string(baselineSpec(BenchGroup::Sphere))};
    for (const BenchRow& r : benchRows())
        if (std::find(specs.begin(), specs.end(), r.spec) == specs.end()) specs.emplace_back(r.spec);
    return specs;
}

}  // namespace vfc
