#pragma once
// `none`: the occlusion stage that keeps every leaf the frustum culler kept (today's frames).

#include "occlusion/occluder.h"

namespace vfc {

class NoneOccluder final : public Occluder {
public:
    NoneOccluder() : Occluder("none") {}
    bool init(const Scene&, const SceneGpu&, std::string&) override { return true; }
    void invalidate() override {}

private:
    bool occludeView(const OcclusionView&, const VisibleSet& frustumVisible, VisibleSet& out, OcclusionStats&,
                     std::string&) override {
        out = frustumVisible;
        return true;
    }
};

}  // namespace vfc
