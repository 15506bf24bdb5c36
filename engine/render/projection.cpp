#include <glm/gtc/matrix_transform.hpp>

#include "engine/math/arcball.h"
#include "engine/render/frame_renderer.h"

namespace kf {

glm::dmat4 projection_matrix(int width, int height) {
  const double fovy = glm::radians(frustum_fovy_degrees(width, height));
  glm::dmat4 p = glm::perspectiveRH_ZO(fovy, static_cast<double>(width) / height, kNearPlane, kFarPlane);
  p[1][1] *= -1.0;  // Vulkan's framebuffer y points down
  return p;
}

}  // namespace kf
