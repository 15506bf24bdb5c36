#include "engine/render/offscreen.h"

#include <algorithm>
#include <cstring>

#include "engine/render/commands.h"

namespace kf {

namespace {

Buffer colour_readback(const VulkanContext& ctx, VkExtent2D e) {
  return Buffer(ctx, VkDeviceSize{e.width} * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "colour_readback");
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(Renderer& renderer, Submitter& submitter, VkExtent2D extent)
    : renderer_(renderer),
      submitter_(submitter),
      target_(renderer.make_target(extent)),
      readback_(colour_readback(renderer.context(), extent)),
      pick_readback_(renderer.context(), 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "pick_readback") {}

OffscreenRenderer::~OffscreenRenderer() { submitter_.wait(); }

void OffscreenRenderer::resize(VkExtent2D extent) {
  const VkExtent2D e = target_.extent();
  if (extent.width == e.width && extent.height == e.height) return;
  submitter_.wait();
  // Make the new ones before letting the old go, so a failure leaves the renderer as it was.
  RenderTarget target = renderer_.make_target(extent);
  Buffer readback = colour_readback(renderer_.context(), extent);
  target_ = std::move(target);
  readback_ = std::move(readback);
}

void OffscreenRenderer::resize(int width, int height) {
  resize(VkExtent2D{static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)});
}

ImageSize OffscreenRenderer::size() const {
  return {static_cast<int>(target_.extent().width), static_cast<int>(target_.extent().height)};
}

ImageSize OffscreenRenderer::max_size() const {
  const VkPhysicalDeviceLimits& limits = renderer_.context().properties().limits;
  return {static_cast<int>(std::min<std::uint32_t>(limits.maxFramebufferWidth, 1u << 30)),
          static_cast<int>(std::min<std::uint32_t>(limits.maxFramebufferHeight, 1u << 30))};
}

RgbaImage OffscreenRenderer::render(const FrameDesc& frame) {
  const VkExtent2D e = target_.extent();
  submitter_.run([&](VkCommandBuffer cmd) {
    std::function<void(VkCommandBuffer)> inside;
    if (overlay_) inside = [&](VkCommandBuffer c) { overlay_(c, target_); };
    renderer_.record_colour_pass(cmd, target_, frame, inside);
    const DebugLabel label(renderer_.context(), cmd, "read back colour");
    copy_image_to_host_buffer(cmd, target_.colour().handle(), readback_.handle(), {0, 0}, e);
  });
  RgbaImage image;
  image.width = static_cast<int>(e.width);
  image.height = static_cast<int>(e.height);
  // Tightly packed, rows top first: R8G8B8A8 is already RGBA; B8G8R8A8 (a window's target) swaps blue and red.
  const auto* src = static_cast<const std::uint8_t*>(readback_.mapped());
  image.pixels.assign(src, src + std::size_t{e.width} * e.height * 4);
  if (target_.colour().format() == VK_FORMAT_B8G8R8A8_SRGB) {
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) std::swap(image.pixels[i], image.pixels[i + 2]);
  }
  return image;
}

std::uint32_t OffscreenRenderer::pick(const FrameDesc& frame, int x, int y) {
  const VkExtent2D e = target_.extent();
  if (x < 0 || y < 0 || x >= static_cast<int>(e.width) || y >= static_cast<int>(e.height)) return 0;
  submitter_.run([&](VkCommandBuffer cmd) {
    renderer_.record_pick_pass(cmd, target_, frame);
    const DebugLabel label(renderer_.context(), cmd, "read back pick id");
    copy_image_to_host_buffer(cmd, target_.pick_ids().handle(), pick_readback_.handle(), {x, y}, {1, 1});
  });
  std::uint32_t id = 0;
  std::memcpy(&id, pick_readback_.mapped(), sizeof id);
  return id;
}

}  // namespace kf
