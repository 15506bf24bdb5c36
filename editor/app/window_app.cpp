#include "editor/app/window_app.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "editor/app/hud_overlay.h"
#include "editor/app/presenter.h"
#include "editor/app/renderdoc_hook.h"
#include "editor/app/session_end.h"
#include "editor/editor.h"
#include "editor/script_runner.h"
#include "engine/cli/exit_status.h"
#include "engine/render/commands.h"
#include "engine/render/offscreen.h"
#include "engine/render/submitter.h"
#include "engine/render/vk_check.h"
#include "engine/runtime/playback_clock.h"

namespace kf {

namespace {

class WindowApp;
WindowApp* app_of(GLFWwindow* w) { return static_cast<WindowApp*>(glfwGetWindowUserPointer(w)); }

// Everything the window owns, set up as a list of named steps; the members go in reverse, the device first
// waited for. The context outlives the rest so that run() can still read its validation counts.
class WindowApp {
 public:
  explicit WindowApp(const WindowOptions& options) : options_(options) {}
  ~WindowApp() { (void)shutdown(); }
  int run();

  // GLFW callbacks land here.
  void on_char(unsigned int codepoint);
  void on_key(int key, int action, int mods);
  void on_mouse_button(int button, int action, int mods);
  void on_wheel(double notches);
  double wheel_ = 0;  // notches not yet handed on
  void on_cursor(double x, double y);
  void on_cursor_enter(bool inside);
  void on_close();
  void pointer_to_hud();  // where the pointer is, asked of GLFW once (then the cursor's events say it)

 private:
  void init_window();
  void init_vulkan();
  void init_editor();
  void init_hud();
  void install_callbacks();
  VkResult shutdown();  // what waiting for the device returned

  bool sync_size();  // false while minimised
  void advance_clock();
  void autosave_when_due();
  void draw_frame();
  void pace_frame();
  void resize_presenter();

  int to_pixels_x(double x) const;
  int to_pixels_y(double y) const;

  WindowOptions options_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<VulkanContext> ctx_;
  std::unique_ptr<WindowPresenter> presenter_;
  std::unique_ptr<Submitter> submitter_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<OffscreenRenderer> offscreen_;
  std::unique_ptr<Editor> editor_;
  std::unique_ptr<HudOverlay> hud_;
  RenderDocHook renderdoc_;
  bool presenter_stale_ = false;
  // Kept from GLFW's size events: asking GLFW for them would ask the X server several times a frame.
  WindowSizes sizes_;
  std::chrono::steady_clock::time_point last_time_;
  std::chrono::steady_clock::time_point next_frame_;
  std::chrono::steady_clock::time_point last_autosave_;
  double accumulator_ = 0.0;
};

void WindowApp::init_window() {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  const std::string title = "Keyframer - " + options_.animation_path;
  window_ = glfwCreateWindow(options_.width, options_.height, title.c_str(), nullptr, nullptr);
  if (!window_) throw NoVulkanDevice("cannot create a window");
  glfwSetWindowUserPointer(window_, this);
  glfwGetWindowSize(window_, &sizes_.width, &sizes_.height);
  glfwGetFramebufferSize(window_, &sizes_.framebuffer_width, &sizes_.framebuffer_height);
}

void WindowApp::init_vulkan() {
  std::uint32_t n = 0;
  const char** required = glfwGetRequiredInstanceExtensions(&n);
  if (!required) {
    throw NoVulkanDevice(
        "GLFW finds no Vulkan window-system support; for software rendering install Debian's mesa-vulkan-drivers");
  }
  ContextOptions o;
  o.validate = options_.validate;
  o.device = options_.device;
  o.instance_extensions.assign(required, required + n);
  o.want_swapchain = true;
  ctx_ = std::make_unique<VulkanContext>(o);
  try {
    presenter_ =
        make_presenter(options_.present, *ctx_, window_, renderdoc_.attached() || layers_requested_by_environment());
  } catch (const PresenterUnavailable& e) {
    throw NoVulkanDevice(std::string("--present ") + present_mode_name(options_.present) + ": " + e.what());
  }
  submitter_ = std::make_unique<Submitter>(*ctx_);
  renderer_ = std::make_unique<Renderer>(*submitter_, presenter_->frame_format());
  presenter_->use_renderer(*renderer_);
  offscreen_ = std::make_unique<OffscreenRenderer>(*renderer_, *submitter_, presenter_->extent());
}

void WindowApp::init_editor() {
  EditorOptions o;
  o.animation_path = options_.animation_path;
  o.scene_path = options_.scene_path;
  o.width = static_cast<int>(offscreen_->extent().width);
  o.height = static_cast<int>(offscreen_->extent().height);
  editor_ = std::make_unique<Editor>(o, std::cout, offscreen_.get());
  editor_->start(options_.load, options_.recover);
  editor_->set_frame_capture([this] { return renderdoc_.trigger(); });
}

void WindowApp::init_hud() {
  hud_ =
      std::make_unique<HudOverlay>(*submitter_, window_, presenter_->image_count(), renderer_->colour_pass(), &sizes_);
  pointer_to_hud();
  // --hud: captures and screenshots show the HUD too (built from the editor's state at that moment).
  if (options_.capture_hud) {
    offscreen_->set_capture_overlay([this](VkCommandBuffer cmd, const RenderTarget& target) {
      hud_->build(*editor_, target.extent());
      hud_->record(cmd);
    });
  }
}

void WindowApp::install_callbacks() {
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned int c) { app_of(w)->on_char(c); });
  glfwSetKeyCallback(window_,
                     [](GLFWwindow* w, int key, int, int action, int mods) { app_of(w)->on_key(key, action, mods); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    app_of(w)->on_mouse_button(button, action, mods);
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { app_of(w)->on_cursor(x, y); });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { app_of(w)->on_wheel(dy); });
  glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) { app_of(w)->on_cursor_enter(entered != 0); });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) { app_of(w)->on_close(); });
  glfwSetWindowSizeCallback(window_, [](GLFWwindow* w, int width, int height) {
    app_of(w)->sizes_.width = width;
    app_of(w)->sizes_.height = height;
  });
  glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int width, int height) {
    app_of(w)->sizes_.framebuffer_width = width;
    app_of(w)->sizes_.framebuffer_height = height;
  });
}

VkResult WindowApp::shutdown() {
  // The one wait for the device at the end: the swapchain's images may still be presented, and the presenters'
  // frames read; everything below goes after it.
  const VkResult waited = ctx_ ? ctx_->wait_idle() : VK_SUCCESS;
  if (offscreen_) offscreen_->set_capture_overlay({});
  hud_.reset();
  editor_.reset();
  offscreen_.reset();
  renderer_.reset();
  submitter_.reset();
  presenter_.reset();
  // The context stays until the destructor, so run() can still read its validation counts.
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
  return waited;
}

int WindowApp::to_pixels_x(double x) const {
  return static_cast<int>(x * sizes_.framebuffer_width / std::max(sizes_.width, 1));
}

int WindowApp::to_pixels_y(double y) const {
  return static_cast<int>(y * sizes_.framebuffer_height / std::max(sizes_.height, 1));
}

void WindowApp::on_char(unsigned int c) {
  // Printable keys come through here, so '>', '<' and '+' work on any keyboard layout. Space comes as a key.
  if (c > 32 && c < 127) editor_->key({std::string(1, static_cast<char>(c)), false, false});
}

// GLFW's names for the key table's named keys (named_keys(): the table decides which of them the editor hears).
std::optional<std::string> glfw_key_word(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: return "space";
    case GLFW_KEY_ESCAPE: return "esc";
    case GLFW_KEY_ENTER: return "enter";
    case GLFW_KEY_TAB: return "tab";
    case GLFW_KEY_BACKSPACE: return "backspace";
    case GLFW_KEY_DELETE: return "delete";
  }
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25) {
    std::string name = "f";  // appended: GCC 12 warns falsely (-Wrestrict) on "f" + std::to_string(...)
    name += std::to_string(key - GLFW_KEY_F1 + 1);
    return name;
  }
  return std::nullopt;
}

// Printable keys come through the character callback (any layout); here the named keys the table binds, and ctrl
// with a letter (the ctrl shortcuts, and a line saying an unbound one is not a shortcut).
void WindowApp::on_key(int key, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
  if (ctrl && key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
    return editor_->key({std::string(1, static_cast<char>('a' + (key - GLFW_KEY_A))), true, shift});
  }
  const std::optional<std::string> word = glfw_key_word(key);
  const std::vector<std::string>& named = named_keys();
  if (!word || std::find(named.begin(), named.end(), *word) == named.end()) return;
  if (*word == "space" && ctrl) return;
  if (*word != "space" && *word != "esc" && action == GLFW_REPEAT) return;  // one capture, one press
  editor_->key({*word, false, *word == "space" && shift});                  // the named keys take no modifiers
}

void WindowApp::on_mouse_button(int button, int action, int mods) {
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  if (hud_) {
    hud_->pointer_moved(x, y);  // where the press is, even with no motion before it
    if (action == GLFW_PRESS) hud_->pointer_pressed(button);
  }
  MouseButton b;
  if (button == GLFW_MOUSE_BUTTON_LEFT) b = MouseButton::left;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT) b = MouseButton::right;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE) b = MouseButton::middle;
  else return;
  if (action == GLFW_PRESS) {
    if (ImGui::GetIO().WantCaptureMouse) return;  // a click on the HUD is the HUD's
    editor_->mouse_down(b, to_pixels_x(x), to_pixels_y(y), mods & GLFW_MOD_SHIFT);
  } else {
    editor_->mouse_up(b, to_pixels_x(x), to_pixels_y(y));
  }
}

void WindowApp::on_wheel(double notches) {
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  // Whole notches: a touchpad's fractions count once they add up to one.
  wheel_ += notches;
  const auto whole = static_cast<int>(wheel_);
  if (whole == 0) return;
  wheel_ -= whole;
  editor_->wheel(to_pixels_x(x), to_pixels_y(y), whole);
}

void WindowApp::on_cursor(double x, double y) {
  if (hud_) hud_->pointer_moved(x, y);
  editor_->mouse_move(to_pixels_x(x), to_pixels_y(y));
}

void WindowApp::on_cursor_enter(bool inside) {
  if (!hud_) return;
  hud_->pointer_inside(inside);
  if (inside) pointer_to_hud();
}

void WindowApp::pointer_to_hud() {
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  hud_->pointer_moved(x, y);
}

void WindowApp::on_close() {
  // Closing the window is Esc: with unsaved changes the first close only warns.
  editor_->key({"esc", false, false});
  glfwSetWindowShouldClose(window_, editor_->quit_requested() ? GLFW_TRUE : GLFW_FALSE);
}

bool WindowApp::sync_size() {
  const int w = sizes_.framebuffer_width, h = sizes_.framebuffer_height;
  if (w == 0 || h == 0) return false;  // minimised: a 0 x 0 surface; render nothing
  const VkExtent2D e = presenter_->extent();
  if (presenter_stale_ || e.width != static_cast<std::uint32_t>(w) || e.height != static_cast<std::uint32_t>(h)) {
    resize_presenter();
  }
  return true;
}

void WindowApp::resize_presenter() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  submitter_->wait();
  const VkExtent2D wanted{static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)};
  bool ready = false;
  try {
    ready = presenter_->resize(wanted);
  } catch (const PresenterUnavailable& e) {
    // x11-shm, failing on a resize (the system's shared memory used up): the swapchain works everywhere, and the
    // session goes on through it. The frame's format stays; the swapchain copies or blits it as it does any.
    std::cerr << "keyframer: --present " << present_mode_name(presenter_->mode()) << ": " << e.what()
              << "; the window presents through the Vulkan swapchain from now on\n";
    presenter_ = make_swapchain_presenter(*ctx_, window_);
    presenter_->use_renderer(*renderer_);
    ready = presenter_->resize(wanted);
  }
  if (!ready) return;
  presenter_stale_ = false;
  const VkExtent2D e = presenter_->extent();
  editor_->resize(static_cast<int>(e.width), static_cast<int>(e.height));
  hud_->set_min_image_count(presenter_->min_image_count());
}

void WindowApp::advance_clock() {
  // A fixed-step accumulator: whole steps of 1/60 s from wall time; the pose comes from the step count.
  const auto now = std::chrono::steady_clock::now();
  accumulator_ += std::chrono::duration<double>(now - last_time_).count();
  last_time_ = now;
  constexpr double step = 1.0 / PlaybackClock::kStepsPerSecond;
  int steps = 0;
  while (accumulator_ >= step && steps < 10) {
    accumulator_ -= step;
    ++steps;
  }
  if (steps == 10) accumulator_ = 0.0;  // far behind (a stall): drop the backlog rather than race
  if (steps > 0) editor_->tick(steps);
}

void WindowApp::autosave_when_due() {
  // Every --autosave seconds of wall time, while there are unsaved keyframe changes the last autosave lacks.
  if (options_.autosave_seconds <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_autosave_ < std::chrono::seconds(options_.autosave_seconds)) return;
  last_autosave_ = now;
  if (editor_->autosave_due()) editor_->autosave();
}

void WindowApp::draw_frame() {
  const RenderTarget& target = offscreen_->target();
  // What the frame shows, and the HUD's draw lists, are built on the CPU before the presenter waits for the
  // previous frame, so that they overlap its rendering.
  const FrameDesc frame = editor_->frame_desc();
  if (options_.hud) hud_->build(*editor_, target.extent());
  const bool fresh = presenter_->present(*submitter_, target, [&](VkCommandBuffer cmd, const RenderTarget& into) {
    std::function<void(VkCommandBuffer)> inside;
    if (options_.hud) inside = [&](VkCommandBuffer c) { hud_->record(c); };
    renderer_->record_colour_pass(cmd, into, frame, inside);
  });
  if (!fresh) presenter_stale_ = true;
}

void WindowApp::pace_frame() {
  // A presenter that does not wait for the display (x11-shm) would otherwise draw as fast as the CPU goes:
  // the editor draws at most 60 frames a second, as a FIFO swapchain on a 60 Hz display does. Scripts never wait.
  if (presenter_->paced_by_display()) return;
  constexpr auto period = std::chrono::microseconds(16667);
  const auto now = std::chrono::steady_clock::now();
  if (next_frame_ > now) std::this_thread::sleep_until(next_frame_);
  next_frame_ = std::max(next_frame_ + period, now);
}

int WindowApp::run() {
  init_window();
  init_vulkan();
  init_editor();
  install_callbacks();
  init_hud();
  last_time_ = last_autosave_ = std::chrono::steady_clock::now();

  int status = kExitOk;
  try {
    if (!options_.script.empty()) {
      // Replay the script in the window: a frame presented after each line, then quit.
      ScriptRunner runner(*editor_, *offscreen_, [this] {
        glfwPollEvents();
        autosave_when_due();  // wall time passes in a scripted window too
        if (sync_size()) draw_frame();
      });
      try {
        runner.run_file(options_.script);
      } catch (const ScriptError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        status = kExitScript;
      }
      presenter_->finish(*submitter_);  // the last line's frame, where the presenter held it back
    } else {
      while (!editor_->quit_requested() && !glfwWindowShouldClose(window_)) {
        glfwPollEvents();
        if (!sync_size()) {
          presenter_->finish(*submitter_);
          glfwWaitEvents();  // minimised: sleep until something happens
          last_time_ = last_autosave_ = std::chrono::steady_clock::now();
          continue;
        }
        advance_clock();
        autosave_when_due();
        draw_frame();
        pace_frame();
      }
    }
  } catch (const std::exception& e) {
    return end_session_saving(*editor_, e);  // a lost device, any Vulkan failure, a presenter failing: nothing lost
  }
  VK_CHECK(shutdown());
  return report_validation(ctx_->validation_errors(), status);
}

}  // namespace

bool window_available() {
  if (!glfwInit()) return false;
  const bool ok = glfwVulkanSupported() == GLFW_TRUE;
  glfwTerminate();
  return ok;
}

int run_window(const WindowOptions& options) {
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "keyframer: cannot open a window (no display?); run headless with --headless --script SCRIPT\n");
    return kExitNoWindow;
  }
  int status;
  {
    WindowApp app(options);
    status = app.run();
  }
  glfwTerminate();
  return status;
}

}  // namespace kf
