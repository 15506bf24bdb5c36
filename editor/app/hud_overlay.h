#pragma once
// The HUD drawn with Dear ImGui over the renderer's offscreen colour image, inside the scene's own colour pass:
// the window presents scene and HUD together, and a capture includes the same HUD when --hud asks for it. Works
// without a window too.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "editor/editor.h"
#include "engine/render/panel_fill.h"
#include "engine/render/renderer.h"
#include "engine/render/submitter.h"
#include "engine/render/vk_handle.h"

struct GLFWwindow;

namespace kf {

// A window's size in screen coordinates and its framebuffer's in pixels, as its owner keeps them from GLFW's size
// events (asking GLFW asks the X server and waits for its answer).
struct WindowSizes {
  int width = 0, height = 0, framebuffer_width = 0, framebuffer_height = 0;
};

class HudOverlay {
 public:
  // `window` may be null (headless): the HUD then takes the target's size and a fixed 1/60 s time step. The
  // font is uploaded through `submitter`. `scene_pass` is the Renderer's colour_pass(), which the HUD draws in.
  // With a window, `sizes` are its sizes, kept up to date by its owner, which outlives the HUD.
  HudOverlay(Submitter& submitter, GLFWwindow* window, std::uint32_t image_count, VkRenderPass scene_pass,
             const WindowSizes* sizes = nullptr);
  ~HudOverlay();
  HudOverlay(const HudOverlay&) = delete;
  HudOverlay& operator=(const HudOverlay&) = delete;

  // This frame's HUD from the editor's state (status line, timeline, help), for an image of `extent`.
  void build(Editor& editor, VkExtent2D extent);
  // Record it inside the scene's colour pass, after the scene (Renderer::record_colour_pass's `inside`).
  void record(VkCommandBuffer cmd);
  void set_min_image_count(std::uint32_t count);

  // With a window: where its pointer is (window coordinates) and which buttons went down, from GLFW's events. The
  // HUD asks GLFW for neither, nor for the sizes, each frame (as Dear ImGui's GLFW backend does: on X11 each is a
  // round trip to the server, five a frame, a fifth of the HUD's cost).
  void pointer_moved(double x, double y);
  void pointer_inside(bool inside);
  void pointer_pressed(int button);

 private:
  void window_input();  // this frame's display size, time step and pointer into Dear ImGui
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
  Submitter& submitter_;  // its frames and its font upload go through it; the destructor waits for its fence
  GLFWwindow* window_;
  double pointer_x_ = 0, pointer_y_ = 0;
  bool pointer_inside_ = true;
  bool pressed_[5] = {};  // a press since the last frame, held this frame however short it was
  const WindowSizes* sizes_;
  double time_ = 0;
  OwnedDescriptorPool pool_;
  std::unique_ptr<ImGuiSession> imgui_;
  std::unique_ptr<PanelFill> panel_fill_;  // the status panel's fill (engine/render/panel_fill.h)
  PanelRect panel_;                        // this frame's, from draw_hud
};

}  // namespace kf
