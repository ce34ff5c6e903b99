#include "fit_job.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace phong {
namespace {

// Black where the fit is exact, then red, yellow and white at 8/255 and over (as the viewport's
// difference view, shaders/difference.frag, with a gain of 32).
void heat(float difference, std::uint8_t* rgb) {
    const float t = std::clamp(difference * 32.0f, 0.0f, 1.0f);
    const float c[3] = {3.0f * t, 3.0f * t - 1.0f, 3.0f * t - 2.0f};
    for (int i = 0; i < 3; ++i) rgb[i] = static_cast<std::uint8_t>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
}

} // namespace

FitJob::~FitJob() {
    cancel_.store(true);
    if (thread_.joinable()) thread_.join();
}

void FitJob::start(const Scene& scene, const Material& startMaterial, std::vector<FitSample> samples,
                   std::vector<std::pair<int, int>> pixels, int width, int height,
                   std::shared_ptr<const EnvironmentLighting> environment) {
    if (thread_.joinable()) thread_.join(); // a finished one, not yet collected: its outcome is dropped
    finished_.store(false);
    cancel_.store(false);
    progress_.store(0.0f);
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        outcome_.reset();
    }
    thread_ = std::thread([this, scene, startMaterial, samples = std::move(samples), pixels = std::move(pixels), width, height,
                           environment = std::move(environment)] {
        Outcome o;
        const auto began = std::chrono::steady_clock::now();
        o.result = fitMaterial(scene, startMaterial, samples, [this](float fraction) {
            progress_.store(fraction);
            return !cancel_.load();
        }, environment.get());
        o.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
        o.difference = Image(width, height);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const FitSample& s = samples[i];
            const glm::vec3 shown = fitPrediction(scene, o.result.material, s, environment.get());
            const glm::vec3 d = glm::abs(shown - s.reference);
            heat(std::max({d.r, d.g, d.b}), o.difference.pixel(pixels[i].first, pixels[i].second));
        }
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            outcome_ = std::move(o);
        }
        finished_.store(true);
    });
}

std::optional<FitJob::Outcome> FitJob::collect() {
    if (!thread_.joinable() || !finished_.load()) return std::nullopt;
    thread_.join();
    const std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Outcome> o = std::move(outcome_);
    outcome_.reset();
    return o;
}

} // namespace phong
