// `semdp view`: runs the viewer program (semdp-view, built beside semdp). The viewer links
// libGL through GLFW, semdp links OSMesa for headless rendering; one process must not hold
// both, so the window lives in its own executable.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/commands.h"
#include "engine/core/error.h"

namespace semdp::app {

int RunView(const Args& args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) ThrowRuntime("cannot locate the semdp program: " + ec.message());
  const std::string viewer = (self.parent_path() / "semdp-view").string();
  if (access(viewer.c_str(), X_OK) != 0)
    ThrowRuntime("the viewer " + viewer + " is missing (build the semdp-view target)");
  std::vector<char*> argv;
  std::string name = "semdp-view";
  argv.push_back(name.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(viewer.c_str(), argv.data());
  ThrowRuntime("cannot run " + viewer + ": " + std::strerror(errno));
}

}  // namespace semdp::app
