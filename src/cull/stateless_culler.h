#pragma once
// Shared base of the cullers without temporal state: the topology, the spheres or boxes they
// read, and the counting/non-counting dispatch.

#include "cull/bv_kinds.h"
#include "cull/traversal.h"

namespace vfc {

template <class Data>
class StatelessCuller : public Culler {
public:
    explicit StatelessCuller(std::string name) : name_(std::move(name)) {}
    void bind(const CullHierarchy& h) override {
        topology_.build(h);
        data_.build(h);
    }
    void invalidate() override {}
    // Nothing temporal to forget: only the moved volumes are copied again, where the data can.
    void volumesChanged(const CullHierarchy& h, std::span<const uint32_t> changed) override {
        if constexpr (requires { data_.update(h, changed); }) data_.update(h, changed);
        else data_.build(h);
    }
    void recordVerdicts(std::vector<uint8_t>* v) override { topology_.verdicts = v; }
    [[nodiscard]] std::string spec() const override { return name_; }

protected:
    void cullView(const Frustum& f, VisibleSet& out, CullStats* stats) override {
        if (stats) {
            run<true>(f, out, stats);
            countVisible(*topology_.hierarchy, out, *stats);
        } else {
            run<false>(f, out, stats);
        }
    }

    // Implemented by each culler as template <bool kCount> void runImpl(...), dispatched here.
    virtual void runCounting(const Frustum& f, VisibleSet& out, CullStats* stats) = 0;
    virtual void runFast(const Frustum& f, VisibleSet& out) = 0;
    template <bool kCount>
    void run(const Frustum& f, VisibleSet& out, CullStats* stats) {
        if constexpr (kCount) runCounting(f, out, stats);
        else runFast(f, out);
    }

    HotTopology topology_;
    Data data_;

private:
    std::string name_;
};

// Declares runCounting/runFast in terms of a member template `template <bool kCount> void
// runImpl(const Frustum&, VisibleSet&, CullStats*)`.
#define VFC_STATELESS_DISPATCH                                                                          \
    void runCounting(const Frustum& f, VisibleSet& out, CullStats* stats) override {                     \
        runImpl<true>(f, out, stats);                                                                     \
    }                                                                                                    \
    void runFast(const Frustum& f, VisibleSet& out) override { runImpl<false>(f, out, nullptr); }

}  // namespace vfc
