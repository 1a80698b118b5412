#include "engine/core/error.h"

#include <mujoco/mujoco.h>

#include <atomic>
#include <mutex>

namespace semdp {
namespace {

std::atomic<int> g_warning_count{0};
std::mutex g_warning_mutex;
std::string g_last_warning;

// MuJoCo calls this instead of printing "Press Enter to exit". Throwing out of a C callback is
// fine here: MuJoCo is compiled as C++ on Debian and unwinds through its frames.
void OnMujocoError(const char* message) {
  ThrowRuntime(std::string("MuJoCo error: ") + message);
}

void OnMujocoWarning(const char* message) {
  g_warning_count++;
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  g_last_warning = message;
}

}  // namespace

void ThrowBadInput(const std::string& message) {
  throw Error(ErrorKind::kBadInput, message);
}
void ThrowRuntime(const std::string& message) {
  throw Error(ErrorKind::kRuntime, message);
}

void InstallMujocoHandlers() {
  mju_user_error = OnMujocoError;
  mju_user_warning = OnMujocoWarning;
}

int MujocoWarningCount() {
  return g_warning_count.load();
}

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_last_warning;
}

}  // namespace semdp
