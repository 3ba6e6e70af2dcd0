// The default light rig (rig.hpp).
#include "io/rig.hpp"

#include <glm/glm.hpp>

namespace shade::io {

std::vector<Light> default_rig() {
  Light key = Light::directional(glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f)), glm::vec3(0.65f));
  key.specular = {0.6f, 0.6f, 0.6f, 1.0f};
  key.eye_space = true;
  Light head = Light::directional(glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.45f));
  head.specular = {0.2f, 0.2f, 0.2f, 1.0f};
  head.eye_space = true;
  return {key, head};
}

}  // namespace shade::io
