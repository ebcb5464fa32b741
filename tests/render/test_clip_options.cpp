// render::ClipOptions and its checks, which open no OpenGL context and start no ffmpeg for a .png
// (label unit): the request a clip is drawn with, what is refused before any long work, and where
// the force plot goes.
#include <gtest/gtest.h>

#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/render/clip_options.hpp"

namespace safeite::render {
namespace {

namespace fs = std::filesystem;

TEST(ClipOptions, TheRequestTakesTheSizeFpsAndLengthOrTheEpisodes) {
  ClipOptions o;
  o.size = "200x100";
  o.fps = 12.5;
  GaitVideoRequest r = clip_request(o, 4.0);
  EXPECT_EQ(r.width, 200);
  EXPECT_EQ(r.height, 100);
  EXPECT_DOUBLE_EQ(r.record.fps, 12.5);
  EXPECT_DOUBLE_EQ(r.record.seconds, 4.0) << "no --seconds: the gait's episode";
  o.seconds = 1.5;
  r = clip_request(o, 4.0);
  EXPECT_DOUBLE_EQ(r.record.seconds, 1.5);
  EXPECT_FALSE(r.compare);
  EXPECT_FALSE(r.strip);
}

TEST(ClipOptions, ABadSizeNamesItsFlag) {
  ClipOptions o;
  o.size = "big";
  o.size_flag = "--video-size";
  try {
    clip_request(o, 1.0);
    FAIL() << "a malformed size was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("--video-size"), std::string::npos) << e.what();
  }
}

TEST(ClipOptions, TheForcePlotIsBesideTheClip) {
  EXPECT_EQ(clip_plot_path("out/best.gif"), "out/best_force.png");
  EXPECT_EQ(clip_plot_path("best.mp4"), "best_force.png");
  EXPECT_EQ(clip_plot_path("/tmp/a.b/still.png"), "/tmp/a.b/still_force.png");
}

TEST(ClipOptions, WhatWouldFailAtTheEndIsRefusedFirst) {
  const fs::path dir = fs::path(SAFEITE_BINARY_DIR) / "test_render" / "clip_options";
  fs::create_directories(dir);
  ClipOptions o;
  EXPECT_NO_THROW(check_clip_output((dir / "still.png").string(), o));
  EXPECT_THROW(check_clip_output((dir / "clip.avi").string(), o), InvalidArgument);
  EXPECT_THROW(check_clip_output((dir / "no_such_folder" / "still.png").string(), o), IoError);
  o.size = "321x240";
  EXPECT_THROW(check_clip_output((dir / "clip.mp4").string(), o), InvalidArgument) << "odd MP4 width";
  o.size = "1x1";
  EXPECT_THROW(check_clip_output((dir / "still.png").string(), o), InvalidArgument);
}

}  // namespace
}  // namespace safeite::render
