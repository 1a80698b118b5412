// Errors of the engine: one exception type with a one-line message, and MuJoCo's error and
// warning callbacks routed into it so that no MuJoCo error ever prompts or aborts.
#pragma once

#include <stdexcept>
#include <string>

namespace semdp {

// Kinds of failure, mapped to the program's exit codes by app/.
enum class ErrorKind {
  kBadInput,  // the caller asked for something invalid (exit 2)
  kRuntime,   // a file, a solver or MuJoCo failed (exit 1)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

[[noreturn]] void ThrowBadInput(const std::string& message);
[[noreturn]] void ThrowRuntime(const std::string& message);

// Installs semdp's handlers for mju_user_error and mju_user_warning (idempotent). Errors throw
// semdp::Error; warnings are counted and the last one kept (see LastMujocoWarning).
void InstallMujocoHandlers();
int MujocoWarningCount();
std::string LastMujocoWarning();

}  // namespace semdp
