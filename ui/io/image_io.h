// Images and videos out of the renderer: PNG files and an H.264 stream through ffmpeg. Both are
// written to a temporary file beside the target and renamed when complete.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace semdp::ui {

// rgb: rows bottom-up, as glReadPixels gives them. Throws semdp::Error on failure.
void WritePngAtomic(const std::string& path, const std::vector<uint8_t>& rgb, int width,
                    int height);

// Reads a PNG as RGB rows top-down (for tests and tools). Throws semdp::Error.
std::vector<uint8_t> ReadPng(const std::string& path, int* width, int* height);

// The ffmpeg executable on PATH, or "" if there is none.
std::string FindOnPath(const std::string& program);

// Checks that `path` can be created (its directory exists and is writable) without leaving a
// file behind. Throws semdp::Error (bad input) naming the path and the reason.
void CheckWritable(const std::string& path);

class VideoWriter {
 public:
  // Starts ffmpeg writing H.264 (yuv420p) to a temporary file beside `path`. Throws
  // semdp::Error (runtime) if ffmpeg is missing. Width and height must be even.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();  // an unfinished video is removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void AddFrame(const std::vector<uint8_t>& rgb_bottom_up);
  // Waits for ffmpeg, checks that the MP4 is complete (its index written) and renames it into
  // place. Throws, leaving nothing at `path`, if ffmpeg failed or the file is incomplete.
  void Finish();
  int frames() const { return frames_; }

 private:
  std::string FfmpegSaid() const;  // " (ffmpeg: its last message)" or ""

  std::string path_, tmp_path_, ffmpeg_log_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace semdp::ui
