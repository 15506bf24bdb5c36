#pragma once
// The HUD drawn with Dear ImGui over the renderer's offscreen colour image, inside the scene's own colour pass:
// the window presents scene and HUD together, and a capture includes the same HUD when --hud asks for it. Works
// without a window too.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "editor/editor.h"
#include "engine/render/renderer.h"
#include "engine/render/submitter.h"
#include "engine/render/vk_handle.h"

struct GLFWwindow;

namespace kf {

class HudOverlay {
 public:
  // `window` may be null (headless): the HUD then takes the target's size and a fixed 1/60 s time step. The
  // font is uploaded through `submitter`. `scene_pass` is the Renderer's colour_pass(), which the HUD draws in.
  HudOverlay(Submitter& submitter, GLFWwindow* window, std::uint32_t image_count, VkRenderPass scene_pass);
  ~HudOverlay();
  HudOverlay(const HudOverlay&) = delete;
  HudOverlay& operator=(const HudOverlay&) = delete;

  // This frame's HUD from the editor's state (status line, timeline, help), for an image of `extent`.
  void build(Editor& editor, VkExtent2D extent);
  // Record it inside the scene's colour pass, after the scene (Renderer::record_colour_pass's `inside`).
  void record(VkCommandBuffer cmd);
  void set_min_image_count(std::uint32_t count);

 private:
  // The ImGui backend's own objects, shut down in its own way: a member of its own so that a constructor that
  // throws after it shuts it down too.
  struct ImGuiSession {
    ImGuiSession(const VulkanContext& ctx, GLFWwindow* window, VkDescriptorPool pool, VkRenderPass pass,
                 std::uint32_t image_count);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
    void start(const VulkanContext& ctx, VkDescriptorPool pool, VkRenderPass pass, std::uint32_t image_count);
    void shut_down();  // undoes as many stages as were reached
    GLFWwindow* window;
    int stage = 0;  // how far it got: 1 context, 2 GLFW backend, 3 Vulkan backend
  };

  VulkanContext& ctx_;
  GLFWwindow* window_;
  OwnedDescriptorPool pool_;
  std::unique_ptr<ImGuiSession> imgui_;
};

}  // namespace kf
