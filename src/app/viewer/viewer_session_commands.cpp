// ViewerSession's commands: what a key, a panel or a script line asks for (ui/viewer_command.h),
// applied to the session. The session's frame loop is in viewer_session.cpp.
#include "app/viewer/viewer_session.h"

#include "app/common/atomic_file.h"
#include "app/common/scene_source.h"
#include "app/viewer/key_map.h"
#include "camera/orientation.h"
#include "camera/path_io.h"
#include "vfc/cull/registry.h"
#include "vfc/cull/vfc_options.h"

#include <algorithm>
#include <numbers>

namespace vfc {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

std::optional<std::string> ViewerSession::setFlag(ViewFlag f, std::optional<bool> value) {
    auto set = [&](bool& b) {
        b = value.value_or(!b);
        return b;
    };
    switch (f) {
        case ViewFlag::Panels: set(panels_); break;
        case ViewFlag::Help: set(help_); break;
        case ViewFlag::Bounds: set(bounds_); break;
        case ViewFlag::Frustum: set(showFrustum_); break;
        case ViewFlag::Cutaway: set(cutaway_); break;
        case ViewFlag::Pause: set(paused_); break;
        case ViewFlag::Animate: {
            const bool on = value.value_or(!animate_);
            if (on && scene_.animation.empty())
                return "nothing in " + scene_.name + " moves (the built-in factory, cell and shopfloor do)";
            if (on != animate_) {
                animate_ = on;
                restartMotion();
            }
            break;
        }
        case ViewFlag::Vsync:
            set(vsync_);
            effects.vsyncChanged = true;
            break;
        case ViewFlag::Freeze: {
            const bool was = frozen_;
            if (set(frozen_) && !was) {
                frozenPose_ = viewPose();
                frozenProjection_ = projection_;
            }
            break;
        }
        case ViewFlag::Record: {
            const bool was = recording_;
            if (set(recording_) && !was) {
                recorder_.start();
                player_.reset();
            }
            if (was && !recording_) status_ = "recorded " + std::to_string(recorder_.path().keys.size()) + " keyframes";
            break;
        }
    }
    return std::nullopt;
}

std::optional<std::string> ViewerSession::apply(const ViewerCommand& command) {
    return std::visit(
        Overloaded{
            [&](const cmd::Culler& c) { return setCuller(c.spec); },
            [&](const cmd::Option& c) -> std::optional<std::string> {
                std::string error;
                const auto bit = parseVfcOptions(c.key, kAllVfcOptions, error);
                if (!bit) return error;
                const CullerInfo* culler = findCuller(cullerName_);
                if (!culler || !(culler->options & *bit))
                    return "culler '" + cullerName_ + "' has no option '" + c.key + "'";
                return setCuller(formatCullerSpec(cullerName_, c.on ? options_ | *bit : options_ & ~*bit));
            },
            [&](const cmd::BvKind& c) -> std::optional<std::string> {
                const auto kind = parseVolumeKind(c.kind);
                const CullerInfo* paper = kind ? findPaperCuller(*kind) : nullptr;
                if (!paper) return "no culler of the paper's family tests BV kind '" + c.kind + "'";
                return setCuller(formatCullerSpec(paper->name, options_ & paper->options));
            },
            [&](const cmd::Hierarchy& c) -> std::optional<std::string> {
                if (auto e = missingHierarchy(scene_, c.kind)) return e;
                hierarchyKind_ = c.kind;
                restartMotion();
                return std::nullopt;
            },
            [&](const cmd::Compare& c) { return setCompare(c.spec); },
            [&](const cmd::Occlusion& c) { return setOccluder(c.spec); },
            [&](const cmd::Pose& c) -> std::optional<std::string> {
                applyPose(c.position, c.yawDeg * kRad, c.pitchDeg * kRad);
                return std::nullopt;
            },
            [&](const cmd::Move& c) -> std::optional<std::string> {
                CameraPose p = rig_.pose();
                p.position += c.delta;
                rig_.setPose(p);
                return std::nullopt;
            },
            [&](const cmd::Turn& c) -> std::optional<std::string> {
                const CameraPose p = rig_.pose();
                const YawPitch yp = yawPitchOf(p.orientation);
                applyPose(p.position, yp.yaw + c.yawDeg * kRad, std::clamp(yp.pitch + c.pitchDeg * kRad, -kMaxPitch, kMaxPitch));
                return std::nullopt;
            },
            [&](const cmd::Key& c) -> std::optional<std::string> {
                const KeyBinding* b = findKeyBinding(c.name);
                if (!b) return "unknown key '" + c.name + "'";
                return b->command ? apply(*b->command) : std::nullopt;
            },
            [&](const cmd::RecordStart&) { return setFlag(ViewFlag::Record, true); },
            [&](const cmd::RecordStop& c) -> std::optional<std::string> {
                (void)setFlag(ViewFlag::Record, false);
                return c.file.empty() ? std::nullopt : apply(cmd::SavePath{c.file});
            },
            [&](const cmd::SavePath& c) -> std::optional<std::string> {
                const CameraPath& path = recorder_.path();
                if (auto e = pathError(path)) return "cannot save the camera path to " + c.file + ": " + *e;
                if (auto e = files_.collision("save-path", c.file)) return e;
                if (auto e = prepareOutputFolder(c.file)) return e;
                if (auto e = writeFileAtomically(c.file, formatCameraPath(c.file, path))) return e;
                status_ = "saved " + std::to_string(path.keys.size()) + " keyframes to " + c.file +
                          (isOsgPathName(c.file) && hasFieldOfView(path) ? " (OSG: without the field of view)" : "");
                return std::nullopt;
            },
            [&](const cmd::Play& c) -> std::optional<std::string> {
                CameraPath path = recorder_.path();
                if (!c.file.empty()) {
                    if (auto e = readCameraPath(c.file, path)) return e;
                    files_.addInput("play", c.file);
                }
                if (path.empty()) return std::string("no camera path to play (record one with R)");
                recording_ = false;
                player_.emplace(std::move(path), false);
                paused_ = false;
                return std::nullopt;
            },
            [&](const cmd::Speed& c) -> std::optional<std::string> {
                rig_.fly().setSpeed(c.unitsPerSecond);
                return std::nullopt;
            },
            [&](const cmd::Fov& c) -> std::optional<std::string> {
                if (!(c.degrees > 0.0 && c.degrees < 180.0)) return std::string("fov must be in (0, 180) degrees");
                fovY_ = c.degrees * kRad;
                return std::nullopt;
            },
            [&](const cmd::Near& c) -> std::optional<std::string> {
                if (!(c.distance > 0.0 && c.distance < far_)) return std::string("near must be in (0, far)");
                near_ = c.distance;
                return std::nullopt;
            },
            [&](const cmd::Far& c) -> std::optional<std::string> {
                if (!(c.distance > near_)) return std::string("far must be greater than near");
                far_ = c.distance;
                return std::nullopt;
            },
            [&](const cmd::Screenshot& c) -> std::optional<std::string> {
                if (auto e = files_.collision("screenshot", c.file)) return e;
                effects.screenshots.push_back(c);
                return std::nullopt;
            },
            [&](const cmd::LayoutDump& c) -> std::optional<std::string> {
                if (auto e = files_.collision("ui-layout", c.file)) return e;
                effects.layoutDumps.push_back(c.file);
                return std::nullopt;
            },
            [&](const cmd::Flag& c) { return setFlag(c.flag, c.value); },
            [&](const cmd::Overlay& c) -> std::optional<std::string> {
                overlay_ = c.mode.value_or(static_cast<OverlayMode>((static_cast<int>(overlay_) + 1) % kOverlayModeCount));
                return std::nullopt;
            },
            [&](const cmd::FrameModel&) -> std::optional<std::string> {
                const CullHierarchy& h = hierarchy().bvh;
                if (h.nodeCount() == 0 || h.aabb[0].empty()) return std::nullopt;
                const FramedView v = rig_.frame(glm::dvec3(h.aabb[0].min), glm::dvec3(h.aabb[0].max), fovY_,
                                                projection_.aspect());
                near_ = v.nearDist;
                far_ = v.farDist;
                return std::nullopt;
            },
            [&](const cmd::Home&) -> std::optional<std::string> {
                rig_.reset();
                return std::nullopt;
            },
            [&](const cmd::ToggleNavigation&) -> std::optional<std::string> {
                rig_.toggleMode();
                return std::nullopt;
            },
            [&](const cmd::Resize& c) -> std::optional<std::string> {
                effects.resize = c;
                return std::nullopt;
            },
            [&](const cmd::Submit& c) -> std::optional<std::string> {
                const auto mode = parseSubmitMode(c.mode);
                if (!mode) return "unknown submission '" + c.mode + "' (" + std::string(submitModeChoices()) + ")";
                effects.submit = *mode;
                return std::nullopt;
            },
            [&](const cmd::Open& c) -> std::optional<std::string> {
                if (!loadJob_.start(c.file))
                    return "cannot open " + c.file + ": still loading " + loadJob_.file() + " (one file at a time)";
                loadError_.clear();
                files_.addInput("open", c.file);
                status_ = "loading " + c.file;
                return std::nullopt;
            },
            [&](const cmd::Quit&) -> std::optional<std::string> {
                effects.quit = true;
                return std::nullopt;
            },
        },
        command);
}

}  // namespace vfc
