// The bounded linear solve and the search over log n both fits use (fit_search.h).
#include "fit_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong::fitting {

double solveBounded(const Normal3& e, const std::array<double, 3>& fallback, std::array<double, 3>& x) {
    double best = std::numeric_limits<double>::infinity();
    std::array<double, 3> bestX = fallback;
    for (int code = 0; code < 27; ++code) {
        int state[3] = {code % 3, (code / 3) % 3, code / 9}; // 0 free, 1 at 0, 2 at 1
        std::array<double, 3> v{};
        int freeIndex[3], n = 0;
        for (int i = 0; i < 3; ++i) {
            if (e.M[i][i] <= 1e-18) state[i] = 3; // unobserved
            if (state[i] == 0) freeIndex[n++] = i;
            v[static_cast<std::size_t>(i)] = state[i] == 2 ? 1.0 : state[i] == 3 ? fallback[static_cast<std::size_t>(i)] : 0.0;
        }
        // Solve the free variables with the others fixed (Gaussian elimination, partial pivoting).
        double A[3][4] = {};
        for (int r = 0; r < n; ++r) {
            const int i = freeIndex[r];
            double rhs = e.b[i];
            for (int j = 0; j < 3; ++j)
                if (state[j] != 0) rhs -= e.M[i][j] * v[static_cast<std::size_t>(j)];
            for (int cIndex = 0; cIndex < n; ++cIndex) A[r][cIndex] = e.M[i][freeIndex[cIndex]];
            A[r][n] = rhs;
        }
        bool singular = false;
        for (int col = 0; col < n && !singular; ++col) {
            int pivot = col;
            for (int r = col + 1; r < n; ++r)
                if (std::abs(A[r][col]) > std::abs(A[pivot][col])) pivot = r;
            if (std::abs(A[pivot][col]) < 1e-14) singular = true;
            for (int k = 0; k <= n && !singular; ++k) std::swap(A[col][k], A[pivot][k]);
            for (int r = 0; r < n && !singular; ++r) {
                if (r == col) continue;
                const double f = A[r][col] / A[col][col];
                for (int k = col; k <= n; ++k) A[r][k] -= f * A[col][k];
            }
        }
        if (singular) continue;
        bool inside = true;
        for (int r = 0; r < n; ++r) {
            const double value = A[r][n] / A[r][r];
            if (value < 0.0 || value > 1.0) inside = false;
            v[static_cast<std::size_t>(freeIndex[r])] = value;
        }
        if (!inside) continue;
        // Residual: tt - 2 x.b + x.M x.
        double residual = e.tt;
        for (int i = 0; i < 3; ++i) {
            residual -= 2.0 * v[static_cast<std::size_t>(i)] * e.b[i];
            for (int j = 0; j < 3; ++j) residual += v[static_cast<std::size_t>(i)] * e.M[i][j] * v[static_cast<std::size_t>(j)];
        }
        if (residual < best) {
            best = residual;
            bestX = v;
        }
    }
    x = bestX;
    return best;
}


LogSearch searchLogScale(double logMin, double logMax, int gridSize, int refinements, const std::function<double(double)>& error,
                         const std::function<bool(int)>& keepGoing) {
    LogSearch s;
    s.bestLog = logMin;
    s.bestError = std::numeric_limits<double>::infinity();
    const auto tried = [&](double logN) {
        ++s.evaluations;
        const double e = error(logN);
        if (e < s.bestError) {
            s.bestError = e;
            s.bestLog = logN;
        }
        return e;
    };
    const auto stop = [&] {
        s.cancelled = keepGoing && !keepGoing(s.evaluations);
        return s.cancelled;
    };

    // 1. The coarse grid, evenly in log n.
    int bestIndex = 0;
    for (int k = 0; k < gridSize; ++k) {
        const double before = s.bestError;
        tried(logMin + (logMax - logMin) * k / (gridSize - 1));
        if (s.bestError < before) bestIndex = k;
        if (stop()) return s;
    }
    // 2. Golden-section search between the best grid value's neighbours.
    const double step = (logMax - logMin) / (gridSize - 1);
    double lo = logMin + step * std::max(0, bestIndex - 1), hi = logMin + step * std::min(gridSize - 1, bestIndex + 1);
    const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = tried(x1), f2 = tried(x2);
    for (int i = 2; i < refinements; ++i) {
        if (stop()) return s;
        if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1;
            x1 = hi - phi * (hi - lo);
            f1 = tried(x1);
        } else {
            lo = x1, x1 = x2, f1 = f2;
            x2 = lo + phi * (hi - lo);
            f2 = tried(x2);
        }
    }
    return s;
}

} // namespace phong::fitting
