#pragma once
// A headless OpenGL context for MuJoCo's renderer: EGL on Mesa's surfaceless platform, rendering
// in software (llvmpipe) with no display and no GPU. libEGL is opened at run time (dlopen), so the
// safe-ite binary starts on machines without it and only `render` needs it; a missing piece is a
// RenderError naming the Debian package to install.

#include "safeite/core/error.hpp"

namespace safeite::render {

// Rendering is impossible here (no GL, no ffmpeg) or failed.
class RenderError : public Error {
 public:
  using Error::Error;
};

class HeadlessContext {
 public:
  // Creates the context and makes it current on this thread.
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

 private:
  struct Egl;
  static void close(Egl*& egl);
  Egl* egl_ = nullptr;
};

}  // namespace safeite::render
