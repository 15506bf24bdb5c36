#include "engine/runtime/frame.h"

namespace kf {

Frame lerp(const Frame& a, const Frame& b, double alpha) {
  Frame out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = lerp(a[i], b[i], alpha);
  return out;
}

}  // namespace kf
