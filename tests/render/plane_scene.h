#pragma once
// The scene the render tests compare with the reference pixel by pixel: the plane primitive seen
// close up from just off its axis, lit by two point lights near it (one close, one to the side,
// bluish) and a warm ambient; its material a bluish grey with a highlight. Each test changes what
// it is about (a map, the material's colours, a light more) on its own copy.
#include "phong/core/scene.h"

namespace phong::test {

inline Scene litPlaneScene() {
    Scene s;
    s.model.primitive = Primitive::Plane;
    s.camera = Camera{{0.1f, -0.05f, 1.6f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 70.0f, 0.1f, 10.0f};
    s.material() = Material{"Test", {0.9f, 0.9f, 1.0f}, {0.2f, 0.6f, 0.9f}, {1.0f, 0.9f, 0.8f}, 0.3f, 0.7f, 0.6f, 24.0f, 1.0f, {}, {}};
    s.ambient = {0.3f, 0.25f, 0.2f};
    s.lights = {Light{"near", {0.25f, 0.2f, 0.45f}, {0.9f, 0.8f, 0.7f}, {1.0f, 1.0f, 1.0f}, true},
                Light{"side", {-0.8f, -0.3f, 0.3f}, {0.3f, 0.3f, 0.5f}, {0.4f, 0.4f, 0.6f}, true}};
    return s;
}

} // namespace phong::test
