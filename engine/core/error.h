// Errors of the engine: one exception type with a one-line message, and MuJoCo's error and
// warning callbacks routed into it so that no MuJoCo error ever prompts or aborts.
#pragma once

#include <stdexcept>
#include <string>

namespace semdp {

// Kinds of failure and the one exit-code policy of both programs (see ExitCodeFor).
enum class ErrorKind {
  kBadInput,     // the caller asked for something invalid (exit 2), a missing or unreadable
                 // user-named file included
  kRuntime,      // a file, a solver or MuJoCo failed (exit 1)
  kInterrupted,  // SIGINT or SIGTERM stopped the work at a clean point (exit 130)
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

int ExitCodeFor(ErrorKind kind);  // 2, 1, 130
// The error line of both programs: "PROGRAM: error: MESSAGE" on stderr, one line (newlines
// folded, at most 400 characters, the program's name not repeated), and the exit code: that of
// the error's kind, 130 for any failure once a stop signal came, 1 for other exceptions.
int ReportError(const std::string& program, const std::exception& e);

// SIGINT and SIGTERM ask long work (training, recording, the viewer) to stop at a clean point;
// a second signal ends the process at once. `message` is written to stderr at the first one.
void InstallStopHandlers(const char* message);
bool StopRequested();
// Throws semdp::Error (interrupted) once a stop signal came.
void ThrowIfStopRequested();

// Installs semdp's handlers for mju_user_error and mju_user_warning (idempotent). Errors throw
// semdp::Error; warnings are counted and the last one kept (see LastMujocoWarning).
void InstallMujocoHandlers();
int MujocoWarningCount();
std::string LastMujocoWarning();

}  // namespace semdp
