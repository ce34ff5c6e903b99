#pragma once
// Comparing a measured BRDF (measured_brdf.h) with Phong's lobes, and fitting them to it, in
// BRDF space under Ngan, Durand and Matusik's error (EGSR 2005): the cosine-weighted L2
// difference over incoming and outgoing directions up to 80 degrees from the normal.
//
// The error of an analytic BRDF f against a measured f_m, per channel c:
//
//   E_c = integral over wi, wo with theta_i, theta_o <= 80 deg of ((f_m,c - f_c) cos theta_i)^2 dwi dwo
//   E   = sqrt(E_r + E_g + E_b)
//
// Integrated over MERL's own bins, in Rusinkiewicz's coordinates, where the measure is
// dwi dwo = 4 cos theta_d dw_h dw_d = 4 cos theta_d sin theta_h sin theta_d dtheta_h dphi_h dtheta_d dphi_d.
// Each of the 90 x 90 x 180 bins (phi_d over [0, pi)) is one sample at its centre (merlBinCentre),
// weighted by that measure integrated exactly over the bin: 2 pi (the isotropic phi_h) times
// (cos a_h - cos b_h) (cos 2a_d - cos 2b_d) pi/180, a and b the bin's edges. The half of the domain
// with phi_d in [pi, 2 pi) is the same pairs with wi and wo swapped (reciprocity), which the weight
// counts by using cos^2 theta_i + cos^2 theta_o in place of cos^2 theta_i. A bin is in the domain
// when both directions at its centre are within 80 degrees of the normal.
//
// The models, energy-normalised as the scene's `normalize_energy` has them (reference.h,
// lobeScale), so their colours are albedos:
//   Phong        f = kd Od / pi + ks Os (n + 2) / (2 pi) max(R.V, 0)^n
//   Blinn-Phong  f = kd Od / pi + ks Os (n + 8) / (8 pi) max(N.H, 0)^n
// Ngan's published parameters (ngan_fits.h) are read with their own lobe scale, (n + 2) / (2 pi).
#include "phong/core/material.h"
#include "phong/core/measured_brdf.h"
#include "phong/core/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace phong {

inline constexpr double kNganMaxAngleDegrees = 80.0;

// One bin of the error's domain: its index in a MerlTable, its weight (the measure above times
// cos^2 theta_i + cos^2 theta_o), and the two cosines the lobes raise to n.
struct BrdfSample {
    std::uint32_t bin = 0;
    double weight = 0.0;
    double NdotH = 0.0, RdotV = 0.0;
};

// The bins of the domain, in MerlBin::index() order (about 0.1 s to build; build once, reuse).
std::vector<BrdfSample> brdfErrorSamples();

// An analytic BRDF of the two lobes: diffuse / pi + specular scale max(cos, 0)^n, cos R.V or N.H.
struct LobeBrdf {
    glm::dvec3 diffuse{0.0};  // albedo of the diffuse lobe (kd Od)
    glm::dvec3 specular{0.0}; // the specular lobe's colour (ks Os)
    double n = 1.0;
    double scale = 0.0;       // the specular lobe's normalisation
    bool halfVector = false;  // N.H (Blinn-Phong) rather than R.V (Phong)

    // Energy-normalised as the scene has it (lobeScale) for `shading` (Phong or Blinn-Phong).
    static LobeBrdf normalised(glm::dvec3 diffuse, glm::dvec3 specular, double n, ShadingModel shading);
    double lobe(const BrdfSample& s) const;
};

// E (above) of `model` against `measured` over `samples`.
double brdfError(const MerlTable& measured, std::span<const BrdfSample> samples, const LobeBrdf& model);

struct MeasuredFit {
    Material material;     // kd Od and ks Os the lobes' albedos, n; ka Oa their directional albedo along the normal (lobe.h)
    LobeBrdf brdf;         // the same, as the error saw it
    double error = 0.0;    // E of the fit
    int evaluations = 0;   // values of n tried
};

// The best Phong or Blinn-Phong (`shading`) under E: at each n the lobes' colours in closed form
// (a bounded least-squares solve per channel, each in [0, 1]), n over [kShininessMin,
// kShininessMax] by the log search the image fit uses. Deterministic.
MeasuredFit fitMeasured(const MerlTable& measured, std::span<const BrdfSample> samples, ShadingModel shading,
                        std::string name = "Measured");

} // namespace phong
