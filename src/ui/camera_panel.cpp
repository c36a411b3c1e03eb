#include "ui/panels.h"

#include "camera/orientation.h"

#include <imgui.h>

#include <cmath>
#include <numbers>

namespace vfc {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void flagBox(const char* label, bool value, ViewFlag flag, CommandQueue& out) {
    bool v = value;
    if (ImGui::Checkbox(label, &v)) out.push_back(cmd::Flag{flag, v});
}

}  // namespace

void drawCameraPanel(const UiModel& m, CommandQueue& out) {
    ImGui::PushID("camera");
    const glm::dvec3 p = m.pose.position;
    const YawPitch yp = yawPitchOf(m.pose.orientation);
    ImGui::Text("pos %.2f %.2f %.2f  yaw %.1f pitch %.1f", p.x, p.y, p.z, yp.yaw * kDeg, yp.pitch * kDeg);
    if (ImGui::Button(m.orbit ? "mode: orbit (Tab)" : "mode: fly (Tab)")) out.push_back(cmd::ToggleNavigation{});
    ImGui::SameLine();
    if (ImGui::Button("frame (F)")) out.push_back(cmd::FrameModel{});
    ImGui::SameLine();
    if (ImGui::Button("home")) out.push_back(cmd::Home{});

    float speed = static_cast<float>(m.speed);
    if (ImGui::SliderFloat("speed", &speed, 0.01f, 1000.0f, "%.2f u/s", ImGuiSliderFlags_Logarithmic))
        out.push_back(cmd::Speed{speed});
    float fov = static_cast<float>(m.fovDeg);
    if (ImGui::SliderFloat("fov", &fov, 10.0f, 120.0f, "%.1f deg")) out.push_back(cmd::Fov{fov});
    float nearDist = static_cast<float>(m.nearDist), farDist = static_cast<float>(m.farDist);
    if (ImGui::InputFloat("near", &nearDist, 0.0f, 0.0f, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue))
        out.push_back(cmd::Near{nearDist});
    if (ImGui::InputFloat("far", &farDist, 0.0f, 0.0f, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue))
        out.push_back(cmd::Far{farDist});

    flagBox("bounds (F3)", m.showBounds, ViewFlag::Bounds, out);
    ImGui::SameLine();
    flagBox("freeze (F4)", m.frozen, ViewFlag::Freeze, out);
    ImGui::SameLine();
    flagBox("frustum (F5)", m.showFrustum, ViewFlag::Frustum, out);
    if (!m.frozen) ImGui::BeginDisabled();
    flagBox("cut-away (C)", m.cutaway, ViewFlag::Cutaway, out);
    if (!m.frozen) ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("while frozen: hide what is above the culling camera's eye, to see from above what it kept");

    ImGui::Separator();
    if (ImGui::Button(m.recording ? "stop recording (R)" : "record (R)"))
        out.push_back(m.recording ? ViewerCommand{cmd::RecordStop{}} : ViewerCommand{cmd::RecordStart{}});
    ImGui::SameLine();
    if (ImGui::Button("play (P)")) out.push_back(cmd::Play{});
    ImGui::SameLine();
    if (ImGui::Button(m.paused ? "resume" : "pause")) out.push_back(cmd::Flag{ViewFlag::Pause, std::nullopt});
    ImGui::Text("recorded %zu keyframes", m.recordedKeys);
    if (m.playing) ImGui::Text("playing %.1f / %.1f s%s", m.playTime, m.playDuration, m.paused ? " (paused)" : "");
    // The file name is the panel's own editing state, not the viewer's.
    static char file[256] = "camera_path.csv";
    ImGui::InputText("file", file, sizeof file);
    if (ImGui::Button("save path as CSV")) out.push_back(cmd::SavePath{file});
    ImGui::SameLine();
    if (ImGui::Button("play file")) out.push_back(cmd::Play{file});
    ImGui::PopID();
}

}  // namespace vfc
