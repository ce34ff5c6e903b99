#include "polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace phong {
namespace {

using Point = TriangulationScratch::Point;

double cross(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool samePoint(Point a, Point b) { return a.x == b.x && a.y == b.y; }

// Strictly inside triangle abc (counter-clockwise), or on its edge ca: the diagonal an ear would
// cut. A point on the polygon's own edges ab and bc does not block the ear.
bool blocksEar(Point p, Point a, Point b, Point c) {
    if (samePoint(p, a) || samePoint(p, b) || samePoint(p, c)) return false; // a repeated vertex
    const double ab = cross(a, b, p), bc = cross(b, c, p), ca = cross(c, a, p);
    if (ab > 0 && bc > 0 && ca > 0) return true;
    if (ab > 0 && bc > 0 && ca == 0) return true; // on the diagonal
    return false;
}

bool segmentsCross(Point a, Point b, Point c, Point d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Proper crossings of two edges that share no vertex: a cheap, exact check for polygons of up to
// kMaxCheckedForCrossing vertices (larger ones are trusted, and fanned only if clipping stalls).
constexpr std::size_t kMaxCheckedForCrossing = 256;
bool crossesItself(const std::vector<Point>& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue; // adjacent through the closing edge
            if (segmentsCross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return true;
        }
    return false;
}

// The same check for larger polygons, over a uniform grid of about n cells: each edge is listed
// in the cells its bounding box covers and only edges sharing a cell are tested, so an ordinary
// polygon costs about n tests. Past a budget of cells listed or pairs tested (edges many times
// longer than the grid's cells, thousands of edges through one cell) the polygon is trusted, as
// before there was this check.
bool crossesItselfLarge(const std::vector<Point>& p) {
    const std::size_t n = p.size();
    double minX = p[0].x, maxX = p[0].x, minY = p[0].y, maxY = p[0].y;
    for (const Point& q : p) minX = std::min(minX, q.x), maxX = std::max(maxX, q.x), minY = std::min(minY, q.y), maxY = std::max(maxY, q.y);
    const std::size_t side = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(n))));
    const double w = (maxX - minX) / static_cast<double>(side), h = (maxY - minY) / static_cast<double>(side);
    if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) return false;
    const auto cell = [&](double v, double lo, double size) {
        return std::min(side - 1, static_cast<std::size_t>(std::max(0.0, (v - lo) / size)));
    };
    const std::size_t budget = 64 * n;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> listed; // (cell, edge)
    for (std::uint32_t e = 0; e < n; ++e) {
        Point a = p[e], b = p[(e + 1) % n];
        if (b.x < a.x) std::swap(a, b);
        // The cells the edge passes through: column by column, the rows its y spans there.
        const std::size_t x0 = cell(a.x, minX, w), x1 = cell(b.x, minX, w);
        for (std::size_t x = x0; x <= x1; ++x) {
            const auto yAt = [&](double px) {
                if (!(b.x > a.x)) return a.y;
                const double t = std::clamp((px - a.x) / (b.x - a.x), 0.0, 1.0);
                return a.y + t * (b.y - a.y);
            };
            const double left = std::max(a.x, minX + static_cast<double>(x) * w);
            const double right = std::min(b.x, minX + static_cast<double>(x + 1) * w);
            const double ya = x == x0 ? a.y : yAt(left), yb = x == x1 ? b.y : yAt(right);
            const std::size_t y0 = cell(std::min(ya, yb), minY, h), y1 = cell(std::max(ya, yb), minY, h);
            if (listed.size() + (y1 - y0 + 1) > budget) return false;
            for (std::size_t y = y0; y <= y1; ++y) listed.emplace_back(static_cast<std::uint32_t>(y * side + x), e);
        }
    }
    std::sort(listed.begin(), listed.end());
    std::size_t tested = 0;
    for (std::size_t begin = 0; begin < listed.size();) {
        std::size_t end = begin;
        while (end < listed.size() && listed[end].first == listed[begin].first) ++end;
        for (std::size_t i = begin; i < end; ++i)
            for (std::size_t j = i + 1; j < end; ++j) {
                const std::uint32_t e = listed[i].second, f = listed[j].second;
                if (f == e + 1 || (e == 0 && f == n - 1)) continue; // neighbours share a vertex
                if (++tested > budget) return false;
                if (segmentsCross(p[e], p[(e + 1) % n], p[f], p[(f + 1) % n])) return true;
            }
        begin = end;
    }
    return false;
}

void fan(std::size_t count, std::vector<std::uint32_t>& triangles) {
    for (std::uint32_t i = 1; i + 1 < count; ++i) triangles.insert(triangles.end(), {0u, i, i + 1});
}

// Reflex vertices bucketed in a uniform grid over the polygon's bounds, so an ear test looks at
// the few near the ear instead of all of them (a 100,000-gon star has 50,000).
class ReflexGrid {
public:
    ReflexGrid(const std::vector<Point>& p, const std::vector<std::uint8_t>& reflex, TriangulationScratch& s)
        : start_(s.gridStart), items_(s.gridItems) {
        std::size_t count = 0;
        minX_ = maxX_ = p[0].x;
        minY_ = maxY_ = p[0].y;
        for (std::size_t i = 0; i < p.size(); ++i) {
            minX_ = std::min(minX_, p[i].x), maxX_ = std::max(maxX_, p[i].x);
            minY_ = std::min(minY_, p[i].y), maxY_ = std::max(maxY_, p[i].y);
            count += reflex[i];
        }
        side_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(count))));
        scaleX_ = maxX_ > minX_ ? static_cast<double>(side_) / (maxX_ - minX_) : 0.0;
        scaleY_ = maxY_ > minY_ ? static_cast<double>(side_) / (maxY_ - minY_) : 0.0;
        start_.assign(side_ * side_ + 1, 0);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (reflex[i]) ++start_[cellOf(p[i]) + 1];
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(count);
        std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (reflex[i]) items_[fill[cellOf(p[i])]++] = static_cast<std::uint32_t>(i);
    }

    template <typename Visit> // bool (std::uint32_t vertex): false stops the search
    void forEachNear(Point a, Point b, Point c, Visit visit) const {
        const std::size_t x0 = column(std::min({a.x, b.x, c.x})), x1 = column(std::max({a.x, b.x, c.x}));
        const std::size_t y0 = row(std::min({a.y, b.y, c.y})), y1 = row(std::max({a.y, b.y, c.y}));
        for (std::size_t y = y0; y <= y1; ++y)
            for (std::size_t x = x0; x <= x1; ++x) {
                const std::size_t cell = y * side_ + x;
                for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k)
                    if (!visit(items_[k])) return;
            }
    }

private:
    std::size_t column(double x) const {
        return std::min(side_ - 1, static_cast<std::size_t>(std::max(0.0, (x - minX_) * scaleX_)));
    }
    std::size_t row(double y) const {
        return std::min(side_ - 1, static_cast<std::size_t>(std::max(0.0, (y - minY_) * scaleY_)));
    }
    std::size_t cellOf(Point p) const { return row(p.y) * side_ + column(p.x); }

    std::vector<std::uint32_t>& start_;
    std::vector<std::uint32_t>& items_;
    double minX_, maxX_, minY_, maxY_, scaleX_ = 0, scaleY_ = 0;
    std::size_t side_ = 1;
};

} // namespace

glm::dvec3 newellNormal(std::span<const glm::dvec3> points) {
    glm::dvec3 n(0.0);
    const glm::dvec3 origin = points[0];
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3 a = points[i] - origin, b = points[(i + 1) % points.size()] - origin;
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return n;
}

Triangulation triangulatePolygon(std::span<const glm::dvec3> points, std::vector<std::uint32_t>& triangles,
                                 TriangulationScratch& s) {
    const std::size_t n = points.size();
    if (n == 3) {
        triangles.insert(triangles.end(), {0u, 1u, 2u});
        return Triangulation::EarClipped;
    }
    // Project onto the plane of the Newell normal, dropping its largest axis, oriented so that the
    // polygon runs counter-clockwise in 2D.
    const glm::dvec3 normal = newellNormal(points);
    const glm::dvec3 a = glm::abs(normal);
    if (!(a.x + a.y + a.z > 0.0)) { // every vertex on one line: no plane, no area to keep
        fan(n, triangles);
        return Triangulation::Fanned;
    }
    const int drop = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    const double flip = normal[drop] < 0.0 ? -1.0 : 1.0;
    s.projected.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 d = points[i] - points[0];
        s.projected[i] = Point{d[u], d[v] * flip};
    }
    const std::vector<Point>& p = s.projected;
    if (n <= kMaxCheckedForCrossing ? crossesItself(p) : crossesItselfLarge(p)) {
        fan(n, triangles);
        return Triangulation::Fanned;
    }

    s.previous.resize(n);
    s.next.resize(n);
    s.reflex.assign(n, 0);
    s.removed.assign(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        s.previous[i] = i == 0 ? static_cast<std::uint32_t>(n - 1) : i - 1;
        s.next[i] = i + 1 == n ? 0u : i + 1;
    }
    const auto isReflex = [&](std::uint32_t i) { return cross(p[s.previous[i]], p[i], p[s.next[i]]) < 0.0; };
    std::size_t reflexLeft = 0;
    for (std::uint32_t i = 0; i < n; ++i) reflexLeft += s.reflex[i] = isReflex(i);
    const ReflexGrid grid(p, s.reflex, s);

    const auto isEar = [&](std::uint32_t i) {
        if (s.reflex[i]) return false;
        if (reflexLeft == 0) return true; // what is left is convex: every corner is an ear
        const std::uint32_t ip = s.previous[i], in = s.next[i];
        bool clear = true;
        grid.forEachNear(p[ip], p[i], p[in], [&](std::uint32_t r) {
            if (s.removed[r] || !s.reflex[r] || r == ip || r == in) return true;
            clear = !blocksEar(p[r], p[ip], p[i], p[in]);
            return clear;
        });
        return clear;
    };

    std::size_t remaining = n;
    std::uint32_t current = 0;
    std::size_t sinceLastEar = 0;
    const std::size_t firstTriangle = triangles.size();
    while (remaining > 3) {
        if (isEar(current)) {
            const std::uint32_t ip = s.previous[current], in = s.next[current];
            triangles.insert(triangles.end(), {ip, current, in});
            s.removed[current] = 1;
            s.next[ip] = in;
            s.previous[in] = ip;
            --remaining;
            // Clipping only ever turns a neighbour from reflex to convex.
            for (const std::uint32_t neighbour : {ip, in})
                if (s.reflex[neighbour] && !(s.reflex[neighbour] = isReflex(neighbour))) --reflexLeft;
            // On to the next corner, not back to the one before: going back would fan ever longer
            // triangles from one vertex, each ear test then scanning a larger part of the grid.
            current = in;
            sinceLastEar = 0;
            continue;
        }
        current = s.next[current];
        if (++sinceLastEar > remaining) { // a whole lap without an ear: not simple after all
            triangles.resize(firstTriangle);
            fan(n, triangles);
            return Triangulation::Fanned;
        }
    }
    triangles.insert(triangles.end(), {s.previous[current], current, s.next[current]});
    return Triangulation::EarClipped;
}

} // namespace phong
