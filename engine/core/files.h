// Files: the project root, reading whole files, and atomic writes (write a temporary file in
// the same directory, then rename), so that a crash never leaves half a file behind.
#pragma once

#include <string>

namespace semdp {

// The directory holding assets/ and shaders/: $SEMDP_ROOT if set, else the source tree the
// program was built from.
std::string ProjectRoot();
std::string AssetPath(const std::string& relative);

// Whole files, from regular files only (never a FIFO, device or directory, which could block
// or never end) of at most `max_bytes`.
constexpr long long kMaxUserFileBytes = 256LL << 20;  // checkpoints, scripts, settings, logs
// The project's own files (assets, shaders): throws semdp::Error (runtime) on failure.
std::string ReadFile(const std::string& path, long long max_bytes = kMaxUserFileBytes);
// A file the user named: throws semdp::Error (bad input) for a missing, special, oversized or
// unreadable file, with the path and the reason in one line.
std::string ReadUserFile(const std::string& path, long long max_bytes = kMaxUserFileBytes);
// An output path: a file name in an existing, writable directory, and nothing there yet or a
// regular file (never a device, FIFO, socket or directory, which would be replaced). Throws
// semdp::Error (bad input) naming the path and the reason.
void CheckOutputPath(const std::string& path);
// Writes a temporary file beside `path`, then renames it over `path` (checked as above).
void WriteFileAtomic(const std::string& path, const std::string& contents);

}  // namespace semdp
