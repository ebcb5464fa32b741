#pragma once
// Writes video frames: an MP4 (H.264) or GIF through an ffmpeg child process fed raw RGB on a pipe,
// made deterministic (bit-exact flags, one thread, no metadata: the same frames give the same
// bytes). The file appears only when complete (written as "<path>.partial", then renamed); a
// failure removes the partial file. Missing ffmpeg or an unwritable path is a RenderError/IoError
// raised by the constructor, before any frame is rendered.

#include <string>

#include "safeite/core/child_process.hpp"
#include "safeite/render/image.hpp"

namespace safeite::render {

enum class OutputKind { kMp4, kGif, kPng };
// From the file name's extension (.mp4, .gif, .png); InvalidArgument otherwise.
OutputKind output_kind(const std::string& path);
// Throws RenderError "ffmpeg not found ... apt-get install ffmpeg" unless ffmpeg is on PATH.
std::string find_ffmpeg();
// Throws IoError if a file cannot be created at `path` (its folder missing or read-only).
void check_writable(const std::string& path);

class FrameWriter {
 public:
  // MP4 needs even width and height (InvalidArgument otherwise).
  FrameWriter(const std::string& path, int width, int height, double fps);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void write(const Image& frame);
  // Waits for ffmpeg and moves the file into place; RenderError with ffmpeg's message on failure.
  void finish();

 private:
  void abort();
  std::string path_, partial_, log_;
  int width_, height_;
  ChildProcess ffmpeg_;
};

}  // namespace safeite::render
