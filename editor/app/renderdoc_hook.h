#pragma once
// RenderDoc's in-application API, when the program runs under RenderDoc (renderdoccmd capture injects
// librenderdoc.so): F12 and the script line `renderdoc-capture` capture the next presented frame.
#include <string>

struct RENDERDOC_API_1_6_0;

namespace kf {

class RenderDocHook {
 public:
  RenderDocHook();  // looks for an already loaded librenderdoc.so; never loads one itself
  // Asks for a capture of the next presented frame; returns the one line to print.
  std::string trigger();
  // Whether the program runs under RenderDoc.
  bool attached() const { return api_ != nullptr; }

 private:
  RENDERDOC_API_1_6_0* api_ = nullptr;  // the version asked for, and no other
};

}  // namespace kf
