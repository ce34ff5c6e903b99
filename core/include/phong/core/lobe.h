#pragma once
// The material's reflection seen as a function of direction: the lobe in the plane of incidence
// (the Lobe panel, `--headless --lobe`) and the directional albedo (the Material panel's energy
// readout). Ambient is excluded; the light is a unit white light with no attenuation, and the
// lobes are scaled as the scene's energy normalisation says (reference.h, lobeScale).
#include "phong/core/material.h"
#include "phong/core/measured_fit.h"
#include "phong/core/scene.h"

#include <glm/vec3.hpp>
#include <vector>

namespace phong {

// The intensity sent toward the unit direction V for a unit light from the unit direction L, on
// a surface with normal (0, 0, 1): kd Od (L.N) + ks Os max(0, R.V)^n (Phong, Gouraud) or with
// (N.H)^n (Blinn-Phong), 0 where L.N <= 0 or V is below the surface.
glm::vec3 reflectedIntensity(const Material& m, ShadingModel shading, bool normalizeEnergy, glm::vec3 L, glm::vec3 V);

// One point of a lobe: the outgoing angle from N in the plane of incidence, positive on the
// reflection side (the light is at -incidence), and the intensity sent there.
struct LobeSample {
    int thetaDeg;
    glm::vec3 intensity;
};
// theta = -90, -89, ..., 90 for a light at `incidenceDeg` (0 to 90) from the normal.
std::vector<LobeSample> sampleLobe(const Material& m, ShadingModel shading, bool normalizeEnergy, float incidenceDeg);

// A measured BRDF's lobe the same way (measured_brdf.h): f_m(L, V) (L.N) for the unit light, as
// the renderer draws a measured material; the fraction of the light reflected, its directional
// albedo, is measured_brdf.h's directionalAlbedo(table, theta).
std::vector<LobeSample> sampleLobe(const MerlTable& table, float incidenceDeg);

// BRDF Explorer's "image slice" of a BRDF: theta_h across (0 to 90 degrees), theta_d down (0 to
// 90) at phi_d = 90 degrees, `size` x `size` cells at their centres, row-major from the top left;
// f_m read from the table, f from the lobes (measured_fit.h's LobeBrdf), both in 1/sr, 0 where
// a direction is below the surface.
struct BrdfSlice {
    int size = 0;
    std::vector<glm::vec3> measured, fitted;
};
BrdfSlice brdfSlice(const MerlTable& table, const LobeBrdf& fit, int size);

// The fraction of the light arriving from `incidenceDeg` that the material reflects, integrated
// over the hemisphere: (1 / cos theta_i) * integral of I(L, V) cos theta_o dw_o. Diffuse gives
// kd Od pi exactly (pi times what it receives without normalisation: the seed's equation is not
// energy-conserving); the specular integral is taken numerically, in coordinates centred on its
// peak with the substitution s = cos^(n+1), so it is exact to 1e-4 for every n from 1 to 10,000.
glm::vec3 directionalAlbedo(const Material& m, ShadingModel shading, bool normalizeEnergy, float incidenceDeg);

} // namespace phong
