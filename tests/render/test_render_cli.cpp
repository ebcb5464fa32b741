// `safe-ite render`, `eval --plot` and `view` through the real binary: outputs, determinism,
// --compare, and clear errors for bad inputs (unknown cell, trial not in the log, unwritable
// output, missing ffmpeg, no display).
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/render/image.hpp"

namespace cli {
namespace {

using safeite::render::Image;
using safeite::render::read_png;

// Pixels of the robot (light grey) in the central square of half-size r around (cx, cy): the
// floor is dark blue-grey and the overlay sits in the corners.
int robot_pixels(const Image& im, int cx, int cy, int r) {
  int n = 0;
  for (int y = cy - r; y < cy + r; ++y)
    for (int x = cx - r; x < cx + r; ++x) {
      const auto* p = im.pixel(x, y);
      n += p[0] > 150 && p[1] > 150 && p[2] > 140;
    }
  return n;
}

std::size_t first_filled_cell(const fs::path& map) {
  return safeite::qd::load_archive(map.string()).archive.filled_cells().front();
}

class Render : public Cli {};

TEST_F(Render, StillFromAMapCellIsDeterministicAndShowsTheRobot) {
  const auto d = fresh("still");
  const std::string args = kBin + " render --map " + map_.string() + " --cell " +
                           std::to_string(first_filled_cell(map_)) + " --size 160x120 --seconds 0.5 --out ";
  const auto a = run(args + (d / "a.png").string(), d);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("wrote"), std::string::npos);
  ASSERT_EQ(run(args + (d / "b.png").string(), d).code, 0);
  EXPECT_EQ(safeite::io::read_file((d / "a.png").string()), safeite::io::read_file((d / "b.png").string()));
  const Image im = read_png((d / "a.png").string());
  EXPECT_EQ(im.width, 160);
  EXPECT_EQ(im.height, 120);
  EXPECT_GT(robot_pixels(im, 80, 60, 20), 40);
}

TEST_F(Render, CompareShowsBothRobots) {
  const auto d = fresh("compare");
  const auto r =
      run(kBin + " render --map " + map_.string() + " --best --damage locked_hip --compare --size 160x120" +
              " --seconds 0.5 --out " + (d / "c.png").string(),
          d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("intact"), std::string::npos);
  EXPECT_NE(r.out.find("locked_hip"), std::string::npos);
  const Image im = read_png((d / "c.png").string());
  ASSERT_EQ(im.width, 320);
  EXPECT_GT(robot_pixels(im, 80, 60, 20), 40);
  EXPECT_GT(robot_pixels(im, 240, 60, 20), 40);
  const auto no_damage =
      run(kBin + " render --map " + map_.string() + " --best --compare --out " + (d / "x.png").string(), d);
  EXPECT_EQ(no_damage.code, 1);
  EXPECT_NE(no_damage.err.find("--compare"), std::string::npos) << no_damage.err;
}

TEST_F(Render, VideosAreByteIdenticalAndHaveAStrip) {
  const auto d = fresh("video");
  const std::string args =
      kBin + " render --map " + map_.string() + " --best --size 200x120 --fps 10 --seconds 0.4 ";
  for (const char* ext : {"mp4", "gif"}) {
    const auto a = run(args + "--strip --out " + (d / "a.").string() + ext, d);
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_NE(a.out.find("5 frames, 200x280"), std::string::npos) << a.out;  // strip: 160 px under the view
    ASSERT_EQ(run(args + "--strip --out " + (d / "b.").string() + ext, d).code, 0);
    EXPECT_EQ(safeite::io::read_file((d / "a.").string() + ext),
              safeite::io::read_file((d / "b.").string() + ext))
        << ext;
    EXPECT_FALSE(fs::exists((d / "a.").string() + ext + ".partial"));
  }
}

TEST_F(Render, BadInputsGiveClearErrors) {
  const auto d = fresh("bad");
  auto expect_error = [&](const std::string& args, const std::string& needle, const std::string& env = "") {
    const auto r = run(kBin + " render " + args, d, env);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  };
  const auto archive = safeite::qd::load_archive(map_.string()).archive;
  std::size_t empty = 0;
  while (archive.occupied(empty)) ++empty;
  expect_error("--map " + map_.string() + " --cell " + std::to_string(empty) + " --out x.png", "is empty");
  expect_error("--map " + map_.string() + " --cell 99999 --out x.png", "is not in the map");
  expect_error("--map " + map_.string() + " --best --out /nonexistent/dir/x.png", "cannot write here");
  expect_error("--map " + map_.string() + " --best --out x.avi", ".mp4, .gif or .png");
  expect_error("--map " + map_.string() + " --best --size 640 --out x.png", "WIDTHxHEIGHT");
  expect_error("--map " + map_.string() + " --best --size 161x120 --out x.mp4", "even width");
  expect_error("--map " + map_.string() + " --best --out x.mp4", "apt-get install ffmpeg",
               "PATH=/nonexistent");
  // No EGL vendor (as without libegl-mesa0): the error names the packages.
  expect_error(
      "--map " + map_.string() + " --best --size 96x64 --seconds 0.2 --out " + (d / "nogl.png").string(),
      "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri",
      "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  expect_error("--params 0.5,0.5 --out x.png", "expected 37 values");
  expect_error("--out x.png", "exactly one gait source");

  // A log of 3 trials: trial 4 is not in it.
  const auto log = d / "run.jsonl";
  const auto a =
      run(kBin + " adapt --map " + map_.string() +
              " --algo site --damage locked_hip --trials 3 --seed 1 --quiet" + " --log " + log.string(),
          d);
  ASSERT_EQ(a.code, 0) << a.err;
  expect_error("--log " + log.string() + " --trial 4 --out x.png", "trial 4 is not in the log");
  const auto ok = run(kBin + " render --log " + log.string() +
                          " --trial 3 --size 96x64 --seconds 0.2 --out " + (d / "t.png").string(),
                      d);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("locked_hip"), std::string::npos) << ok.out;  // the log's damage
}

TEST_F(Render, VideosOfAnExperimentFolder) {
  const auto d = fresh("videos");
  for (const char* algo : {"site", "ite"}) {
    const auto folder = d / "logs" / "locked_hip" / algo;
    fs::create_directories(folder);
    const auto r = run(kBin + " adapt --map " + map_.string() + " --algo " + algo +
                           " --damage locked_hip --trials 3 --seed 1 --quiet --log " +
                           (folder / "map1_rep1.jsonl").string(),
                       d);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto r = run(kBin + " videos " + d.string() + " --size 96x64 --fps 5 --seconds 0.4", d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto index = nlohmann::json::parse(safeite::io::read_file((d / "videos" / "index.json").string()));
  ASSERT_GE(index.size(), 1u);  // IT&E always has a best trial; sIT&E only if a trial was safe
  bool has_ite = false;
  for (const auto& e : index) {
    EXPECT_TRUE(fs::exists(d / "videos" / e["video"].get<std::string>()));
    EXPECT_TRUE(fs::exists(d / "videos" / e["plot"].get<std::string>()));
    has_ite = has_ite || e["algorithm"] == "ite";
    if (e["algorithm"] == "site") {
      EXPECT_TRUE(e["logged_safe"].get<bool>());
    }
  }
  EXPECT_TRUE(has_ite);
  EXPECT_NE(safeite::io::read_file((d / "videos" / "index.md").string()).find("## locked_hip"),
            std::string::npos);
  // The results page section links the copied clips.
  const auto md = run(std::string(SAFEITE_PYTHON_FOR_TESTS) + " " + kSrc + "/scripts/videos_md.py " +
                          d.string() + " " + (d / "page").string() + " results",
                      d);
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_NE(md.out.find("results_videos/locked_hip_ite.gif"), std::string::npos) << md.out;
  EXPECT_TRUE(fs::exists(d / "page" / "results_videos" / "locked_hip_ite.gif"));
  EXPECT_EQ(run(kBin + " videos " + (d / "nope").string(), d).code, 1);
}

TEST_F(Render, AdaptVideoAndReportVideos) {
  const auto d = fresh("adapt_video");
  const std::string adapt =
      kBin + " adapt --map " + map_.string() + " --algo site --damage locked_hip --trials 3 --seed 1 ";
  // Refused before the first trial: no log is created.
  for (const auto& [video, message] :
       {std::pair<std::string, std::string>{"x.avi", "expected a file name ending in .gif"},
        {"nodir/x.gif", "cannot write here"},
        {"x.mp4 --video-size 97x64", "even width and height"}}) {
    const auto r =
        run(adapt + "--log " + (d / "refused.jsonl").string() + " --video " + (d / video).string(), d);
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "refused.jsonl"));
  }
  const auto r = run(adapt + "--json --log " + (d / "run.jsonl").string() + " --video " +
                         (d / "best.png").string() + " --video-size 96x64 --video-seconds 0.3",
                     d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NO_THROW(nlohmann::json::parse(r.out));  // stdout stays one JSON object
  const auto summary = nlohmann::json::parse(r.out);
  if (!summary["best_safe"].is_null()) {
    EXPECT_TRUE(fs::exists(d / "best.png"));
    EXPECT_TRUE(fs::exists(d / "best_force.png"));
  } else {
    EXPECT_NE(r.err.find("has no safe trial"), std::string::npos) << r.err;
  }
  // report --videos on a folder without runs.csv fails before any clip (the report comes first).
  EXPECT_NE(run(kBin + " report " + d.string() + " --videos", d).code, 0);
}

TEST_F(Render, EvalPlot) {
  const auto d = fresh("plot");
  const auto r = run(kBin + " eval --reference --damage locked_hip --duration 1 --threshold 1.6 --plot " +
                         (d / "p.png").string(),
                     d);
  ASSERT_EQ(r.code, 0) << r.err;
  const Image im = read_png((d / "p.png").string());
  EXPECT_EQ(im.width, 900);
  EXPECT_EQ(im.height, 500);
  const auto bad = run(kBin + " eval --random --count 3 --plot " + (d / "q.png").string(), d);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--plot"), std::string::npos);
}

TEST_F(Render, ViewNeedsADisplayAndOpensAWindowUnderXvfb) {
  const auto d = fresh("view");
  const auto headless = run(kBin + " view " + map_.string(), d, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(headless.code, 1);
  EXPECT_NE(headless.err.find("no display"), std::string::npos) << headless.err;
  if (std::system("command -v xvfb-run > /dev/null") != 0)
    GTEST_SKIP() << "xvfb-run not installed (apt-get install xvfb)";
  const auto shot = d / "window.png";
  const auto r = run("xvfb-run -a -s '-screen 0 640x480x24' " + kBin + " view " + map_.string() +
                         " --size 200x150 --exit-after 5 --screenshot " + shot.string(),
                     d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("space pause"), std::string::npos);  // the keys are printed
  const Image im = read_png(shot.string());
  EXPECT_EQ(im.width, 200);
  EXPECT_GT(robot_pixels(im, 100, 75, 25), 40);
  // across a gap: the intact and the damaged robot both across it; a bad profile fails before any window
  const auto gap = run("xvfb-run -a -s '-screen 0 640x480x24' " + kBin + " view " + map_.string() +
                           " --damage locked_hip --gap gap-medium --seed 3 --size 200x150 --exit-after 2",
                       d);
  ASSERT_EQ(gap.code, 0) << gap.err;
  EXPECT_NE(gap.out.find("intact + gap-medium; 'd': locked_hip + gap-medium"), std::string::npos) << gap.out;
  const auto bad =
      run(kBin + " view " + map_.string() + " --gap no_such_gap", d, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(bad.code, 1) << bad.err;
  EXPECT_NE(bad.err.find("no_such_gap"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace cli
