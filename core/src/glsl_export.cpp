#include "phong/core/glsl_export.h"

#include "phong/core/reference.h"
#include "phong/core/texture_map.h"

#include <cstdio>
#include <sstream>

namespace phong {
namespace {

// A float as GLSL reads it back exactly (9 significant digits), always with a point.
std::string glslFloat(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", static_cast<double>(v));
    std::string s(text);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string glslVec3(glm::vec3 v) { return "vec3(" + glslFloat(v.x) + ", " + glslFloat(v.y) + ", " + glslFloat(v.z) + ")"; }

// Comment text from a name: no line breaks, no "*/" (the name comes from a file).
std::string commentSafe(const std::string& text) {
    std::string s;
    for (const char c : text) s += (c == '\n' || c == '\r' || static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
    for (std::size_t at = s.find("*/"); at != std::string::npos; at = s.find("*/")) s.replace(at, 2, "* /");
    return s;
}

} // namespace

std::string materialToGlsl(const Material& m, const Scene& scene) {
    const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, m.n);
    const bool blinn = scene.shading == ShadingModel::BlinnPhong;
    const bool masked = m.alphaCutoff > 0.0f; // opaque, or (d below the cutoff) not drawn
    std::ostringstream s;
    s << "#version 330 core\n"
      << "// Material \"" << commentSafe(m.name) << "\", exported by phong-editor: equation (7) per fragment,\n"
      << "//   I = ka Oa la + sum_l f_l ( kd Od ld (L.N) + ks Os ls " << (blinn ? "(N.H)^n" : "(R.V)^n") << " )\n"
      << "// with diffuse and specular 0 where L.N <= 0. Unlike the seed's shader: per fragment, not per\n"
      << "// vertex; the normal comes through the normal matrix (the inverse transpose of the model-view,\n"
      << "// w = 0) and is normalized again here; L, V, R and N are all in eye space; the diffuse colour\n"
      << "// is Od (the seed's equation (6) prints Oa); and f_l, each light's attenuation, is applied.\n"
      << "// Inputs: the eye-space position and normal from the vertex stage, the lights in eye space.\n";
    if (m.unlit)
        s << "// Unlit (glTF's KHR_materials_unlit): the colour is kd Od alone, lit by nothing.\n";
    else if (m.Ke != glm::vec3(0.0f))
        s << "// Plus Ke, the emission (this program's extension of equation (7)), added after the lights.\n";
    if (scene.normalizeEnergy && !m.unlit)
        s << "// Energy normalised: kd below is kd / pi and ks is ks " << (blinn ? "(n + 8) / 8pi" : "(n + 2) / 2pi") << ".\n";
    bool anyMap = false;
    for (std::size_t slot = 0; slot < kMapSlotCount; ++slot) {
        const std::optional<TextureMap>& map = m.maps[static_cast<MapSlot>(slot)];
        if (!map) continue;
        if (!anyMap) s << "// Texture maps, not sampled here (the constants are what they multiply):\n";
        anyMap = true;
        s << "//   " << mapSlotInfo(static_cast<MapSlot>(slot)).key << " " << commentSafe(map->path) << "\n";
    }
    s << "\n"
      << "in vec3 vPositionEye; // the fragment's position, eye space\n"
      << "in vec3 vNormalEye;   // the interpolated normal, eye space (need not be unit length)\n"
      << "out vec4 fragColour;\n\n"
      << "const vec3 Oa = " << glslVec3(m.Oa) << "; // ambient colour, linear RGB\n"
      << "const vec3 Od = " << glslVec3(m.Od) << "; // diffuse colour\n"
      << "const vec3 Os = " << glslVec3(m.Os) << "; // specular colour\n"
      << "const float ka = " << glslFloat(m.ka) << ";\n"
      << "const float kd = " << glslFloat(m.kd * scale.diffuse) << ";\n"
      << "const float ks = " << glslFloat(m.ks * scale.specular) << ";\n"
      << "const float n = " << glslFloat(m.n) << "; // shininess\n"
      << "const float d = " << glslFloat(masked ? 1.0f : m.d) << "; // opacity, the output's alpha"
      << (masked ? " (an alpha cutoff: opaque where the material's d reaches it)" : "") << "\n"
      << "const vec3 Ke = " << glslVec3(glm::max(m.Ke, glm::vec3(0.0f))) << "; // emission, lit by nothing\n\n"
      << "const int MAX_LIGHTS = " << kGlslExportMaxLights << ";\n"
      << "uniform int uLightCount;                   // lights used, at most MAX_LIGHTS\n"
      << "uniform vec3 uLightPositionEye[MAX_LIGHTS]; // eye space\n"
      << "uniform vec3 uLd[MAX_LIGHTS];               // diffuse intensity\n"
      << "uniform vec3 uLs[MAX_LIGHTS];               // specular intensity\n"
      << "// f_l = k / max(1, c0 + c1 d + c2 d^2) from (c0, c1, c2, k): (0, 0, 1, 1) is the seed's 1/d^2,\n"
      << "// (0, 0, 0, Fatt) a constant Fatt, (0, 0, 0, 1) none\n"
      << "uniform vec4 uFalloff[MAX_LIGHTS];\n"
      << "uniform vec3 uAmbient;                      // la\n\n";
    if (scene.output == OutputEncoding::Srgb)
        s << "vec3 encodeSrgb(vec3 c) {\n"
          << "    c = clamp(c, 0.0, 1.0);\n"
          << "    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));\n"
          << "}\n\n";
    s << "void main() {\n";
    if (masked && m.d < m.alphaCutoff)
        s << "    discard; // d " << glslFloat(m.d) << " is below the alpha cutoff " << glslFloat(m.alphaCutoff) << ": nothing is drawn\n";
    if (m.unlit) {
        s << "    vec3 colour = " << glslVec3(m.kd * m.Od) << "; // kd Od\n"
          << "    fragColour = vec4(" << (scene.output == OutputEncoding::Srgb ? "encodeSrgb(colour)" : "clamp(colour, 0.0, 1.0)")
          << ", d);\n"
          << "}\n";
        return s.str();
    }
    s << "    vec3 N = normalize(vNormalEye);\n"
      << "    vec3 V = normalize(-vPositionEye); // the eye is at the origin\n"
      << "    if (dot(N, V) < 0.0) N = -N;       // two-sided: an inside face is lit as seen\n"
      << "    vec3 colour = ka * Oa * uAmbient;\n"
      << "    for (int i = 0; i < min(uLightCount, MAX_LIGHTS); ++i) {\n"
      << "        vec3 toLight = uLightPositionEye[i] - vPositionEye;\n"
      << "        float distance = length(toLight);\n"
      << "        vec3 L = toLight / max(distance, 1e-20);\n"
      << "        float NdotL = dot(N, L);\n"
      << "        if (NdotL <= 0.0) continue;\n"
      << "        vec4 c = uFalloff[i];\n"
      << "        float f = c.w / max(1.0, c.x + distance * (c.y + distance * c.z));\n";
    if (blinn)
        s << "        float specularCos = dot(N, normalize(L + V));\n";
    else
        s << "        float specularCos = dot(reflect(-L, N), V);\n";
    s << "        colour += f * (kd * Od * uLd[i] * NdotL + ks * Os * uLs[i] * pow(max(specularCos, 0.0), n));\n"
      << "    }\n"
      << "    colour += Ke;\n"
      << "    fragColour = vec4(" << (scene.output == OutputEncoding::Srgb ? "encodeSrgb(colour)" : "clamp(colour, 0.0, 1.0)")
      << ", d);\n"
      << "}\n";
    return s.str();
}

} // namespace phong
