#include "viz/virtual_display.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

namespace sandpile {
namespace {

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

bool display_in_use(int n) {
  return std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock") ||
         std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n));
}

}  // namespace

VirtualDisplay::VirtualDisplay(int width, int height) {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return;
  const std::string xvfb = find_on_path("Xvfb");
  if (xvfb.empty()) {
    throw std::runtime_error("rendering needs an X server and DISPLAY is not set; install Xvfb "
                             "(Debian: sudo apt-get install xvfb) and sandpile starts one itself");
  }
  const std::string screen = std::to_string(std::max(width, 640)) + "x" + std::to_string(std::max(height, 480)) + "x24";
  for (int n = 90; n < 190; ++n) {
    if (display_in_use(n)) continue;
    const std::string name = ":" + std::to_string(n);
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("cannot start Xvfb: fork failed");
    if (child == 0) {
      // Quiet: Xvfb's own chatter is not the user's business unless it fails to start.
      freopen("/dev/null", "w", stdout);
      freopen("/dev/null", "w", stderr);
      execl(xvfb.c_str(), "Xvfb", name.c_str(), "-screen", "0", screen.c_str(), "-nolisten", "tcp", (char*)nullptr);
      _exit(127);
    }
    // Ready when its socket appears; if it exits first (the number was taken), try the next.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(child, &status, WNOHANG) == child) break;
      if (std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n))) {
        pid_ = child;
        setenv("DISPLAY", name.c_str(), 1);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
  }
  throw std::runtime_error("could not start Xvfb on any display from :90 to :189");
}

VirtualDisplay::~VirtualDisplay() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
  unsetenv("DISPLAY");
}

}  // namespace sandpile
