#include "engine/render/submitter.h"

#include <cstdlib>

#include "engine/render/vk_check.h"

namespace kf {

Submitter::Submitter(VulkanContext& ctx) : ctx_(ctx) {
  if (const char* n = std::getenv("KEYFRAMER_FAKE_DEVICE_LOST_AFTER")) fake_device_lost_after_ = std::atoll(n);
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = ctx.queue_family();
  pool_ = create_owned<OwnedCommandPool>(ctx, vkCreateCommandPool, pool, "frame_commands");

  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  checked_creation("frame_cmd", [&] { return vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd_); });
  set_debug_name(ctx, cmd_, "frame_cmd");

  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  done_ = create_owned<OwnedFence>(ctx, vkCreateFence, fence, "frame_done");
  VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  image_available_ = create_owned<OwnedSemaphore>(ctx, vkCreateSemaphore, sem, "image_available");
}

Submitter::~Submitter() {
  // Nothing may be destroyed while the GPU still uses it; a lost device answers at once. What was retired goes
  // with the submitter, after that.
  settle();
}

void Submitter::settle() noexcept {
  if (pending_) (void)vkWaitForFences(ctx_.device(), 1, done_.address(), VK_TRUE, UINT64_MAX);
}

VkCommandBuffer Submitter::begin() {
  wait();
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  return cmd_;
}

void Submitter::submit(const SubmitSync& sync) { submit_counted(sync, true); }

void Submitter::submit_counted(const SubmitSync& sync, bool counts) {
  VK_CHECK(vkEndCommandBuffer(cmd_));
  if (counts && fake_device_lost_after_ >= 0 && frames_++ >= fake_device_lost_after_) {
    throw_vk_error("vkQueueSubmit (KEYFRAMER_FAKE_DEVICE_LOST_AFTER)", VK_ERROR_DEVICE_LOST, __FILE__, __LINE__);
  }
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  if (sync.wait) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &sync.wait;
    submit.pWaitDstStageMask = &sync.wait_stage;
  }
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  if (sync.signal) {
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &sync.signal;
  }
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &submit, done_.get()));
  pending_ = true;
  ++submissions_;
}

void Submitter::wait() {
  if (!pending_) return;
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, done_.address(), VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(ctx_.device(), 1, done_.address()));
  pending_ = false;
  finished_ = submissions_;
  free_finished();
}

void Submitter::free_finished() {
  std::size_t done = 0;
  while (done < retired_.size() && retired_[done].after <= finished_) ++done;
  retired_.erase(retired_.begin(), retired_.begin() + static_cast<std::ptrdiff_t>(done));
}

VkResult Submitter::present(VkSwapchainKHR swapchain, std::uint32_t index, VkSemaphore wait) {
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &wait;
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain;
  present.pImageIndices = &index;
  return vkQueuePresentKHR(ctx_.queue(), &present);
}

void Submitter::run(const std::function<void(VkCommandBuffer)>& record, Counts counts) {
  record(begin());
  submit_counted({}, counts == Counts::frame);
  wait();
}

}  // namespace kf
