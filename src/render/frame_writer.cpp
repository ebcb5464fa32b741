#include "safeite/render/frame_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/render/gl_context.hpp"

namespace safeite::render {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string read_log(const std::string& path) {
  try {
    std::string text = io::read_file(path);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text.size() > 600 ? text.substr(text.size() - 600) : text;
  } catch (const Error&) {
    return "";
  }
}

}  // namespace

OutputKind output_kind(const std::string& path) {
  const std::string p = lower(path);
  if (ends_with(p, ".mp4")) return OutputKind::kMp4;
  if (ends_with(p, ".gif")) return OutputKind::kGif;
  if (ends_with(p, ".png")) return OutputKind::kPng;
  throw InvalidArgument("--out '" + path + "': expected a file name ending in .mp4, .gif or .png");
}

std::string find_ffmpeg() {
  if (const char* env = std::getenv("SAFEITE_FFMPEG"); env != nullptr && *env != '\0') {
    if (access(env, X_OK) != 0)
      throw RenderError(std::string("SAFEITE_FFMPEG=") + env + ": not an executable");
    return env;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw RenderError(
      "ffmpeg not found on PATH: videos (.mp4, .gif) are encoded by ffmpeg (apt-get install ffmpeg); "
      "a .png still needs no ffmpeg");
}

void check_writable(const std::string& path) {
  const std::string probe = path + ".partial";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError(path + ": cannot write here (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

FrameWriter::FrameWriter(const std::string& path, int width, int height, double fps)
    : path_(path), partial_(path + ".partial"), log_(path + ".ffmpeg.log"), width_(width), height_(height) {
  const OutputKind kind = output_kind(path);
  if (kind == OutputKind::kPng) throw InvalidArgument("FrameWriter: a .png is one still (write_png)");
  if (kind == OutputKind::kMp4 && (width % 2 != 0 || height % 2 != 0))
    throw InvalidArgument("--size: an MP4 needs an even width and height, got " + std::to_string(width) +
                          "x" + std::to_string(height));
  const std::string ffmpeg = find_ffmpeg();
  check_writable(path);
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args = {ffmpeg,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-r",
                                   rate,
                                   "-i",
                                   "-",
                                   "-threads",
                                   "1",
                                   "-fflags",
                                   "+bitexact",
                                   "-flags",
                                   "+bitexact",
                                   "-map_metadata",
                                   "-1"};
  if (kind == OutputKind::kMp4) {
    for (const char* a :
         {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One palette of 64 colours for the whole clip (two passes inside ffmpeg), light ordered
    // dithering: a third smaller than 256 colours at the same look.
    for (const char* a : {"-filter_complex",
                          "split[a][b];[a]palettegen=max_colors=64:stats_mode=full[p];[b][p]paletteuse="
                          "dither=bayer:bayer_scale=3",
                          "-loop", "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.push_back(partial_);

  // stdout is unused; stderr goes to a log read back for the message when ffmpeg fails. In our
  // process group: a Ctrl-C at the terminal stops it with us.
  ChildOptions streams;
  streams.in = ChildStream::pipe();
  streams.out = ChildStream::null();
  streams.err = ChildStream::file(log_);
  streams.own_process_group = false;
  ffmpeg_ = ChildProcess::spawn(args, streams);
  if (const auto& status = ffmpeg_.status()) {
    ::unlink(log_.c_str());
    throw RenderError(ffmpeg + ": cannot start: it " + status->text());
  }
}

FrameWriter::~FrameWriter() { abort(); }

void FrameWriter::abort() {
  if (ffmpeg_.pid() < 0 || ffmpeg_.status()) return;
  ffmpeg_.terminate(0.0);
  ::unlink(partial_.c_str());
  ::unlink(log_.c_str());
}

void FrameWriter::write(const Image& frame) {
  if (ffmpeg_.stdin_fd() < 0) throw StateError("FrameWriter::write after finish");
  if (frame.width != width_ || frame.height != height_)
    throw InvalidArgument("FrameWriter: frame of the wrong size");
  // A dead ffmpeg gives EPIPE here, never a SIGPIPE that would kill safe-ite.
  if (write_all_no_sigpipe(ffmpeg_.stdin_fd(), frame.rgb.data(), frame.rgb.size()) != 0) {
    const std::string message = read_log(log_);
    abort();
    throw RenderError("ffmpeg stopped taking frames for " + path_ + (message.empty() ? "" : ": " + message));
  }
}

void FrameWriter::finish() {
  if (ffmpeg_.stdin_fd() < 0) return;
  ffmpeg_.close_stdin();
  const ExitStatus status = ffmpeg_.wait();
  const std::string message = read_log(log_);
  ::unlink(log_.c_str());
  if (!status.success()) {
    ::unlink(partial_.c_str());
    throw RenderError("ffmpeg failed to encode " + path_ + (message.empty() ? "" : ": " + message));
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw IoError(path_ + ": cannot move the finished video into place (" + std::strerror(errno) + ")");
}

}  // namespace safeite::render
