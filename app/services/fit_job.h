#pragma once
// The window's material fit, off the UI thread: the surfaces are read on the GL thread first
// (PhongRenderer::readSurfaces), then fitMaterial runs on a worker with the samples, a copy of
// the scene and the start material, reporting its progress and stopping when cancelled. The
// worker touches nothing but what it was given, so the UI keeps drawing (and editing) meanwhile.
#include "image.h"

#include "phong/core/material_fit.h"

#include <atomic>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace phong {

class FitJob {
public:
    struct Outcome {
        FitResult result;
        double ms = 0.0;
        Image difference; // the fitted material's largest channel error per pixel, as a heat map
    };

    ~FitJob();
    // `pixels` are each sample's image position (column, row from the top) in a width x height
    // image; `environment` the scene's as the renderer draws it (null without one).
    void start(const Scene& scene, const Material& startMaterial, std::vector<FitSample> samples,
               std::vector<std::pair<int, int>> pixels, int width, int height,
               std::shared_ptr<const EnvironmentLighting> environment = nullptr);
    bool running() const { return thread_.joinable() && !finished_.load(); }
    float progress() const { return progress_.load(); }
    void cancel() { cancel_.store(true); }
    // The outcome once the worker has finished (the thread joined), once; nullopt before.
    std::optional<Outcome> collect();

private:
    std::thread thread_;
    std::atomic<bool> finished_{false}, cancel_{false};
    std::atomic<float> progress_{0.0f};
    std::mutex mutex_;
    std::optional<Outcome> outcome_;
};

} // namespace phong
