// `random` navigation: a simulated user. Segments of pure rotation, pure translation, combined
// motion and pauses, drawn from a shuffled bag of the four (so every four segments contain each
// kind once), each with its own speed and length; the user stays inside the scene.
#include <algorithm>
#include <array>
#include <numbers>

#include "camera/generator_support.h"
#include "camera/orientation.h"

namespace vfc::gen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class Segment : uint8_t { Rotation, Translation, Combined, Pause };

class SimulatedUser {
public:
    SimulatedUser(const PathRequest& r, const SceneFrame& s, SplitMix64& rng,
                  const CameraPose& start)
        : scene_(s),
          rng_(rng),
          builder_(start, r.frames),
          yaw_(yawPitchOf(start.orientation).yaw),
          walkSpeed_(0.01 * s.length) {}

    CameraPath run() {
        while (!builder_.full()) {
            if (bagLeft_ == 0) refillBag();
            switch (bag_[--bagLeft_]) {
                case Segment::Rotation:
                    rotate();
                    break;
                case Segment::Translation:
                    translate();
                    break;
                case Segment::Combined:
                    walkAndTurn();
                    break;
                case Segment::Pause:
                    builder_.pause(static_cast<int>(rng_.uniform(0.5, 2.0) / kGeneratedFrameTime));
                    break;
            }
        }
        return builder_.take();
    }

private:
    void refillBag() {
        bag_ = {Segment::Rotation, Segment::Translation, Segment::Combined, Segment::Pause};
        for (uint32_t i = 3; i > 0; --i)
            std::swap(bag_[i], bag_[rng_.below(i + 1)]);  // Fisher-Yates
        bagLeft_ = 4;
    }

    // Room along a camera-local direction inside the walking box.
    double room(const glm::dvec3& local) const {
        const CameraPose& p = builder_.pose();
        return roomAlong(p.position, p.orientation * local, scene_.walkMin, scene_.walkMax);
    }

    // The camera-local direction with the most room, preferring `preferred` when it has `needed`.
    glm::dvec3 roomiest(const glm::dvec3& preferred, double needed, bool horizontalOnly) const {
        if (room(preferred) >= needed) return preferred;
        static constexpr std::array<glm::dvec3, 6> kDirs = {
            glm::dvec3(0, 0, -1), glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0),
            glm::dvec3(1, 0, 0),  glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)};
        glm::dvec3 best = preferred;
        for (size_t i = 0; i < (horizontalOnly ? 4u : 6u); ++i)
            if (room(kDirs[i]) > room(best)) best = kDirs[i];
        return best;
    }

    // Turns about the camera's up axis (the user is level between segments, so that is world up),
    // or looks up or down and back.
    void rotate() {
        if (rng_.chance(0.7)) {
            const double angle = rng_.signedUniform(20, 120) * kDeg;
            builder_.rotateLocal(glm::dvec3(0, 1, 0), angle, rng_.uniform(30, 120) * kDeg);
            yaw_ += angle;
        } else {
            const double a = rng_.signedUniform(10, 30) * kDeg;
            builder_.rotateLocal(glm::dvec3(1, 0, 0), a, rng_.uniform(20, 80) * kDeg);
            builder_.rotateLocal(glm::dvec3(1, 0, 0), -a, rng_.uniform(20, 80) * kDeg);
        }
    }

    // Walks forward (mostly), backward, sideways or up and down, without turning.
    void translate() {
        const double speed = walkSpeed_ * rng_.uniform(0.4, 2.5);
        const double wanted = speed * rng_.uniform(1.0, 3.0);
        const double pick = rng_.uniform();
        const glm::dvec3 preferred = pick < 0.5         ? glm::dvec3(0, 0, -1)
                                     : pick < 0.6       ? glm::dvec3(0, 0, 1)
                                     : pick < 0.75      ? glm::dvec3(-1, 0, 0)
                                     : pick < 0.9       ? glm::dvec3(1, 0, 0)
                                     : rng_.chance(0.5) ? glm::dvec3(0, 1, 0)
                                                        : glm::dvec3(0, -1, 0);
        const glm::dvec3 local = roomiest(preferred, wanted, false);
        const double distance = std::min(wanted, 0.9 * room(local));
        // Too little room anywhere (a tiny box): stand still rather than creep by rounding noise.
        if (distance < 1e-6 * scene_.length) return builder_.pause(3);
        builder_.translate(builder_.pose().orientation * local, distance, speed);
    }

    // Walks while turning, toward the middle of the scene when a wall is near: both position and
    // orientation change every step.
    void walkAndTurn() {
        const double speed = walkSpeed_ * rng_.uniform(0.4, 2.0);
        const int frames = static_cast<int>(rng_.uniform(1.5, 3.0) / kGeneratedFrameTime);
        const double wanted = speed * frames * kGeneratedFrameTime;
        const glm::dvec3 local = roomiest(glm::dvec3(0, 0, -1), wanted, true);
        const double distance = std::max(std::min(wanted, 0.8 * room(local)), 1e-3 * scene_.length);
        // Turn toward the scene's middle, so that the curve bends away from the walls.
        const CameraPose& p = builder_.pose();
        const glm::dvec3 toCenter = scene_.center - p.position;
        const glm::dvec3 moving = p.orientation * local;
        const double side =
            moving.z * toCenter.x - moving.x * toCenter.z;  // > 0: centre is to the left
        const double turn =
            (side >= 0 ? 1.0 : -1.0) * rng_.uniform(15, 60) * kDeg * frames * kGeneratedFrameTime;
        const std::vector<double> moves = easedSteps(distance, frames);
        const std::vector<double> turns = easedSteps(turn, frames);
        for (size_t k = 0; k < moves.size() && !builder_.full(); ++k) {
            CameraPose next = builder_.pose();
            yaw_ += turns[k];
            next.orientation = orientationFromYawPitch(yaw_, 0.0);
            next.position = glm::clamp(next.position + next.orientation * local * moves[k],
                                       scene_.min, scene_.max);
            builder_.push(next);
        }
    }

    const SceneFrame& scene_;
    SplitMix64& rng_;
    PathBuilder builder_;
    double yaw_;
    double walkSpeed_;  // units per second at speed factor 1
    std::array<Segment, 4> bag_{};
    uint32_t bagLeft_ = 0;
};

}  // namespace

CameraPath generateRandom(const PathRequest& r) {
    SplitMix64 rng(r.seed ^ 0x72616E646F6Dull);  // "random"
    const SceneFrame s = sceneFrame(r);
    const CameraPose start = standingStart(r, s, rng);
    return SimulatedUser(r, s, rng, start).run();
}

}  // namespace vfc::gen
