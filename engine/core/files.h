// Files: the project root, reading whole files, and atomic writes (write a temporary file in
// the same directory, then rename), so that a crash never leaves half a file behind.
#pragma once

#include <string>

namespace semdp {

// The directory holding assets/ and shaders/: $SEMDP_ROOT if set, else the source tree the
// program was built from.
std::string ProjectRoot();
std::string AssetPath(const std::string& relative);

// Throws semdp::Error (runtime) with the path and the reason on failure.
std::string ReadFile(const std::string& path);
void WriteFileAtomic(const std::string& path, const std::string& contents);

}  // namespace semdp
