#include "gpu_services.h"

#include "image.h"
#include "render_error.h"

#include <cstdint>

namespace phong {

DrawOptions GpuServices::drawOptionsFor(const ViewportOptions& viewport) {
    return DrawOptions{viewport.lightMarkers, viewport.wireframe, viewport.highlightedLight};
}

ImTextureID GpuServices::thumbnail(const Material& material) {
    try {
        return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(thumbnails_.texture(material)));
    } catch (const RenderError&) {
        return nullptr; // the panel shows a plain swatch instead
    }
}

std::string GpuServices::saveViewportScreenshot(const std::filesystem::path& path, int width, int height) {
    if (!context_) return "no scene attached";
    try {
        Image image;
        // The viewport alone: no panels (it is drawn offscreen) and no light markers, which are
        // handles for editing, not part of the picture. The wireframe overlay is kept: it is.
        ViewportOptions withoutMarkers = context_->viewport;
        withoutMarkers.lightMarkers = false;
        withoutMarkers.highlightedLight = -1;
        renderToImage(renderer_, context_->document.scene(), width, height, 4, drawOptionsFor(withoutMarkers), image);
        writePng(path, image);
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

std::string GpuServices::reloadShaders() {
    try {
        renderer_.reloadShaders();
        return "";
    } catch (const RenderError& e) {
        return e.what();
    }
}

} // namespace phong
