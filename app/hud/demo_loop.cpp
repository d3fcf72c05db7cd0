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
bool apply_scene_key(char k, rt::KeyEdge edge, sim::Scenario& scenario) {
  if (edge == rt::KeyEdge::kUp) return false;
  if (k == 'o') scenario.toggle_barrier(0);
  if (k == 't') scenario.drop_triangle(0);
  return k == 'q';
}

}  // namespace

DemoResult run_demo(const sim::Track& track, const DemoOptions& o) {
  rt::SimRun run(track, o.run);
  const rt::SimCarConfig& cc = run.car().config();
  Hud hud(track);
  rt::OperatorScript script = o.script;
  std::unique_ptr<runlog::RunLogWriter> log;
  if (!o.log.empty()) {
    runlog::RunLogHeader h;
    h.track = track.name();
    h.seed = o.run.seed;
    h.policy = run.policy_name();
    log = std::make_unique<runlog::RunLogWriter>(o.log, h);
  }
  run.loop().set_observer([&](const rt::TickRecord& r) {
    hud.observe(r, run.session().world().ego().pose);
    if (log) log->write(r);
  });
  cv::VideoWriter video;
  const double fps = 1.0 / (cc.sim.physics_dt_s * cc.camera_period_steps);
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
  while (static_cast<int>(res.run.laps.size()) < o.laps && run.session().clock().now_s() < o.max_time_s) {
    const double t = run.session().clock().now_s();
    for (const rt::ScriptEvent& e : script.due(t)) {
      run.op().key(e.key, e.edge);
      if (apply_scene_key(e.key, e.edge, run.session().scenario())) res.quit = true;
    }
    if (res.quit) break;
    const rt::TickRecord& rec = run.tick();
    const sim::StepResult& step = run.car().last_step();
    if (step.lap_finished) res.run.laps.push_back(*step.lap_finished);
    if (!rec.new_frame) continue;
    // One HUD frame per camera frame.
    if (!o.headless || !o.video.empty() || !o.screenshot.empty()) last_img = hud.draw(run);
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
          run.op().key(it->first, rt::KeyEdge::kUp);
          it = held.erase(it);
        } else {
          ++it;
        }
      }
      if (key > 0) {
        const char k = static_cast<char>(key & 0xFF);
        const bool hold = k == 'g' || k == 'a' || k == 'd' || k == 'b';
        run.op().key(k, hold ? rt::KeyEdge::kDown : rt::KeyEdge::kTap);
        if (hold) held[k] = hold_frames;
        if (apply_scene_key(k, rt::KeyEdge::kTap, run.session().scenario())) res.quit = true;
      }
    }
  }
  if (!o.screenshot.empty() && !shot_taken && !last_img.empty() && !cv::imwrite(o.screenshot, last_img))
    throw std::runtime_error("cannot write screenshot " + o.screenshot);
  res.end_t_s = run.session().clock().now_s();
  return res;
}

}  // namespace sp::hud
