#include "safeite/render/gait_video.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"
#include "safeite/render/frame_writer.hpp"
#include "safeite/render/gait_plot.hpp"
#include "safeite/render/gl_context.hpp"
#include "safeite/render/scene_renderer.hpp"

namespace safeite::render {

namespace {

// The strip's height for a view: tall enough for two readable panels.
int strip_height(int view_height) { return 2 * ((std::max(160, view_height / 2) + 1) / 2); }

void draw_cursor(Image& image, int x, int y0, int y1) {
  for (int y = y0; y < y1; ++y) {
    for (int dx = 0; dx < 2; ++dx) {
      if (x + dx < 0 || x + dx >= image.width) continue;
      std::uint8_t* p = image.pixel(x + dx, y);
      p[0] = 214, p[1] = 39, p[2] = 40;
    }
  }
}

void check_request(const VideoRequest& r) {
  if (r.views.empty() || r.views.size() > 2) throw InvalidArgument("a video shows 1 or 2 gaits side by side");
  if (r.width < 16 || r.height < 16 || r.width > 4096 || r.height > 4096)
    throw InvalidArgument("--size: each side must be 16..4096 pixels");
  if (r.strip && r.width < 200)
    throw InvalidArgument("--strip: the plot needs views at least 200 pixels wide");
  if (r.strip && r.scripts == nullptr) throw InvalidArgument("VideoRequest: a strip needs its script runner");
  for (const Recording* v : r.views) {
    if (v->frames() != r.views[0]->frames())
      throw InvalidArgument("the gaits of a video must have the same length");
  }
}

}  // namespace

void parse_size(const std::string& text, const std::string& what, int& width, int& height) {
  const Range pixels = Range::count(16, 4096);
  const auto x = text.find('x');
  std::optional<int> w, h;
  if (x != std::string::npos) {
    w = try_parse_number<int>(text.substr(0, x), pixels, nullptr);
    h = try_parse_number<int>(text.substr(x + 1), pixels, nullptr);
  }
  if (!w || !h) {
    throw InvalidArgument(what + ": expected WIDTHxHEIGHT with " + range_text<int>(pixels) +
                          " pixels each (e.g. 640x480), got '" + text + "'");
  }
  width = *w;
  height = *h;
}

VideoStats write_video(const sim::RobotModel& robot, const VideoRequest& request, const std::string& out) {
  check_request(request);
  const auto t0 = std::chrono::steady_clock::now();
  const OutputKind kind = output_kind(out);
  const int n = static_cast<int>(request.views.size());
  const int strip_h = request.strip ? strip_height(request.height) : 0;
  VideoStats stats;
  stats.width = request.width * n;
  stats.height = request.height + strip_h;
  std::unique_ptr<FrameWriter> writer;
  if (kind == OutputKind::kPng) {
    check_writable(out);
  } else {
    writer = std::make_unique<FrameWriter>(out, stats.width, stats.height, request.views[0]->fps);
  }
  auto title = [&](int i) {
    return i < static_cast<int>(request.titles.size()) ? request.titles[i] : request.views[i]->damage;
  };
  std::vector<PlotStrip> strips;
  for (int i = 0; i < n && request.strip; ++i) {
    const Recording& rec = *request.views[i];
    strips.push_back(gait_plot_strip(
        rec.trace, {request.threshold, title(i), rec.seconds, request.width, strip_h}, *request.scripts));
  }

  HeadlessContext context;
  const sim::ModelPtr render_model =
      model_for_offscreen(*request.views[0]->model, stats.width, request.height);
  SceneRenderer renderer(*render_model, font_scale_for(request.height));
  renderer.use_offscreen(true);
  std::vector<Player> players;
  for (const Recording* rec : request.views) players.emplace_back(*rec, robot.speed_body_id());

  const std::size_t frames = request.views[0]->frames();
  for (std::size_t f = kind == OutputKind::kPng ? frames - 1 : 0; f < frames; ++f) {
    for (int i = 0; i < n; ++i) {
      players[i].pose(f);
      Overlay overlay = frame_overlay(*request.views[i], f, request.threshold);
      overlay.title = title(i);
      if (i == 0) overlay.footer = request.footer;
      renderer.draw({request.width * i, 0, request.width, request.height}, *request.views[i]->model,
                    players[i], overlay);
    }
    Image frame = renderer.read({0, 0, stats.width, request.height});
    if (request.strip) {
      Image full(stats.width, stats.height);
      full.paste(frame, 0, 0);
      for (int i = 0; i < n; ++i) {
        const PlotStrip& s = strips[i];
        full.paste(s.image, request.width * i, request.height);
        const double t = static_cast<double>(f) / request.views[i]->fps;
        const double x = s.x_start + (s.x_end - s.x_start) * std::min(1.0, t / std::max(1e-9, s.seconds));
        draw_cursor(full, request.width * i + static_cast<int>(std::lround(x)), request.height, stats.height);
      }
      frame = std::move(full);
    }
    if (writer) {
      writer->write(frame);
    } else {
      write_png(out, frame);
    }
    ++stats.frames;
  }
  if (writer) writer->finish();
  stats.render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace safeite::render
