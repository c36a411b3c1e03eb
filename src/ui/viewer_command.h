#pragma once
// What the viewer can be asked to do. Panels, the key map and command scripts all produce these,
// and the viewer applies them at the start of the next frame, so a change made from a panel, a
// key or a script line takes exactly the same path (and a script can test every panel feature).

#include "vfc/scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vfc {

// F2 cycles these (osgviewer's stats overlay).
enum class OverlayMode : uint8_t { Off, Fps, Timings, Counts };
inline constexpr int kOverlayModeCount = 4;

// On/off view settings; a command sets one (value) or toggles it (no value).
enum class ViewFlag : uint8_t { Panels, Help, Bounds, Freeze, Frustum, Vsync, Pause, Record, Cutaway, Animate };

namespace cmd {
struct Culler { std::string spec; };               // NAME[:OPTIONS]
struct Option { std::string key; bool on; };       // "pc", "oct", ... of the current culler
struct BvKind { std::string kind; };               // aabb | obb | sphere (the vfc-* family)
struct Hierarchy { HierarchyKind kind; };
struct Compare { std::string spec; };              // empty: compare off
struct Occlusion { std::string spec; };            // NAME[:OPTION]; empty: the next of the registry's specs
struct Submit { std::string mode; };               // auto | indirect | per-leaf | gpu (docs/drawing.md)
struct Pose { glm::dvec3 position; double yawDeg, pitchDeg; };
struct Move { glm::dvec3 delta; };                 // world space
struct Turn { double yawDeg, pitchDeg; };
struct Key { std::string name; };                  // as if the key were pressed ("F3", "1", ...)
struct RecordStart {};
struct RecordStop { std::string file; };           // empty: keep the path in memory only
struct Play { std::string file; };                 // empty: the last recorded path
struct SavePath { std::string file; };             // the last recorded path, as CSV
struct Speed { double unitsPerSecond; };
struct Fov { double degrees; };
struct Near { double distance; };
struct Far { double distance; };
struct Screenshot { std::string file; bool hud; };  // empty file: vfcview-NNNN.png
struct LayoutDump { std::string file; };           // the frame's UiLayout as text (ui_layout.h)
struct Flag { ViewFlag flag; std::optional<bool> value; };
struct Overlay { std::optional<OverlayMode> mode; };  // no value: next mode
struct FrameModel {};
struct Home {};
struct ToggleNavigation {};
struct Resize { int width, height; };
struct Open { std::string file; };                // a .gltf/.glb path or built-in name, loaded in the background
struct Quit {};
}  // namespace cmd

using ViewerCommand =
    std::variant<cmd::Culler, cmd::Option, cmd::BvKind, cmd::Hierarchy, cmd::Compare, cmd::Occlusion, cmd::Submit, cmd::Pose,
                 cmd::Move, cmd::Turn, cmd::Key, cmd::RecordStart, cmd::RecordStop, cmd::Play, cmd::SavePath, cmd::Speed, cmd::Fov, cmd::Near,
                 cmd::Far, cmd::Screenshot, cmd::LayoutDump, cmd::Flag, cmd::Overlay, cmd::FrameModel, cmd::Home,
                 cmd::ToggleNavigation, cmd::Resize, cmd::Open, cmd::Quit>;

using CommandQueue = std::vector<ViewerCommand>;

}  // namespace vfc
