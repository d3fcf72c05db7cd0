// Writes the camera pictures of docs/camera.md: the approach to a closed and an open barrier,
// the warning triangle, a stopped lead car (at 40, 25 and 12 m) and one frame per weather.
//   build/bin/camera_pictures [--track assets/tracks/test_track.yaml] [--out docs/img]
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <string>

#include "track_sim/camera_renderer.h"
#include "track_sim/world.h"

namespace {

using sp::sim::Appearance;
using sp::sim::CameraRenderer;
using sp::sim::Track;
using sp::sim::World;

cv::Mat labelled(const cv::Mat& img, const std::string& text) {
  cv::Mat out = img.clone();
  cv::rectangle(out, {0, 0, out.cols, 16}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(out, text, {4, 12}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return out;
}

cv::Mat row(const std::vector<cv::Mat>& imgs) {
  cv::Mat out;
  cv::hconcat(imgs, out);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string track_file = "assets/tracks/test_track.yaml", out = "docs/img";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--track") track_file = argv[i + 1];
    else if (k == "--out") out = argv[i + 1];
  }
  const Track track = Track::load(track_file);
  World world(track, {});
  CameraRenderer cam(track);
  cam.set_appearance(Appearance::neutral(1));
  const double bs = track.spec().barriers.at(0).s_m;
  auto approach = [&](double s_obj, double dist_m) {
    world.reset_ego(s_obj - dist_m - 2.15 - 0.5, 0.0, 0.0);  // camera dist_m before the object
    return world.ego().pose;
  };
  // Barrier closed / open at 40, 25, 12 m; the arm is swung to its target instantly.
  for (int closed = 0; closed < 2; ++closed) {
    world.set_barrier_target(0, closed ? 0.0 : 1.0);
    for (int k = 0; k < 400; ++k) world.step({}, 0.01);
    std::vector<cv::Mat> imgs;
    for (double d : {40.0, 25.0, 12.0}) {
      const auto pose = approach(bs, d);
      imgs.push_back(labelled(cam.render(pose, sp::sim::capture_scene(world, track), 0),
                              std::string("barrier ") + (closed ? "closed " : "open ") + std::to_string(static_cast<int>(d)) + " m"));
    }
    cv::imwrite(out + (closed ? "/camera_barrier_closed.png" : "/camera_barrier_open.png"), row(imgs));
  }
  world.set_barrier_target(0, 1.0);
  for (int k = 0; k < 400; ++k) world.step({}, 0.01);
  {
    world.place_triangle(0);
    const double ts = track.spec().triangles.at(0).s_m;
    std::vector<cv::Mat> imgs;
    for (double d : {40.0, 25.0, 12.0})
      imgs.push_back(labelled(cam.render(approach(ts, d), sp::sim::capture_scene(world, track), 0),
                              "triangle " + std::to_string(static_cast<int>(d)) + " m"));
    cv::imwrite(out + "/camera_triangle.png", row(imgs));
    world.remove_triangle(0);
  }
  {
    const double ls = 150.0;
    world.spawn_lead(ls, 0.0);
    std::vector<cv::Mat> imgs;
    for (double d : {40.0, 25.0, 12.0}) {
      const auto pose = approach(ls - 2.1, d);
      imgs.push_back(labelled(cam.render(pose, sp::sim::capture_scene(world, track), 0),
                              "lead car stopped " + std::to_string(static_cast<int>(d)) + " m"));
    }
    cv::imwrite(out + "/camera_lead_car.png", row(imgs));
    world.despawn_lead();
  }
  {
    // Weather variants: the first seeds drawing each weather, on the chicane.
    std::vector<cv::Mat> imgs;
    for (auto w : {sp::sim::Weather::Clear, sp::sim::Weather::Haze, sp::sim::Weather::Rain, sp::sim::Weather::Wet}) {
      for (std::uint64_t seed = 1; seed < 500; ++seed) {
        const Appearance a = Appearance::draw(seed);
        if (a.weather != w) continue;
        cam.set_appearance(a);
        imgs.push_back(labelled(cam.render(approach(40.0, 15.0), sp::sim::capture_scene(world, track), 3),
                                std::string(sp::sim::to_string(w)) + " seed " + std::to_string(seed) + " sun " +
                                    std::to_string(static_cast<int>(a.sun_elevation_deg)) + " deg"));
        break;
      }
    }
    cv::Mat top = row({imgs[0], imgs[1]}), bottom = row({imgs[2], imgs[3]}), all;
    cv::vconcat(top, bottom, all);
    cv::imwrite(out + "/camera_weather.png", all);
  }
  std::printf("camera pictures written to %s\n", out.c_str());
  return 0;
}
