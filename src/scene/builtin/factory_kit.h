#pragma once
// Building blocks shared by the three factory cases: the hall structure and the machines of a
// car plant, each a group of parts. Every function adds one group under `parent`, placed by the
// rigid transform `place` (local +X along the line, +Y up), and returns the group's handle.
// Node and triangle counts depend only on the arguments and the detail level, never on random
// draws, so the cases stay within their target counts for every seed.

#include "scene/builtin/rng.h"
#include "scene/builtin/scene_assembler.h"

namespace vfc {

// How finely round parts are tessellated and whether machines get their small extra parts.
struct KitDetail {
    int round = 12;      // segments of cylinders
    int sphereRings = 6;
    int carStations = 24;  // loft stations along a car body
    int carRing = 12;      // loft segments around a car body
    bool extraParts = false;
};

struct Palette {
    uint32_t concrete, marking, wall, roof, steel, pillar, lamp;
    uint32_t robot, robotDark, tool, conveyor, belt, fence, cabinet, screen;
    uint32_t rackFrame, rackBeam, cardboard, wood, crate;
    uint32_t machine, machineAccent, glass, tyre, forklift;
    uint32_t car[6];
};

class FactoryKit {
public:
    FactoryKit(SceneAssembler& a, const KitDetail& detail);

    SceneAssembler& assembler() { return a_; }
    const Palette& palette() const { return pal_; }
    const KitDetail& detail() const { return detail_; }

    // Hall structure over [x0, x1] of a hall `width` wide (centred on z = 0) and `height` high:
    // floor, aisle markings, roof, side walls (end walls where closeStart/closeEnd), pillars every
    // `bay` metres along both walls, a roof truss and hanging lamps per pillar pair.
    int32_t hallSection(int32_t parent, float x0, float x1, float width, float height, float bay, bool closeStart,
                        bool closeEnd);

    // Six-axis robot arm; `scale` 1 is a 2.5 m reach. The pose comes from `rng`; under --animate
    // every axis swings about it (a joint each).
    int32_t robot(int32_t parent, const glm::mat4& place, float scale, Rng& rng);
    // Belt conveyor of `segments` 3 m sections along +X starting at the origin.
    int32_t conveyor(int32_t parent, const glm::mat4& place, int segments);
    // Car body (lofted shell, glazing); with wheels once it reaches assembly. `motion`, when given,
    // is the joint that moves it (its `transform` is filled in here).
    int32_t car(int32_t parent, const glm::mat4& place, uint32_t paint, bool wheels, const Joint* motion = nullptr);
    // Pallet rack of `bays` x `levels` slots along +X, every slot loaded.
    int32_t rack(int32_t parent, const glm::mat4& place, int bays, int levels, Rng& rng);
    // A forklift; `motion` as for car().
    int32_t forklift(int32_t parent, const glm::mat4& place, const Joint* motion = nullptr);
    int32_t cncMachine(int32_t parent, const glm::mat4& place);
    int32_t lathe(int32_t parent, const glm::mat4& place);
    int32_t press(int32_t parent, const glm::mat4& place);
    int32_t workbench(int32_t parent, const glm::mat4& place);
    int32_t cabinet(int32_t parent, const glm::mat4& place);
    // Safety fence of `panels` 2 m panels along +X.
    int32_t fence(int32_t parent, const glm::mat4& place, int panels);

    // A swing of `amplitude` radians about `rest`, its speed and phase drawn from `key` (never from
    // a scene's generator, so that the scene at rest is the same with and without animation).
    static JointMotion swing(float rest, float amplitude, uint64_t key);

    // Material for a random car paint.
    uint32_t randomPaint(Rng& rng) const { return pal_.car[rng.below(6)]; }

    // Mesh keys carry the detail level so two kits with different detail never share geometry.
    std::string key(std::string_view name, float size = 0.0f) const;

    // A part whose mesh (cached under `meshKey`) is built in the frame of transform `xf`.
    void part(int32_t group, uint32_t xf, const std::string& meshKey, uint32_t material,
              const std::function<void(MeshBuilder&)>& build);

private:
    SceneAssembler& a_;
    KitDetail detail_;
    Palette pal_;
};

// Line layouts built from the kit; each is a group of machines along +X of length `length`.
int32_t addWeldingLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int stations, Rng& rng);
int32_t addAssemblyLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int stations, Rng& rng);
int32_t addStorageLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int racks, Rng& rng);
int32_t addMachiningLine(FactoryKit& kit, int32_t parent, const glm::mat4& place, int machines, Rng& rng);

}  // namespace vfc
