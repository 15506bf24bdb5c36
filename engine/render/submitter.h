#pragma once
// The one owner of submission and presentation: the command pool, the frame's command buffer, its fence and its
// semaphore, and the queue's vkQueueSubmit and vkQueuePresentKHR. The
// headless capture, picking, the window's frames, the HUD's font upload and the benchmarks all record into the
// command buffer it hands out and submit through it; they differ only in what they render into.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/render/context.h"
#include "engine/render/vk_handle.h"

namespace kf {

// What a frame's submission waits for and signals (a window: the acquired image, then the present).
struct SubmitSync {
  VkSemaphore wait = VK_NULL_HANDLE;
  VkPipelineStageFlags wait_stage = 0;
  VkSemaphore signal = VK_NULL_HANDLE;
};

class Submitter {
 public:
  explicit Submitter(VulkanContext& ctx);
  ~Submitter();
  Submitter(const Submitter&) = delete;
  Submitter& operator=(const Submitter&) = delete;

  VulkanContext& context() const { return ctx_; }

  // One frame in flight: waits for the previous submission, then begins the frame's command buffer.
  VkCommandBuffer begin();
  // Ends the command buffer and submits it with its fence. Test hook KEYFRAMER_FAKE_DEVICE_LOST_AFTER=N: the
  // submission after N frames reports a lost device (one count for captures, picks and window frames alike).
  void submit(const SubmitSync& sync = {});
  // Waits until the last submission has finished (its results may then be read on the host).
  void wait();
  // The same for an owner that is going (a destructor): a lost device answers at once and is not an error here.
  void settle() noexcept;
  // begin, record, submit, wait: a capture, a pick, or an upload (uploads do not count for the test hook).
  enum class Counts { frame, upload };
  void run(const std::function<void(VkCommandBuffer)>& record, Counts counts = Counts::frame);

  // Queues swapchain image `index` for presentation once `wait` is signalled (the frame's submission signals it):
  // submission and presentation go through the one owner of the queue. Returns what vkQueuePresentKHR returns
  // (out of date and suboptimal are the caller's to act on).
  VkResult present(VkSwapchainKHR swapchain, std::uint32_t index, VkSemaphore wait);

  // Signalled when the window's swapchain image is ready: the frame's own semaphore.
  VkSemaphore image_available() const { return image_available_.get(); }

  // Keeps `resource` (a Buffer, an Image, a whole mesh set: anything movable whose destruction frees device
  // objects) until the submission being recorded now, or the next one between frames, has finished, then destroys
  // it: what a frame in flight may still read is retired by its fence, never by waiting for the device.
  template <typename T>
  void retire(T&& resource) {
    retired_.push_back({submissions_ + 1, std::make_unique<Kept<std::decay_t<T>>>(std::forward<T>(resource))});
  }
  std::size_t retired() const { return retired_.size(); }  // kept and not yet freed (the tests count them)

 private:
  struct Retired {
    struct Base {
      virtual ~Base() = default;
    };
    std::uint64_t after;  // freed once this submission has finished
    std::unique_ptr<Base> resource;
  };
  template <typename T>
  struct Kept : Retired::Base {
    explicit Kept(T&& r) : resource(std::move(r)) {}
    T resource;
  };
  void free_finished();

  void submit_counted(const SubmitSync& sync, bool counts);

  VulkanContext& ctx_;
  OwnedCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with the pool
  OwnedFence done_;
  OwnedSemaphore image_available_;
  bool pending_ = false;           // submitted and not yet waited for
  std::uint64_t submissions_ = 0;  // submitted so far
  std::uint64_t finished_ = 0;     // of those, the number known to have finished
  std::vector<Retired> retired_;   // in the order retired, so in order of `after`
  long long fake_device_lost_after_ = -1;
  long long frames_ = 0;
};

}  // namespace kf
