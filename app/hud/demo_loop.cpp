#include "app/hud/demo_loop.h"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "app/hud/hud.h"
#include "app/runlog/run_log.h"

namespace sp::hud {

namespace {

/// Keys that act on the scenario or the app rather than the operator's controls.
bool apply_scene_key(char k, app::KeyEdge edge, sim::Scenario& scenario) {
  if (edge == app::KeyEdge::kUp) return false;
  if (k == 'o') scenario.toggle_barrier(0);
  if (k == 't') scenario.drop_triangle(0);
  return k == 'q';
}

}  // namespace

DemoResult run_demo(const sim::Track& track, const DemoOptions& o) {
  sim::SimConfig sc;
  sc.seed = o.seed;
  app::DrivingStack stack(track, sc, o.config, app::make_parts(track, o.stack));
  Hud hud(track);
  app::OperatorScript script = o.script;
  std::unique_ptr<runlog::RunLogWriter> log;
  if (!o.log.empty()) {
    runlog::RunLogHeader h;
    h.track = track.name();
    h.seed = o.seed;
    h.policy = o.stack.policy;
    log = std::make_unique<runlog::RunLogWriter>(o.log, h);
  }
  stack.set_observer([&](const app::TickRecord& r) {
    hud.observe(r);
    if (log) log->write(r);
  });
  cv::VideoWriter video;
  const double fps = 1.0 / (sc.physics_dt_s * o.config.camera_period_steps);
  const char* window = "speedpilot demo";
  if (!o.headless) cv::namedWindow(window, cv::WINDOW_AUTOSIZE);
  DemoResult res;
  bool shot_taken = false;
  cv::Mat last_img;
  // Window mode: held keys from highgui's autorepeat (no key-up events): released this many
  // camera frames after the last repeat.
  std::map<char, int> held;
  const int hold_frames = 6;
  auto wall_next = std::chrono::steady_clock::now();
  while (static_cast<int>(res.run.laps.size()) < o.laps && stack.session().clock().now_s() < o.max_time_s) {
    const double t = stack.session().clock().now_s();
    for (const app::ScriptEvent& e : script.due(t)) {
      stack.op().key(e.key, e.edge);
      if (apply_scene_key(e.key, e.edge, stack.session().scenario())) res.quit = true;
    }
    if (res.quit) break;
    const sim::StepResult& step = stack.tick();
    if (step.lap_finished) res.run.laps.push_back(*step.lap_finished);
    if (!stack.inputs().supervisor.frame.sequence || stack.inputs().tick % o.config.camera_period_steps != 0) continue;
    // One HUD frame per camera frame.
    if (!o.headless || !o.video.empty() || !o.screenshot.empty()) last_img = hud.draw(stack);
    if (!o.video.empty()) {
      if (!video.isOpened() &&
          !video.open(o.video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, last_img.size()))
        throw std::runtime_error("cannot write video " + o.video + " (MJPG .avi)");
      video.write(last_img);
      ++res.video_frames;
    }
    if (!o.screenshot.empty() && !shot_taken && t >= o.screenshot_t_s) {
      if (!cv::imwrite(o.screenshot, last_img)) throw std::runtime_error("cannot write screenshot " + o.screenshot);
      shot_taken = true;
    }
    if (!o.headless) {
      cv::imshow(window, last_img);
      wall_next += std::chrono::microseconds(static_cast<long>(1e6 / fps));
      const auto now = std::chrono::steady_clock::now();
      const int wait_ms = std::max<int>(1, static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(wall_next - now).count()));
      const int key = cv::waitKey(wait_ms);
      for (auto it = held.begin(); it != held.end();) {
        if (--it->second <= 0) {
          stack.op().key(it->first, app::KeyEdge::kUp);
          it = held.erase(it);
        } else {
          ++it;
        }
      }
      if (key > 0) {
        const char k = static_cast<char>(key & 0xFF);
        const bool hold = k == 'g' || k == 'a' || k == 'd' || k == 'b';
        stack.op().key(k, hold ? app::KeyEdge::kDown : app::KeyEdge::kTap);
        if (hold) held[k] = hold_frames;
        if (apply_scene_key(k, app::KeyEdge::kTap, stack.session().scenario())) res.quit = true;
      }
    }
  }
  if (!o.screenshot.empty() && !shot_taken && !last_img.empty() && !cv::imwrite(o.screenshot, last_img))
    throw std::runtime_error("cannot write screenshot " + o.screenshot);
  res.end_t_s = stack.session().clock().now_s();
  return res;
}

}  // namespace sp::hud
