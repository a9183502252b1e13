#pragma once
// Debian's VTK renders only through an X server. When DISPLAY is unset, a VirtualDisplay starts
// its own Xvfb on a free display number, points DISPLAY at it, and stops it when it goes out of
// scope; with DISPLAY set it does nothing. Users need no display and no wrapper.
#include <sys/types.h>

namespace sandpile {

class VirtualDisplay {
 public:
  // Throws std::runtime_error saying how to install Xvfb when it is needed and missing.
  VirtualDisplay(int width, int height);
  ~VirtualDisplay();
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

}  // namespace sandpile
