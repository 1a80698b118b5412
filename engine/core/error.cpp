#include "engine/core/error.h"

#include <mujoco/mujoco.h>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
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

int ExitCodeFor(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kBadInput:
      return 2;
    case ErrorKind::kInterrupted:
      return 130;
    case ErrorKind::kRuntime:
      break;
  }
  return 1;
}

int ReportError(const std::string& program, const std::exception& e) {
  std::string msg = e.what();
  // A message that already names the program (a nested command's) keeps one prefix.
  for (const std::string& prefix : {program + ": error: ", program + ": "})
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
  for (char& c : msg)
    if (c == '\n' || c == '\r') c = ' ';
  constexpr size_t kMaxLine = 400;
  if (msg.size() > kMaxLine) msg = msg.substr(0, kMaxLine) + "...";
  const Error* err = dynamic_cast<const Error*>(&e);
  ErrorKind kind = err != nullptr ? err->kind() : ErrorKind::kRuntime;
  if (StopRequested()) kind = ErrorKind::kInterrupted;
  std::fprintf(stderr, "%s: error: %s\n", program.c_str(), msg.c_str());
  return ExitCodeFor(kind);
}

namespace {

volatile std::sig_atomic_t g_stop = 0;
const char* g_stop_message = "";

void OnStopSignal(int) {
  g_stop = 1;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  [[maybe_unused]] const ssize_t n =
      write(STDERR_FILENO, g_stop_message, std::strlen(g_stop_message));
}

}  // namespace

void InstallStopHandlers(const char* message) {
  g_stop_message = message;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool StopRequested() {
  return g_stop != 0;
}

void ThrowIfStopRequested() {
  if (g_stop != 0) throw Error(ErrorKind::kInterrupted, "stopped by a signal");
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
