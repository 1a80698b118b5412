#include "ui/io/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"

namespace semdp::ui {
namespace {

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void WritePngAtomic(const std::string& path, const std::vector<uint8_t>& rgb, int w, int h) {
  if (rgb.size() != 3 * static_cast<size_t>(w) * h) ThrowRuntime("image buffer has the wrong size");
  std::string png;
  // Rows come bottom-up: start at the last row and walk backwards with a negative stride.
  const int ok = stbi_write_png_to_func(AppendBytes, &png, w, h, 3,
                                        rgb.data() + 3 * static_cast<size_t>(w) * (h - 1), -3 * w);
  if (!ok) ThrowRuntime("could not encode the PNG for " + path);
  WriteFileAtomic(path, png);
}

std::vector<uint8_t> ReadPng(const std::string& path, int* w, int* h) {
  int n = 0;
  unsigned char* data = stbi_load(path.c_str(), w, h, &n, 3);
  if (data == nullptr) ThrowRuntime("cannot read image " + path + ": " + stbi_failure_reason());
  std::vector<uint8_t> out(data, data + 3 * static_cast<size_t>(*w) * *h);
  stbi_image_free(data);
  return out;
}

std::string FindOnPath(const std::string& program) {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= path.size()) {
    const size_t colon = path.find(':', start);
    const std::string dir =
        path.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const std::string full = (dir.empty() ? "." : dir) + "/" + program;
    if (access(full.c_str(), X_OK) == 0) return full;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

namespace {

// An MP4 that ffmpeg finished: top-level boxes that tile the file exactly, with "ftyp" and the
// index "moov" among them (a full disk or a killed ffmpeg leaves no moov, or a torn box).
bool Mp4IsComplete(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  bool ftyp = false, moov = false, ok = true;
  unsigned char h[16];
  for (;;) {
    const size_t n = std::fread(h, 1, 8, f);
    if (n == 0) break;
    if (n != 8) {
      ok = false;
      break;
    }
    uint64_t size = (uint64_t(h[0]) << 24) | (uint64_t(h[1]) << 16) | (uint64_t(h[2]) << 8) | h[3];
    const std::string type(reinterpret_cast<char*>(h + 4), 4);
    uint64_t header = 8;
    if (size == 1) {  // a 64-bit size follows
      if (std::fread(h + 8, 1, 8, f) != 8) {
        ok = false;
        break;
      }
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | h[i];
      header = 16;
    }
    if (size < header) {
      ok = false;
      break;
    }
    ftyp = ftyp || type == "ftyp";
    moov = moov || type == "moov";
    if (std::fseek(f, static_cast<long>(size - header), SEEK_CUR) != 0) {
      ok = false;
      break;
    }
    const long at = std::ftell(f);
    std::fseek(f, 0, SEEK_END);
    const long end = std::ftell(f);
    if (at > end) {
      ok = false;
      break;
    }
    std::fseek(f, at, SEEK_SET);
  }
  std::fclose(f);
  return ok && ftyp && moov;
}

}  // namespace

void CheckWritable(const std::string& path) {
  CheckOutputPath(path);
}

VideoWriter::VideoWriter(const std::string& path, int w, int h, int fps)
    : path_(path),
      tmp_path_(path + ".partial"),
      // ffmpeg's own messages go to a file (in the temporary directory, not beside a video
      // that may be on a full disk) and into our one error line when it fails.
      ffmpeg_log_((std::filesystem::temp_directory_path() /
                   ("semdp-ffmpeg-" + std::to_string(::getpid()) + ".log"))
                      .string()),
      width_(w),
      height_(h) {
  if (w % 2 != 0 || h % 2 != 0)
    ThrowBadInput("video width and height must be even (H.264 yuv420p)");
  if (fps < 1 || fps > 240) ThrowBadInput("--fps must be within 1..240");
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) ThrowRuntime("ffmpeg is not installed (apt-get install ffmpeg)");
  CheckWritable(path);
  const std::string cmd = Quote(ffmpeg) + " -hide_banner -loglevel error -y -f rawvideo" +
                          " -pix_fmt rgb24 -s " + std::to_string(w) + "x" + std::to_string(h) +
                          " -r " + std::to_string(fps) + " -i - -vf vflip -c:v libx264" +
                          " -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart" +
                          " -f mp4 " + Quote(tmp_path_) + " 2>" + Quote(ffmpeg_log_);
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg is reported by fwrite, not a signal
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) ThrowRuntime("cannot start ffmpeg: " + std::string(std::strerror(errno)));
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) {
    pclose(pipe_);
    std::remove(tmp_path_.c_str());
  }
  std::remove(ffmpeg_log_.c_str());
}

std::string VideoWriter::FfmpegSaid() const {
  std::ifstream in(ffmpeg_log_);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "" : " (ffmpeg: " + last.substr(0, 200) + ")";
}

void VideoWriter::AddFrame(const std::vector<uint8_t>& rgb) {
  if (rgb.size() != 3 * static_cast<size_t>(width_) * height_)
    ThrowRuntime("video frame has the wrong size");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
    ThrowRuntime("ffmpeg stopped taking frames" + FfmpegSaid());
  ++frames_;
}

void VideoWriter::Finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp_path_.c_str());
    ThrowRuntime("ffmpeg failed writing " + path_ + FfmpegSaid());
  }
  if (!Mp4IsComplete(tmp_path_)) {
    std::remove(tmp_path_.c_str());
    ThrowRuntime("ffmpeg left an incomplete video; nothing written at " + path_ + FfmpegSaid());
  }
  CheckOutputPath(path_);  // still nothing but a regular file there
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    ThrowRuntime("cannot rename " + tmp_path_ + " to " + path_ + ": " + why);
  }
}

}  // namespace semdp::ui
