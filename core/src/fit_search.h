#pragma once
// What the two fits share (material_fit.cpp fits an image, measured_fit.cpp a measured BRDF):
// at a fixed n each channel is linear in the combined reflectances, solved in closed form within
// [0, 1], and n itself is searched over log n.
#include <array>
#include <functional>

namespace phong::fitting {

// The weighted normal equations of one channel: M x = b, and the sum of w t^2.
struct Normal3 {
    double M[3][3] = {};
    double b[3] = {};
    double tt = 0.0;
};

// The best x in [0, 1]^3 for M x = b (least squares), trying each variable free, at 0 or at 1;
// variables whose column is empty (nothing observes them) keep `fallback`. Returns the residual.
double solveBounded(const Normal3& e, const std::array<double, 3>& fallback, std::array<double, 3>& x);

// The log n in [logMin, logMax] where `error` is least: a coarse grid of `gridSize` values evenly
// in log n first (so the search does not stop in a local minimum), then golden-section refinement
// between the best grid value's neighbours, `refinements` values in all. `keepGoing` is asked
// after each value; when it says no the search stops with the best so far and `cancelled` set.
// Sequential and deterministic.
struct LogSearch {
    double bestLog = 0.0;
    double bestError = 0.0;
    int evaluations = 0;
    bool cancelled = false;
};
LogSearch searchLogScale(double logMin, double logMax, int gridSize, int refinements, const std::function<double(double)>& error,
                         const std::function<bool(int evaluations)>& keepGoing = {});

} // namespace phong::fitting
