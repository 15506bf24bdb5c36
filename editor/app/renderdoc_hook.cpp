#include "editor/app/renderdoc_hook.h"

#include <dlfcn.h>
#include <renderdoc_app.h>

namespace kf {

RenderDocHook::RenderDocHook() {
  void* lib = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
  if (!lib) return;
  auto get_api = reinterpret_cast<pRENDERDOC_GetAPI>(dlsym(lib, "RENDERDOC_GetAPI"));
  void* api = nullptr;
  if (get_api && get_api(eRENDERDOC_API_Version_1_6_0, &api) == 1) api_ = static_cast<RENDERDOC_API_1_6_0*>(api);
}

std::string RenderDocHook::trigger() {
  if (!api_) return "renderdoc: RenderDoc is not loaded (start Keyframer under 'renderdoccmd capture'); no capture";
  api_->TriggerCapture();
  return "renderdoc: capturing the next frame";
}

}  // namespace kf
