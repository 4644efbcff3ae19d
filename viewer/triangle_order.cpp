#include "viewer/triangle_order.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanim::viewer {

namespace {

constexpr int kCacheSize = 32;
constexpr float kLastTriangleScore = 0.75f;
constexpr float kCacheDecayPower = 1.5f;
constexpr float kValenceBoostScale = 2.0f;
constexpr float kValenceBoostPower = 0.5f;

// Forsyth's vertex score: recently used vertices score high (the last triangle's three a fixed
// 0.75, so that the walk does not simply turn back), and vertices with few triangles left get a
// boost so that the walk finishes them instead of leaving lone triangles behind.
float vertexScore(int cachePosition, uint32_t trianglesLeft) {
  if (trianglesLeft == 0) return -1.0f;
  float score = 0.0f;
  if (cachePosition >= 0) {
    if (cachePosition < 3) {
      score = kLastTriangleScore;
    } else {
      const float scaler = 1.0f / float(kCacheSize - 3);
      score = std::pow(1.0f - float(cachePosition - 3) * scaler, kCacheDecayPower);
    }
  }
  return score + kValenceBoostScale * std::pow(float(trianglesLeft), -kValenceBoostPower);
}

}  // namespace

std::vector<uint32_t> vertexCacheOrder(const std::vector<uint32_t>& indices, size_t vertexCount) {
  const size_t triangles = indices.size() / 3;
  std::vector<uint32_t> order;
  order.reserve(triangles);
  if (triangles == 0) return order;
  if (std::any_of(indices.begin(), indices.begin() + std::ptrdiff_t(triangles * 3),
                  [&](uint32_t v) { return v >= vertexCount; })) {
    for (size_t t = 0; t < triangles; ++t) order.push_back(uint32_t(t));  // not a mesh: as given
    return order;
  }

  // vertex -> its triangles (CSR), and how many of them are not drawn yet
  std::vector<uint32_t> start(vertexCount + 1, 0), left(vertexCount, 0);
  for (size_t k = 0; k < triangles * 3; ++k) ++start[indices[k] + 1];
  for (size_t v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> vertexTriangles(triangles * 3);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < triangles * 3; ++k) vertexTriangles[fill[indices[k]]++] = uint32_t(k / 3);
  }
  for (size_t v = 0; v < vertexCount; ++v) left[v] = start[v + 1] - start[v];

  std::vector<int> cachePos(vertexCount, -1);
  std::vector<float> vScore(vertexCount);
  for (size_t v = 0; v < vertexCount; ++v) vScore[v] = vertexScore(-1, left[v]);
  std::vector<char> drawn(triangles, 0);

  std::vector<uint32_t> cache;  // most recent first, at most kCacheSize + 3 while updating
  cache.reserve(kCacheSize + 3);
  size_t scanFrom = 0;  // no undrawn triangle before this when the cache offers none
  int64_t best = -1;
  for (;;) {
    if (best < 0) {
      // nothing in the cache touches an undrawn triangle: go on with the first undrawn one in
      // the given order (not Forsyth's best-scored one: that full scan would make a mesh of many
      // small pieces quadratic)
      while (scanFrom < triangles && drawn[scanFrom]) ++scanFrom;
      if (scanFrom == triangles) break;
      best = int64_t(scanFrom);
    }
    const size_t t = size_t(best);
    drawn[t] = 1;
    order.push_back(uint32_t(t));
    // the triangle's vertices go to the front of the cache; each has one triangle less
    std::vector<uint32_t> next;
    next.reserve(kCacheSize + 3);
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = indices[3 * t + size_t(c)];
      next.push_back(v);
      --left[v];
      // take t out of v's list of undrawn triangles (swap it past the undrawn part)
      uint32_t* first = &vertexTriangles[start[v]];
      uint32_t* last = first + left[v] + 1;
      std::iter_swap(std::find(first, last, uint32_t(t)), last - 1);
    }
    for (uint32_t v : cache)
      if (v != next[0] && v != next[1] && v != next[2]) next.push_back(v);
    for (size_t i = kCacheSize; i < next.size(); ++i) {  // fell out of the cache
      cachePos[next[i]] = -1;
      vScore[next[i]] = vertexScore(-1, left[next[i]]);
    }
    if (next.size() > size_t(kCacheSize)) next.resize(kCacheSize);
    cache.swap(next);
    for (size_t i = 0; i < cache.size(); ++i) {
      cachePos[cache[i]] = int(i);
      vScore[cache[i]] = vertexScore(int(i), left[cache[i]]);
    }
    // rescore the undrawn triangles of the cached vertices and pick the best of them
    best = -1;
    float bestScore = -std::numeric_limits<float>::max();
    for (uint32_t v : cache)
      for (uint32_t k = start[v]; k < start[v] + left[v]; ++k) {
        const uint32_t u = vertexTriangles[k];
        const float s = vScore[indices[3 * u]] + vScore[indices[3 * u + 1]] + vScore[indices[3 * u + 2]];
        if (s > bestScore) {
          bestScore = s;
          best = int64_t(u);
        }
      }
  }
  return order;
}

std::vector<uint32_t> cacheFriendlyIndices(const std::vector<uint32_t>& indices, size_t vertexCount) {
  const std::vector<uint32_t> order = vertexCacheOrder(indices, vertexCount);
  std::vector<uint32_t> out;
  out.reserve(order.size() * 3);
  for (uint32_t t : order) out.insert(out.end(), indices.begin() + 3 * t, indices.begin() + 3 * t + 3);
  if (averageCacheMissRatio(out, size_t(kCacheSize)) < 0.95 * averageCacheMissRatio(indices, size_t(kCacheSize)))
    return out;
  return {indices.begin(), indices.begin() + std::ptrdiff_t(order.size() * 3)};
}

double averageCacheMissRatio(const std::vector<uint32_t>& indices, size_t cacheSize) {
  const size_t triangles = indices.size() / 3;
  if (triangles == 0 || cacheSize == 0) return 0.0;
  const uint32_t top = *std::max_element(indices.begin(), indices.begin() + std::ptrdiff_t(triangles * 3));
  std::vector<char> cached(size_t(top) + 1, 0);
  std::vector<uint32_t> ring(cacheSize);  // FIFO: the oldest entry is at `next` once full
  size_t next = 0, filled = 0, misses = 0;
  for (size_t k = 0; k < triangles * 3; ++k) {
    const uint32_t v = indices[k];
    if (cached[v]) continue;
    ++misses;
    if (filled == cacheSize)
      cached[ring[next]] = 0;
    else
      ++filled;
    ring[next] = v;
    cached[v] = 1;
    next = (next + 1) % cacheSize;
  }
  return double(misses) / double(triangles);
}

}  // namespace hanim::viewer
