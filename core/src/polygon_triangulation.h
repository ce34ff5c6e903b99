#pragma once
// Triangulating one OBJ polygon in its own plane. The plane comes from the Newell normal, and
// coordinates are taken relative to the polygon's first vertex in double, so the result does not
// depend on where the polygon sits (a Meshlab export 8,000 units from the origin) or its size.
//
// A simple polygon of k vertices (convex or concave, with collinear or repeated vertices) gives
// exactly k - 2 triangles whose areas sum to the polygon's, wound as the polygon is. A polygon
// that crosses itself, or one that ear clipping cannot finish, is fanned from its first vertex
// instead (still k - 2 triangles) and reported.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace phong {

enum class Triangulation {
    EarClipped, // the polygon was simple: the triangles cover it exactly
    Fanned,     // it crosses itself (or is degenerate beyond repair): a fan, as a fallback
};

// Appends 3 (k - 2) indices into `points` to `triangles`; `scratch` is reused between calls.
struct TriangulationScratch;
Triangulation triangulatePolygon(std::span<const glm::dvec3> points, std::vector<std::uint32_t>& triangles,
                                 TriangulationScratch& scratch);

// The polygon's Newell normal (not normalised; zero for a degenerate polygon).
glm::dvec3 newellNormal(std::span<const glm::dvec3> points);

struct TriangulationScratch {
    struct Point {
        double x, y;
    };
    std::vector<Point> projected;
    std::vector<std::uint32_t> previous, next;
    std::vector<std::uint8_t> reflex, removed;
    std::vector<std::uint32_t> gridStart, gridItems;
};

} // namespace phong
