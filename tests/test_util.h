// Helpers shared by the tests: running the semdp binary and capturing its output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace semdp::testing {

struct CommandOutput {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line and captures both streams.
inline CommandOutput RunShell(const std::string& command) {
  static int counter = 0;
  const std::string err_path =
      "/tmp/semdp_test_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string cmd = command + " 2>" + err_path;
  CommandOutput r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = std::fopen(err_path.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  std::remove(err_path.c_str());
  return r;
}

// Runs `semdp ARGS` (ARGS is a shell-quoted string) and captures both streams.
inline CommandOutput RunSemdp(const std::string& args) {
  return RunShell(std::string(SEMDP_BINARY) + " " + args);
}

// A path under the temp directory, unique to this test process (semdp_<pid>_<name>); nothing is
// created there.
inline std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("semdp_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// The same path as a new, empty directory (whatever was there is removed first).
inline std::string FreshTempDir(const std::string& name) {
  const std::string dir = TempPath(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Starts `semdp ARGS` in the background, waits until the shell test `ready` holds (polled every
// 0.05 s for up to 120 s, however long a loaded machine takes to get there), sends it SIG
// ("TERM", "INT") and waits for it. Gives its exit status (-1 if none was seen), its stdout and
// its stderr (unless ARGS redirects them).
inline CommandOutput SignalSemdpWhen(const std::string& args, const std::string& ready,
                                     const char* sig) {
  // One group, so that RunShell's stderr redirection is the background command's too.
  CommandOutput r = RunShell(
      "{ " + std::string(SEMDP_BINARY) + " " + args + " & pid=$!; for i in $(seq 2400); do " +
      ready + " && break; sleep 0.05; done; kill -" + sig + " $pid; wait $pid; echo rc=$?; }");
  const size_t at = r.out.rfind("rc=");
  r.exit_code = at == std::string::npos ? -1 : std::atoi(r.out.c_str() + at + 3);
  if (at != std::string::npos) r.out.erase(at);
  return r;
}

inline int CountLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace semdp::testing
