// Triangle order for the vertex cache: a software OpenGL (Mesa llvmpipe) shades a vertex again
// each time it has fallen out of its small cache of recently shaded vertices, so the order the
// triangles of a skin are drawn in decides how often each vertex is skinned and lit. Drawing them
// in random order doubles the render time of three humanoids (bench/README.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hanim::viewer {

/// A cache-friendly order of the triangles `indices` (three vertex indices each, all below
/// `vertexCount`): Tom Forsyth's "Linear-speed vertex cache optimisation" (2006), a greedy walk that
/// takes next the triangle whose vertices are most recently used and have the fewest triangles
/// left, with a 32-entry LRU cache model; when the cache offers no triangle it goes on with the
/// first undrawn one in the given order. Returns a permutation of the triangle numbers
/// 0..indices.size()/3-1 (the given order when an index is not below `vertexCount`).
/// Deterministic; O(triangles × cache size × valence).
std::vector<uint32_t> vertexCacheOrder(const std::vector<uint32_t>& indices, size_t vertexCount);

/// `indices` drawn in vertexCacheOrder() when that misses the cache (averageCacheMissRatio, 32
/// entries) at least 5 % less often than the given order, else as given: a mesh written in a
/// careful order (ring by ring, as the built-in mannequin) keeps it.
std::vector<uint32_t> cacheFriendlyIndices(const std::vector<uint32_t>& indices, size_t vertexCount);

/// Vertices shaded per triangle when `indices` are drawn through a FIFO cache of `cacheSize`
/// vertices (the average cache miss ratio, ACMR; 0.5 is the ideal of a large regular mesh, 3 the
/// worst). For tests and the benchmark's report.
double averageCacheMissRatio(const std::vector<uint32_t>& indices, size_t cacheSize);

}  // namespace hanim::viewer
