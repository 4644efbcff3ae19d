#include "core/quaternion.h"

#include <cmath>
#include <stdexcept>

namespace hanim {

glm::dquat quatFromAxisAngle(const glm::dvec3& axis, double angle) {
  if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z) || !std::isfinite(angle))
    throw std::invalid_argument("rotation has a NaN or infinite component");
  const double len = glm::length(axis);
  if (len < 1e-12) {
    if (std::fabs(angle) < 1e-12) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    throw std::invalid_argument("rotation has a zero axis and a non-zero angle");
  }
  const glm::dvec3 u = axis / len;
  const double h = angle * 0.5;
  const double s = std::sin(h);
  return glm::dquat(std::cos(h), u.x * s, u.y * s, u.z * s);
}

glm::quat quatFromAxisAngle(const glm::vec3& axis, float angle) {
  return glm::quat(quatFromAxisAngle(glm::dvec3(axis), double(angle)));
}

AxisAngle toAxisAngle(const glm::dquat& qIn) {
  glm::dquat q = qIn;
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(n > 0.0)) return {};
  q = glm::dquat(q.w / n, q.x / n, q.y / n, q.z / n);
  if (q.w < 0.0) q = -q;
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  AxisAngle r;
  if (s < 1e-15) {
    r.axis = glm::dvec3(1.0, 0.0, 0.0);
    r.angle = 0.0;
    return r;
  }
  r.axis = glm::dvec3(q.x / s, q.y / s, q.z / s);
  r.angle = 2.0 * std::atan2(s, q.w);  // atan2 is accurate near 0 and near pi, unlike acos
  return r;
}

AxisAngle toAxisAngle(const glm::quat& q) { return toAxisAngle(glm::dquat(q)); }

double angleBetween(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat na = glm::normalize(a), nb = glm::normalize(b);
  // 2*atan2(|a^-1 b|_xyz, |w|) is exact at both ends, where 2*acos(|dot|) loses digits near 0.
  const glm::dquat d = glm::conjugate(na) * nb;
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2.0 * std::atan2(s, std::fabs(d.w));
}

float angleBetween(const glm::quat& a, const glm::quat& b) { return float(angleBetween(glm::dquat(a), glm::dquat(b))); }

int makeHemisphereContinuous(std::vector<glm::quat>& keys) {
  int flipped = 0;
  for (size_t i = 1; i < keys.size(); ++i) {
    if (glm::dot(keys[i - 1], keys[i]) < 0.0f) {
      keys[i] = -keys[i];
      ++flipped;
    }
  }
  return flipped;
}

template <class Q, class T>
static Q nlerpT(const Q& a, Q b, T t) {
  if (glm::dot(a, b) < T(0)) b = -b;
  Q r(a.w + (b.w - a.w) * t, a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t);
  return glm::normalize(r);
}

template <class Q, class T>
static Q slerpT(const Q& a, Q b, T t) {
  T d = glm::dot(a, b);
  if (d < T(0)) {
    b = -b;
    d = -d;
  }
  if (d > T(1) - T(1e-8)) return nlerpT(a, b, t);  // angle below ~1e-4 rad: nlerp is exact enough
  const T theta = std::acos(std::min(d, T(1)));
  const T s = std::sin(theta);
  const T wa = std::sin((T(1) - t) * theta) / s;
  const T wb = std::sin(t * theta) / s;
  return glm::normalize(Q(a.w * wa + b.w * wb, a.x * wa + b.x * wb, a.y * wa + b.y * wb, a.z * wa + b.z * wb));
}

glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t) { return nlerpT(a, b, t); }
glm::dquat nlerp(const glm::dquat& a, const glm::dquat& b, double t) { return nlerpT(a, b, t); }
glm::quat slerp(const glm::quat& a, const glm::quat& b, float t) {
  return glm::quat(slerpT(glm::dquat(a), glm::dquat(b), double(t)));
}
glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t) { return slerpT(a, b, t); }

}  // namespace hanim
