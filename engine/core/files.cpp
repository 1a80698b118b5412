#include "engine/core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace semdp {

std::string ProjectRoot() {
  const char* root = std::getenv("SEMDP_ROOT");
  if (root != nullptr && root[0] != '\0') return root;
  return SEMDP_SOURCE_ROOT;
}

std::string AssetPath(const std::string& relative) {
  return ProjectRoot() + "/assets/" + relative;
}

namespace {

const char* FileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string ReadRegular(const std::string& path, long long max_bytes, ErrorKind kind) {
  auto fail = [&](const std::string& why) -> std::string { throw Error(kind, path + ": " + why); };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(errno == ENOENT ? "no such file" : std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string what = ::fstat(fd, &st) != 0 ? std::strerror(errno) : FileKind(st.st_mode);
    ::close(fd);
    return fail(std::string("cannot read ") + what + ", only regular files");
  }
  if (st.st_size > max_bytes) {
    ::close(fd);
    return fail("larger than the " + std::to_string(max_bytes >> 20) + " MiB read here");
  }
  std::string out(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "it shrank while being read";
      ::close(fd);
      return fail("cannot read: " + why);
    }
    done += static_cast<size_t>(n);
  }
  ::close(fd);
  return out;
}

}  // namespace

std::string ReadFile(const std::string& path, long long max_bytes) {
  return ReadRegular(path, max_bytes, ErrorKind::kRuntime);
}

std::string ReadUserFile(const std::string& path, long long max_bytes) {
  return ReadRegular(path, max_bytes, ErrorKind::kBadInput);
}

void CheckOutputPath(const std::string& path) {
  if (path.empty() || path.back() == '/') ThrowBadInput("'" + path + "' is not a file name");
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : path.substr(0, slash);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    ThrowBadInput("cannot write " + path + ": no directory " + dir);
  if (::access(dir.c_str(), W_OK) != 0)
    ThrowBadInput("cannot write " + path + ": " + std::strerror(errno));
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    ThrowBadInput("will not write " + path + ": it is " + FileKind(st.st_mode) +
                  " (only regular files are replaced)");
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  CheckOutputPath(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) ThrowRuntime("cannot write " + path + ": " + std::strerror(errno));
  const size_t written = std::fwrite(contents.data(), 1, contents.size(), f);
  const bool ok = written == contents.size() && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  std::fclose(f);
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    ThrowRuntime("cannot write " + path + ": " + reason);
  }
}

}  // namespace semdp
