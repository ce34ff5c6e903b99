#pragma once
// The deferred path's G-buffer: eye-space normals (RGBA32F, exact) and depth (24-bit, the
// format offscreen targets use, so it can be blitted into them). For a textured scene it also
// holds the maps' values at each pixel (four RGBA16F: Kd and Ns, Ks and Pm, Ka and Pr, Ke) and the texture
// coordinates (RG32F, or RGBA32F for a mesh with a second set: both), and a target the probe alone
// draws the vertex colour into (RGBA16F); an untextured scene draws into the first target alone, as it always did.
// Reallocated only on resize (or the first textured draw).
#include "gl_handle.h"

namespace phong {

class GBuffer {
public:
    // Makes sure the buffers have this size (and the map targets, when `textured`, with room for
    // both sets of texture coordinates when `bothTexCoordSets`); allocates only when that changed.
    void ensureSize(int width, int height, bool textured = false, bool bothTexCoordSets = false);
    // Binds the framebuffer, drawing into the map targets too when `textured`, and into the
    // vertex colours' target too when `withVertexColours` (the probe's one pixel: no frame pays for it).
    void bind(bool textured = false, bool withVertexColours = false) const;
    GLuint framebuffer() const { return framebuffer_.id(); }
    GLuint normals() const { return normals_.id(); }
    GLuint depth() const { return depth_.id(); }
    GLuint diffuseMaps() const { return maps_[0].id(); }
    GLuint specularMaps() const { return maps_[1].id(); }
    GLuint ambientMaps() const { return maps_[2].id(); }
    GLuint texcoords() const { return texcoords_.id(); }
    GLuint emissionMaps() const { return maps_[3].id(); }
    GLuint vertexColours() const { return vertexColours_.id(); }
    // Where gbuffer.frag's outputs go: rgb map_Kd and a map_Ns, map_Ks, map_Ka, texcoords, map_Ke.
    static constexpr GLenum kDiffuseMapAttachment = GL_COLOR_ATTACHMENT1;
    static constexpr GLenum kSpecularMapAttachment = GL_COLOR_ATTACHMENT2;
    static constexpr GLenum kAmbientMapAttachment = GL_COLOR_ATTACHMENT3;
    static constexpr GLenum kTexcoordAttachment = GL_COLOR_ATTACHMENT4;
    static constexpr GLenum kEmissionMapAttachment = GL_COLOR_ATTACHMENT5;
    static constexpr GLenum kVertexColourAttachment = GL_COLOR_ATTACHMENT6; // rgba: the vertex colour

private:
    int width_ = 0, height_ = 0;
    bool textured_ = false;
    bool bothTexCoordSets_ = false;
    gl::Framebuffer framebuffer_;
    gl::Texture normals_;
    gl::Texture depth_;
    gl::Texture maps_[4]; // Kd and Ns, Ks and Pm, Ka and Pr, Ke
    gl::Texture texcoords_;
    gl::Texture vertexColours_;
};

} // namespace phong
