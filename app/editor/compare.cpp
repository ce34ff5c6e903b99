#include "compare.h"

#include "phong/core/command.h"

namespace phong {
namespace {

// What A keeps of its own; everything else is the current scene's.
void copyMaterialSide(const Scene& from, Scene& to) {
    to.materials = from.materials;
    to.assign = from.assign;
    to.shading = from.shading;
    to.normalizeEnergy = from.normalizeEnergy;
    to.model.useMtl = from.model.useMtl;
}

} // namespace

void holdAsA(EditorContext& c) {
    c.compare.held = c.document.scene();
    c.compare.holding = true;
}

void swapAB(EditorContext& c) {
    if (!c.compare.holding) return;
    const Scene current = c.document.scene();
    Scene swapped = current;
    copyMaterialSide(c.compare.held, swapped);
    std::vector<std::unique_ptr<Command>> edits = sceneDifference(current, swapped);
    if (!edits.empty() && !c.execute(std::make_unique<CompositeCommand>("Swap A and B", std::move(edits)))) return;
    copyMaterialSide(current, c.compare.held);
}

void stopComparing(EditorContext& c) {
    c.compare.holding = false;
    c.compare.difference = false;
}

void syncCompare(EditorContext& c) {
    if (!c.compare.holding) return;
    const Scene& current = c.document.scene();
    Scene& a = c.compare.held;
    const bool useMtl = a.model.useMtl;
    a.model = current.model;
    a.model.useMtl = useMtl;
    a.transform = current.transform;
    a.camera = current.camera;
    a.ambient = current.ambient;
    a.attenuation = current.attenuation;
    a.lights = current.lights;
    a.view = current.view;
    a.output = current.output;
    a.background = current.background;
}

} // namespace phong
