// The validation layer is really on in tests, and its errors are counted: a deliberately invalid call is seen.
#include <gtest/gtest.h>

#include "engine/cli/command_line.h"
#include "engine/render/context.h"

namespace kf {
namespace {

TEST(ValidationLayer, CountsErrorsFromInvalidCalls) {
  ContextOptions options;
  options.validate = true;
  VulkanContext ctx(options);
  ASSERT_TRUE(ctx.validating());
  const auto before = ctx.message_count(Severity::error);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // invalid: VUID-VkBufferCreateInfo-size-00912
  info.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  testing::internal::CaptureStderr();
  const VkResult r = vkCreateBuffer(ctx.device(), &info, nullptr, &buffer);
  const std::string printed = testing::internal::GetCapturedStderr();
  if (r == VK_SUCCESS && buffer) vkDestroyBuffer(ctx.device(), buffer, nullptr);
  EXPECT_GT(ctx.message_count(Severity::error), before);
  EXPECT_NE(printed.find("vulkan validation error"), std::string::npos) << printed;
}

TEST(VulkanContext, ABadDeviceIndexIsOneClearLine) {
  ContextOptions options;
  options.device = *parse_device_choice("57");
  try {
    VulkanContext ctx(options);
    FAIL() << "expected NoVulkanDevice";
  } catch (const NoVulkanDevice& e) {
    EXPECT_NE(std::string(e.what()).find("no Vulkan device matches --device 57"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kf
