#include "core/transform.h"

namespace hanim {

glm::mat4 toMatrix(const Transform& t) {
  glm::mat4 r = glm::mat4_cast(t.rotation);
  r[0] *= t.scale.x;
  r[1] *= t.scale.y;
  r[2] *= t.scale.z;
  r[3] = glm::vec4(t.translation, 1.0f);
  return r;
}

}  // namespace hanim
