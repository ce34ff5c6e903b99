#pragma once
// An 8-bit RGB image as a GL texture, for panels that show pictures (the Fit panel's reference
// and its difference map). Re-uploaded into the same texture when the size is unchanged.
#include "gl_handle.h"
#include "image.h"

namespace phong {

class ImageTexture {
public:
    void upload(const Image& image);
    GLuint id() const { return texture_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    gl::Texture texture_;
    int width_ = 0, height_ = 0;
};

} // namespace phong
