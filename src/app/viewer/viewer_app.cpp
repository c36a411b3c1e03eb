#include "app/viewer/viewer_app.h"
#include "app/cli/command_parser.h"

#include "app/common/atomic_file.h"
#include "app/common/scene_source.h"
#include "app/viewer/frame_log.h"
#include "app/viewer/key_map.h"
#include "app/viewer/line_renderer.h"
#include "app/viewer/screenshot_writer.h"
#include "app/viewer/viewer_script.h"
#include "app/viewer/viewer_session.h"
#include "app/viewer/window_input.h"
#include "gl/gl_loader.h"
#include "gl/glfw_context.h"
#include "gl/render_target.h"
#include "draw/submit_support.h"
#include "gl/renderer.h"
#include "gl/submit_caps.h"
#include "scene/builtin_scenes.h"
#include "ui/panels.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <utility>
#include <glm/gtc/matrix_transform.hpp>

namespace vfc {
namespace {

// The command line's --frames/--screenshot become the script's last steps, so a scripted and a
// plain capture run through one mechanism.
std::optional<std::string> buildScript(const ViewerOptions& o, std::vector<ScriptStep>& steps) {
    if (!o.script.empty())
        if (auto e = readScript(o.script, steps)) return e;
    if (o.frames) {
        const int wait = o.screenshot.empty() ? *o.frames : *o.frames - 1;
        if (wait > 0) steps.push_back({0, std::nullopt, wait});
        if (!o.screenshot.empty()) steps.push_back({0, cmd::Screenshot{o.screenshot, true}, 1});
    }
    return std::nullopt;
}

// ImGui for one GLFW window; the platform and renderer backends are set up and torn down
// together (Dear ImGui's convention: Init/NewFrame/Shutdown per backend).
class ImGuiLayer {
public:
    explicit ImGuiLayer(GLFWwindow* w) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // no imgui.ini: every run (and every test screenshot) starts the same
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(w, true);  // chains to the callbacks already installed
        ImGui_ImplOpenGL3_Init("#version 330");
    }
    ~ImGuiLayer() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    void begin() {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
    }
    void end() {
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
};

std::string windowTitle(const Scene& s) { return "vfcview - " + s.name; }

// Width / height of the part of the window the scene is drawn in (beside the side bar while the
// panels show; 1 while the window has no size, e.g. minimized): what a default view is framed for.
double sceneAspect(GLFWwindow* w, const ViewerSession& session) {
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(w, &fbw, &fbh);
    return fbw > 0 && fbh > 0 ? session.sceneViewport(fbw, fbh).aspect() : 1.0;
}

struct PendingShot {
    cmd::Screenshot shot;
    std::string where;  // script location, for error messages
    bool fatal;         // from a script or the command line: a failure ends the run
};

struct PendingLayout {
    std::string file, where;
    bool fatal;
};

// The frame's layout in framebuffer pixels, origin top left: the panels' rectangles plus the
// window and the scene viewport (which GL counts from the bottom).
UiLayout frameLayout(const UiLayout& panels, int fbw, int fbh, const SceneViewport& view) {
    UiLayout out;
    out.add({"window", 0, 0, fbw, fbh, std::nullopt});
    out.add({"scene", view.x, fbh - view.y - view.height, view.width, view.height, std::nullopt});
    for (const UiRect& r : panels.rects) out.add(r);
    return out;
}

}  // namespace

int runViewer(const ViewerOptions& o) {
    auto fail = [](const std::string& why) {
        std::fprintf(stderr, "vfcview: %s\n", cli::oneLine(why).c_str());
        return 2;
    };
    std::vector<ScriptStep> steps;
    if (auto e = buildScript(o, steps)) return fail(*e);
    ScriptRunner script(o.script, std::move(steps));

    Scene scene;
    std::vector<std::string> warnings;
    const std::string sceneName = o.scene.empty() ? std::string(kDefaultSceneName) : o.scene;
    if (auto e = loadCliScene(sceneName, scene, warnings)) return fail(*e);
    if (auto e = missingHierarchy(scene, o.hierarchy)) return fail(*e);
    cli::warn("vfcview", warnings);

    std::string error;
    auto window = GlfwWindowContext::create(o.width, o.height, windowTitle(scene), !o.hidden, error);
    if (!window) return fail(error);
    GLFWwindow* win = window->window();

    ViewerSession session;
    if (!session.init(std::move(scene), o, sceneAspect(win, session), error)) return fail(error);
    Renderer renderer;
    if (!renderer.init(session.scene(), o.submit, error)) return fail(error);
    const bool seeded = depthSeedWanted(o.depthSeed);
    session.setSubmitMode(renderer.submitMode());
    LineRenderer lines;
    // The scene view is drawn at the origin of a target of its own and copied into the window
    // beside the side bar: every pass of a frame, the occluders' depth pass included, then
    // rasterizes through the same viewport transform (docs/occlusion.md, "Why it is exact").
    RenderTarget sceneTarget;
    int targetWidth = 0, targetHeight = 0;  // the size sceneTarget was last made for
    // A blit into a multisampled window needs the same formats on both sides: such a window (a
    // driver's forced antialiasing) gets the scene drawn into it directly.
    GLint windowSampleBuffers = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &windowSampleBuffers);
    bool offscreenAllowed = windowSampleBuffers == 0;
    bool blitChecked = false;  // whether a copy into the window has been seen to work
    if (!lines.init(error)) return fail(error);

    int rc = 0;
    {
        WindowInput input(win);
        ImGuiLayer imgui(win);
        glfwSwapInterval(session.vsync() ? 1 : 0);
        FrameLog log;
        CommandQueue uiCommands;
        std::vector<PendingShot> shots;
        std::vector<PendingLayout> layouts;
        std::vector<LineVertex> lineVertices;
        double last = glfwGetTime();
        int frame = 0;
        bool quit = false;
        // The submission asked for (the command line's, then the latest switch): a scene opened
        // later is uploaded for it too.
        SubmitMode askedSubmit = o.submit;
        // Re-uploads the scene for another submission. A refusal (indirect on a context without
        // GL 4.3) keeps the current one: a status line, or for a script an error naming the line.
        auto switchSubmission = [&](SubmitMode mode, const std::string& where, bool fatal) {
            const SubmitMode current = renderer.submitMode();
            // A refusal is known before anything is uploaded; the current mode needs no upload.
            const auto resolved = resolveSubmitMode(mode, currentIndirectSupport(), session.scene(), error);
            if (resolved && *resolved == current) {
                askedSubmit = mode;
                return;
            }
            if (!resolved || !renderer.init(session.scene(), mode, error)) {
                const std::string why = error;
                if (!renderer.init(session.scene(), current, error)) {
                    rc = fail(error);
                    quit = true;
                } else if (fatal) {
                    rc = fail(where + why);
                    quit = true;
                } else {
                    session.setStatus(why);
                }
                return;
            }
            askedSubmit = mode;
            session.submissionChanged(renderer.submitMode());
            session.setStatus("submission: " + std::string(submitModeName(renderer.submitMode())));
        };
        // Applies a command; window effects are taken at once so their origin is known.
        auto run = [&](const ViewerCommand& c, const std::string& where, bool fatal) {
            if (auto e = session.apply(c)) {
                if (fatal) {
                    rc = fail(where + *e);
                    quit = true;
                } else {
                    session.setStatus(*e);
                }
            }
            for (auto& s : session.effects.screenshots) shots.push_back({std::move(s), where, fatal});
            session.effects.screenshots.clear();
            for (auto& f : session.effects.layoutDumps) layouts.push_back({std::move(f), where, fatal});
            session.effects.layoutDumps.clear();
            if (const auto mode = std::exchange(session.effects.submit, std::nullopt)) switchSubmission(*mode, where, fatal);
        };
        // A failed output file ends a script's run and is a status line for a key or a panel.
        auto report = [&](const std::optional<std::string>& e, const std::string& where, bool fatal,
                          const std::string& done) {
            if (!e) {
                session.setStatus(done);
            } else if (fatal) {
                rc = fail(where + *e);
                quit = true;
            } else {
                session.setStatus(*e);
            }
        };
        // A finished background load: the new scene goes to the GPU and replaces the old one, or
        // the failure is reported (one line on stderr, the panel and the load notice) and the old
        // scene stays. A failed open is no script error: the run goes on (exit code 0).
        auto finishLoad = [&](SceneLoadResult r) {
            cli::warn("vfcview", r.warnings);
            auto refuse = [&](const std::string& why) {
                std::fprintf(stderr, "vfcview: %s (the current scene is kept)\n", cli::oneLine(why).c_str());
                session.loadFailed(why);
            };
            if (r.error) return refuse(*r.error);
            const double aspect = sceneAspect(win, session);
            Scene old = session.replaceScene(std::move(r.scene), aspect);
            if (!renderer.init(session.scene(), askedSubmit, error)) {
                // The scene was validated off-thread, so only the GL upload itself failed.
                const std::string why = r.file + ": " + error;
                (void)session.replaceScene(std::move(old), aspect);
                if (!renderer.init(session.scene(), askedSubmit, error)) {
                    rc = fail(error);
                    quit = true;
                }
                return refuse(why);
            }
            session.setSubmitMode(renderer.submitMode());
            glfwSetWindowTitle(win, windowTitle(session.scene()).c_str());
            std::fprintf(stderr, "vfcview: opened %s (%llu triangles) in %.2f s\n", cli::oneLine(r.file).c_str(),
                         static_cast<unsigned long long>(session.scene().triangleCount), r.seconds);
        };

        while (!quit && !glfwWindowShouldClose(win)) {
            glfwPollEvents();
            const double now = glfwGetTime();
            const double dt = now - last;
            last = now;

            if (auto loaded = session.takeFinishedLoad()) finishLoad(std::move(*loaded));
            if (quit) break;
            // Commands: the script's, then keys, then dropped files, then what the panels asked
            // for last frame.
            const auto due = script.nextFrame(session.loading());
            for (const ScriptStep* s : due) {
                run(*s->command, script.where(*s), true);
                if (quit) break;
            }
            if (quit || (script.active() && due.empty() && script.finished())) break;
            const ImGuiIO& io = ImGui::GetIO();
            for (const auto& k : input.takeKeyPresses(io.WantCaptureKeyboard))
                if (const KeyBinding* b = bindingForKey(k.key, k.ctrl); b && b->command) run(*b->command, "", false);
            // A drop is the Scene panel's Open (only the first of several files: one load at a time).
            // (A real drop cannot be simulated under Xvfb; the script's `open` tests this path.)
            if (const auto dropped = input.takeDroppedFiles(); !dropped.empty())
                run(cmd::Open{dropped.front()}, "", false);
            for (const auto& c : uiCommands) run(c, "", false);
            uiCommands.clear();
            if (session.effects.resize) {
                glfwSetWindowSize(win, session.effects.resize->width, session.effects.resize->height);
                session.effects.resize.reset();
            }
            if (session.effects.vsyncChanged) glfwSwapInterval(session.vsync() ? 1 : 0);
            session.effects.vsyncChanged = false;
            if (session.effects.quit) break;

            int fbw = 0, fbh = 0;
            glfwGetFramebufferSize(win, &fbw, &fbh);
            if (fbw <= 0 || fbh <= 0) {
                // Minimized: nothing to draw into; wait for the window instead of spinning. The
                // camera waits too, so a path stepped one keyframe per frame skips none.
                glfwWaitEventsTimeout(0.1);
                continue;
            }
            if (std::exchange(session.effects.motionRestarted, false)) renderer.motionReset();
            session.update(input.poll(dt, io.WantCaptureMouse, io.WantCaptureKeyboard), now);
            const SceneViewport view = session.sceneViewport(fbw, fbh);
            const double cullStart = glfwGetTime();
            const bool culled = session.cull(view.aspect(), error);
            if (!culled) session.setStatus(error);
            // What moved this frame, for every pass that draws (the occluder's depth pass too).
            if (const SceneMotion* m = session.motion())
                renderer.objectsMoved(session.hierarchy(), m->transforms(), m->movedTransforms(), m->changedNodes());
            const double cullMs = (glfwGetTime() - cullStart) * 1000.0;
            // Before the frame's own framebuffer state is set: the occluder draws into its own
            // buffers and restores the framebuffer state (gl/depth_pass.h says which); the
            // renderer binds its own program. A failure draws the culled set.
            const double occlusionStart = glfwGetTime();
            if (culled && !session.occlude(renderer.gpu(), view.width, view.height, error)) session.setStatus(error);
            const double occlusionMs = (glfwGetTime() - occlusionStart) * 1000.0;

            // (Re)made when the view's size changes; a size that failed is not tried again, and its
            // frames are drawn into the window at the side bar's offset.
            if (offscreenAllowed && (view.width != targetWidth || view.height != targetHeight)) {
                targetWidth = view.width;
                targetHeight = view.height;
                if (!sceneTarget.create(view.width, view.height, error))
                    session.setStatus("scene view drawn without its own target: " + error);
            }
            const bool offscreen = offscreenAllowed && sceneTarget.framebuffer() != 0;
            if (offscreen) {
                sceneTarget.bind();
            } else {
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                glViewport(view.x, view.y, view.width, view.height);
            }
            DrawCounters counters;
            const CameraPose pose = session.viewPose();
            renderer.setClipPlane(session.cutawayPlane());
            renderer.draw(session.hierarchy(), session.drawn(), pose, session.viewProjection(), counters,
                          seeded ? session.depthSeed() : nullptr);
            lineVertices.clear();
            if (session.showBounds()) {
                appendVerdictBoxes(session.hierarchy().bvh, session.verdicts(), 64, lineVertices);
                // After the verdicts, so an occluded leaf's box shows the stage that removed it.
                appendOccludedLeafBoxes(session.hierarchy().bvh, session.visible(), session.drawn(), lineVertices);
            }
            if (session.showFrustum()) appendFrustumLines(session.cullFrustum(), glm::vec4(1, 1, 1, 1), lineVertices);
            lines.draw(lineVertices, glm::mat4(session.viewProjection().matrix() * pose.viewMatrix()));
            if (offscreen) {
                // The whole window in the renderer's clear colour (the side bar's columns show it),
                // then the scene view copied pixel for pixel.
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                glViewport(0, 0, fbw, fbh);
                glClear(GL_COLOR_BUFFER_BIT);
                glBindFramebuffer(GL_READ_FRAMEBUFFER, sceneTarget.framebuffer());
                if (!blitChecked) for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}
                glBlitFramebuffer(0, 0, view.width, view.height, view.x, view.y, view.x + view.width,
                                  view.y + view.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                // A window that cannot take the copy (one a driver multisamples without saying so)
                // gets its scene view drawn into it directly from the next frame on.
                if (!blitChecked && glGetError() != GL_NO_ERROR) {
                    offscreenAllowed = false;
                    session.setStatus("the window cannot take a copy of the scene view: drawn into it directly");
                }
                blitChecked = true;
            }

            // Screenshots without overlays are read before the HUD is drawn over the frame.
            glReadBuffer(GL_BACK);
            auto capture = [&](bool hud) {
                for (auto it = shots.begin(); it != shots.end();) {
                    if (it->shot.hud != hud) {
                        ++it;
                        continue;
                    }
                    std::string written;
                    const auto e = writeScreenshot(it->shot.file, fbw, fbh, written);
                    report(e, it->where, it->fatal, "screenshot written to " + written);
                    it = shots.erase(it);
                }
            };
            capture(false);

            const double uiStart = glfwGetTime();
            imgui.begin();
            UiModel model;
            UiLayout panelLayout;
            session.fillModel(model);
            model.gpuTimerAvailable = renderer.gpuTimingAvailable();
            model.layout = &panelLayout;
            if (session.showPanels()) {
                drawSidebar(model, uiCommands);
                drawStatsOverlay(model);
                if (session.showHelp()) drawHelpOverlay(model, uiCommands);
            }
            drawLoadNotice(model);
            imgui.end();
            const double uiMs = (glfwGetTime() - uiStart) * 1000.0;
            // The scene viewport follows a dragged side bar from the next frame on.
            if (const UiRect* bar = panelLayout.find("sidebar")) session.setSidebarWidth(bar->x + bar->w);
            capture(true);
            for (const PendingLayout& l : layouts) {
                const std::string text = formatUiLayout(frameLayout(panelLayout, fbw, fbh, view));
                auto e = prepareOutputFolder(l.file);
                if (!e) e = writeFileAtomically(l.file, text);
                report(e, l.where, l.fatal, "layout written to " + l.file);
            }
            layouts.clear();
            const double swapStart = glfwGetTime();
            window->swapBuffers();
            const double swapMs = (glfwGetTime() - swapStart) * 1000.0;

            // Frame time: from this frame's start to after its swap (software GL finishes the frame there).
            const double frameMs = (glfwGetTime() - now) * 1000.0;
            const std::optional<double> gpuMs = renderer.gpuMs(false);
            // gpu: the compute passes' counts, read back after the swap, outside the frame time.
            renderer.readGpuCounters(counters);
            session.recordFrameTimes(frameMs, gpuMs, counters);
            session.recordStageTimes({frameMs, cullMs, occlusionMs, counters.submitMs, uiMs, swapMs, gpuMs});
            if (!o.timings.empty()) {
                log.add(FrameLogRow{frame, session.cullerSpec(), session.occluderSpec(), session.cullPose(),
                                    session.stats(), session.occlusionStats(), frameMs, counters,
                                    session.refitMicros()});
                // The compared culler's row, like a headless capture's row per culler (it draws
                // nothing, and no occlusion stage runs behind it).
                if (!session.compareSpec().empty())
                    log.add(FrameLogRow{frame, session.compareSpec(), "none", session.cullPose(),
                                        session.compareStats(), OcclusionStats{}, frameMs, DrawCounters{},
                                        session.refitMicros()});
            }
            ++frame;
        }
        if (!o.timings.empty())
            if (auto e = log.write(o.timings)) rc = fail(*e);
    }
    return rc;
}

}  // namespace vfc
