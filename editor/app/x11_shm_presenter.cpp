// The X11 shared-memory presenter, for a CPU device. Where the device imports host memory
// (VK_EXT_external_memory_host, which lavapipe offers), the frame is rendered straight into a System V
// shared-memory segment the X server has attached: two segments, each the memory of a linear colour image, one
// rendered while the other is shown. Elsewhere the frame is read back into host memory and copied into one
// segment. Either way XShmPutImage shows it, and the server reads the pixels out of the segment: no copy through
// the socket, and no wait inside vkQueuePresentKHR.
#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "editor/app/presenter.h"
#include "engine/render/commands.h"
#include "engine/render/resources.h"
#include "engine/render/vk_check.h"

// Last: Xlib's macros (None, Bool, Status, ...) must not reach the headers above.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

namespace kf {

namespace {

// Xlib reports a failed request to a process-wide handler whose default exits; around XShmAttach (which fails
// on a remote display) a handler of our own notes the failure instead.
bool g_x_request_failed = false;
int note_x_error(Display*, XErrorEvent*) {
  g_x_request_failed = true;
  return 0;
}

// The fault hook: KEYFRAMER_FAIL_SHM_AT=N fails the N-th segment this process asks for (counted from 1) as a
// system whose shared memory is used up fails shmget (ENOSPC).
int shared_segment(std::size_t bytes) {
  static const long fail_at = [] {
    const char* n = std::getenv("KEYFRAMER_FAIL_SHM_AT");
    return n ? std::atol(n) : 0L;
  }();
  static long asked = 0;
  if (++asked == fail_at) {
    errno = ENOSPC;
    return -1;
  }
  return shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
}

// One XShm image and its segment (at least `min_bytes`), attached to the server while it lives.
class SharedImage {
 public:
  SharedImage(Display* display, Visual* visual, int depth, VkExtent2D extent, std::size_t min_bytes = 0)
      : display_(display) {
    image_ = XShmCreateImage(display, visual, static_cast<unsigned>(depth), ZPixmap, nullptr, &segment_, extent.width,
                             extent.height);
    if (!image_) throw PresenterUnavailable("XShmCreateImage failed");
    if (image_->bits_per_pixel != 32 || image_->byte_order != LSBFirst) {
      destroy_image();
      throw PresenterUnavailable("the window's visual is not 32-bit BGRX");
    }
    const auto bytes = std::max(static_cast<std::size_t>(image_->bytes_per_line) * extent.height, min_bytes);
    segment_.shmid = shared_segment(bytes);
    if (segment_.shmid < 0) {
      destroy_image();
      throw PresenterUnavailable(std::string("shmget: ") + std::strerror(errno));
    }
    void* at = shmat(segment_.shmid, nullptr, 0);
    // Marked for removal at once: the segment goes when both sides detach, even if this process is killed.
    shmctl(segment_.shmid, IPC_RMID, nullptr);
    if (at == reinterpret_cast<void*>(-1)) {
      destroy_image();
      throw PresenterUnavailable(std::string("shmat: ") + std::strerror(errno));
    }
    segment_.shmaddr = image_->data = static_cast<char*>(at);
    segment_.readOnly = False;
    g_x_request_failed = false;
    XSync(display, False);
    auto* previous = XSetErrorHandler(note_x_error);
    const Bool attached = XShmAttach(display, &segment_);
    XSync(display, False);
    XSetErrorHandler(previous);
    if (!attached || g_x_request_failed) {
      shmdt(segment_.shmaddr);
      destroy_image();
      throw PresenterUnavailable("the X server cannot attach shared memory (a remote display?)");
    }
  }
  ~SharedImage() {
    XShmDetach(display_, &segment_);
    XSync(display_, False);  // the server has let go before the memory does
    shmdt(segment_.shmaddr);
    destroy_image();
  }
  SharedImage(const SharedImage&) = delete;
  SharedImage& operator=(const SharedImage&) = delete;

  XImage* image() const { return image_; }
  void* memory() const { return segment_.shmaddr; }

 private:
  void destroy_image() {
    image_->data = nullptr;  // the segment is not Xlib's to free
    XDestroyImage(image_);
    image_ = nullptr;
  }

  Display* display_;
  XShmSegmentInfo segment_{};
  XImage* image_ = nullptr;
};

// The test hook: KEYFRAMER_NO_HOST_IMPORT=1 takes the copying path, as a device without the extension does.
bool host_import_turned_off() {
  const char* v = std::getenv("KEYFRAMER_NO_HOST_IMPORT");
  return v && std::strcmp(v, "1") == 0;
}

class X11ShmPresenter final : public WindowPresenter {
 public:
  X11ShmPresenter(VulkanContext& ctx, GLFWwindow* window)
      : ctx_(ctx), display_(glfwGetX11Display()), window_(display_ ? glfwGetX11Window(window) : 0) {
    if (!display_ || !window_) throw PresenterUnavailable("the window is not an X11 window");
    if (!XShmQueryExtension(display_)) throw PresenterUnavailable("the X server has no MIT-SHM");
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display_, window_, &attributes)) throw PresenterUnavailable("no window attributes");
    const Visual* v = attributes.visual;
    if (attributes.depth < 24 || v->red_mask != 0xff0000 || v->green_mask != 0xff00 || v->blue_mask != 0xff) {
      throw PresenterUnavailable("the window's visual is not 8-bit BGR");
    }
    visual_ = attributes.visual;
    depth_ = attributes.depth;
    gc_ = XCreateGC(display_, window_, 0, nullptr);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    try {
      resize({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
    } catch (...) {
      XFreeGC(display_, gc_);
      throw;
    }
  }
  ~X11ShmPresenter() override {
    drop_slots();
    image_.reset();
    XFreeGC(display_, gc_);
  }

  PresentMode mode() const override { return PresentMode::x11_shm; }
  // Little-endian 32-bit BGRX is B8G8R8A8 in memory: the frame's bytes go to the server as they are.
  VkFormat frame_format() const override { return VK_FORMAT_B8G8R8A8_SRGB; }
  VkExtent2D extent() const override { return extent_; }
  bool resize(VkExtent2D wanted) override {
    if (wanted.width == 0 || wanted.height == 0) return false;
    if (image_ && wanted.width == extent_.width && wanted.height == extent_.height) return true;
    // The caller has waited for the device. A frame held back is of the old size: a new one follows at once.
    pending_ = false;
    drop_slots();
    image_.reset();
    image_ = std::make_unique<SharedImage>(display_, visual_, depth_, wanted);
    for (Buffer& b : readback_) {
      b = Buffer(ctx_, VkDeviceSize{wanted.width} * wanted.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                 "present_readback");
    }
    extent_ = wanted;
    make_slots();
    return true;
  }
  std::uint32_t image_count() const override { return 2; }
  std::uint32_t min_image_count() const override { return 2; }
  bool paced_by_display() const override { return false; }

  void use_renderer(const Renderer& renderer) override {
    renderer_ = &renderer;
    try {
      make_slots();
    } catch (const PresenterUnavailable& e) {  // the first segments: the copying path, which has its own
      copy_from_now_on(e.what());
    }
  }

  // Two frames in flight on the host side: this frame is recorded and submitted first, then the previous one
  // (finished: begin() waited for it) goes to the server while this one renders.
  bool present(Submitter& submitter, const RenderTarget& target, const RecordFrame& record) override {
    const VkExtent2D e{std::min(target.extent().width, extent_.width),
                       std::min(target.extent().height, extent_.height)};
    // Straight into a segment when the frame is the window's size (a script's `size` may make it another).
    Slot* slot = direct_ && same(target.extent(), extent_) ? &slots_[next_] : nullptr;
    if (slot && slot->put) {  // the server has read this segment's last frame before this one is drawn into it
      XSync(display_, False);
      slots_[0].put = slots_[1].put = false;
    }
    VkCommandBuffer cmd = submitter.begin();
    if (slot) {
      record(cmd, slot->target);
      const DebugLabel label(ctx_, cmd, "to the window's shared memory");
      transition_image(cmd, slot->target.colour().handle(),
                       {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT});
    } else {
      record(cmd, target);
      const DebugLabel label(ctx_, cmd, "read back for the window");
      copy_image_to_host_buffer(cmd, target.colour().handle(), readback_[next_].handle(), {0, 0}, e);
    }
    submitter.submit();
    show_pending();
    pending_ = true;
    pending_direct_ = slot != nullptr;
    pending_extent_ = e;
    pending_buffer_ = next_;
    next_ ^= 1;
    return true;  // a target of another size (a script's `size`) shows its top-left part, as the swapchain does
  }

  void finish(Submitter& submitter) override {
    submitter.wait();
    show_pending();
  }

 private:
  // A frame rendered straight into shared memory: the segment, and the target whose colour image is made of it
  // (declared after the segment, so that it goes first).
  struct Slot {
    std::unique_ptr<SharedImage> shared;
    RenderTarget target;  // imported from `shared`'s memory: destroyed before it (drop_slots; members in reverse)
    bool put = false;     // an XShmPutImage of this segment the server may not have read yet
  };

  static bool same(VkExtent2D a, VkExtent2D b) { return a.width == b.width && a.height == b.height; }

  // The two segments of the direct path, for the current size, once the renderer is known. Where the device
  // cannot render into host memory, the copying path from now on, said once. A segment the system cannot give
  // (shmget) throws PresenterUnavailable, as the copying path's does.
  void make_slots() {
    drop_slots();
    if (!renderer_ || copy_only_) return;
    std::string why;
    if (host_import_turned_off()) {
      why = "host memory import turned off (KEYFRAMER_NO_HOST_IMPORT=1)";
    } else if (!ctx_.imports_host_memory()) {
      why = "the device cannot import host memory (no VK_EXT_external_memory_host)";
    } else {
      try {
        for (int i = 0; i < 2; ++i) {
          HostImage host(ctx_, extent_, frame_format(),
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "window_colour");
          if (host.row_pitch() % 4 != 0)
            throw VulkanError("a row pitch of whole pixels", VK_ERROR_FORMAT_NOT_SUPPORTED);
          Slot& s = slots_[i];
          s.shared = std::make_unique<SharedImage>(
              display_, visual_, depth_, VkExtent2D{static_cast<std::uint32_t>(host.row_pitch() / 4), extent_.height},
              static_cast<std::size_t>(host.bytes()));
          if (static_cast<VkDeviceSize>(s.shared->image()->bytes_per_line) != host.row_pitch()) {
            throw VulkanError("the X image's rows differ from the linear image's", VK_ERROR_FORMAT_NOT_SUPPORTED);
          }
          s.target = renderer_->make_target(std::move(host).bind(s.shared->memory()));
        }
        direct_ = true;
        return;
      } catch (const VulkanError& e) {
        // The device refusing this memory or layout: the copying path. Any other failure (out of memory, a lost
        // device) is a Vulkan failure as any other, which ends the session with the keyframes saved.
        const VkResult r = e.result();
        if (r != VK_ERROR_FORMAT_NOT_SUPPORTED && r != VK_ERROR_INVALID_EXTERNAL_HANDLE &&
            r != VK_ERROR_EXTENSION_NOT_PRESENT && r != VK_ERROR_FEATURE_NOT_PRESENT) {
          throw;
        }
        why = std::string("cannot render into shared memory: ") + e.what();
      }
    }
    copy_from_now_on(why);
  }

  // The Vulkan image and the memory imported from a segment first, then the segment (detached from the server and
  // from us): VK_EXT_external_memory_host needs the host memory for the whole life of the import. (Assigning a
  // fresh Slot would reset `shared` first, in member order.)
  void drop_slots() {
    direct_ = false;
    for (Slot& s : slots_) {
      s.target = {};
      s.shared.reset();
      s.put = false;
    }
  }

  // The copying path for the rest of the session, said once.
  void copy_from_now_on(const std::string& why) {
    drop_slots();
    copy_only_ = true;
    std::cerr << "keyframer: --present x11-shm: " << why << "; frames are copied into shared memory\n";
  }

  // The frame held back (its submission finished) to the server: out of its own segment, or copied into the
  // copying path's.
  void show_pending() {
    if (!pending_) return;
    pending_ = false;
    if (pending_direct_) {
      Slot& s = slots_[pending_buffer_];
      XShmPutImage(display_, window_, gc_, s.shared->image(), 0, 0, 0, 0, pending_extent_.width, pending_extent_.height,
                   False);
      XFlush(display_);
      s.put = true;
      return;
    }
    // The server has read the previous frame out of the segment before this one goes in.
    if (put_pending_) XSync(display_, False);
    XImage* image = image_->image();
    const auto* src = static_cast<const char*>(readback_[pending_buffer_].mapped());
    const std::size_t row = std::size_t{pending_extent_.width} * 4;
    for (std::uint32_t y = 0; y < pending_extent_.height; ++y) {
      std::memcpy(image->data + static_cast<std::size_t>(image->bytes_per_line) * y, src + row * y, row);
    }
    XShmPutImage(display_, window_, gc_, image, 0, 0, 0, 0, pending_extent_.width, pending_extent_.height, False);
    XFlush(display_);
    put_pending_ = true;
  }

  VulkanContext& ctx_;
  Display* display_;
  Window window_;
  Visual* visual_ = nullptr;
  int depth_ = 24;
  GC gc_{};
  const Renderer* renderer_ = nullptr;
  bool direct_ = false;     // frames of the window's size render into slots_
  bool copy_only_ = false;  // the device cannot: the copying path for the rest of the session
  Slot slots_[2];
  std::unique_ptr<SharedImage> image_;  // the copying path's segment
  Buffer readback_[2];                  // this frame's and the one held back
  int next_ = 0;                        // the slot or buffer the next frame goes to
  VkExtent2D extent_{0, 0};
  bool pending_ = false;  // a finished frame not yet shown: in slots_ or readback_[pending_buffer_]
  bool pending_direct_ = false;
  int pending_buffer_ = 0;
  VkExtent2D pending_extent_{0, 0};
  bool put_pending_ = false;  // an XShmPutImage of the copying path's segment the server may not have read yet
};

}  // namespace

std::unique_ptr<WindowPresenter> make_x11_shm_presenter(VulkanContext& ctx, GLFWwindow* window) {
  return std::make_unique<X11ShmPresenter>(ctx, window);
}

}  // namespace kf
