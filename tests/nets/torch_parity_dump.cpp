// torch_parity_dump MODEL OUT [FRAMES]: the C++ side of the PyTorch parity test
// (scripts/torch_export/check_parity.py). Loads MODEL with the C++ loader, renders FRAMES
// camera frames along the test track (CameraRenderer, neutral appearance), feeds them one at a
// time through the network with the LSTM state carried frame to frame (the Predictor's path:
// to_input() of the centred crop, with_motion() against the frame before for a motion-input
// net, Net::forward), and writes a torch archive with
//   frames   uint8 [N, frame_h, frame_w, 3]  BGR, as rendered
//   input0   float [3, crop_h, crop_w]       the preprocessed first frame
//   output   float [N]   eval-mode output in SI units (label_scale applied, output ReLU)
//   linear   float [N]   the same in train mode (no output ReLU), label units
//   h, c     float [N, hidden]  the LSTM state after each frame (recurrent archs only)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "common/vehicle_state.h"
#include "nets/model_io.h"
#include "nets/preprocess.h"
#include "track_sim/camera_renderer.h"
#include "track_sim/camera_scene.h"
#include "track_sim/track.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: torch_parity_dump MODEL OUT [FRAMES=8]\n");
    return 2;
  }
  try {
    using namespace sp::nets;
    const int n = argc > 3 ? std::atoi(argv[3]) : 8;
    if (n < 1 || n > 1000) throw std::invalid_argument("FRAMES must be in [1, 1000]");
    LoadedModel m = load_model(argv[1]);
    const sp::sim::Track track = sp::sim::Track::load("assets/tracks/test_track.yaml");
    const sp::sim::CameraRenderer camera(track);
    const InputSpec& in = m.card.input;
    torch::NoGradGuard no_grad;
    auto frames = torch::empty({n, in.frame_h, in.frame_w, 3}, torch::kUInt8);
    auto output = torch::empty({n}), linear = torch::empty({n});
    const bool recurrent = is_recurrent(m.card.net.arch);
    const int hidden = m.card.net.temporal;
    auto h = torch::zeros({n, recurrent ? hidden : 0}), c = torch::zeros({n, recurrent ? hidden : 0});
    torch::Tensor input0, before;
    LstmState state, state_train;
    for (int k = 0; k < n; ++k) {
      // 1.2 m apart from s = 20 m: the view changes frame to frame (cones pass by).
      const double s = 20.0 + 1.2 * k;
      const Eigen::Vector2d p = track.lane_point(s);
      const sp::Pose2 pose{p.x(), p.y(), track.lane_heading_rad(s) + 0.02 * std::sin(0.7 * k)};
      cv::Mat bgr = camera.render(pose, sp::sim::SceneState{}, static_cast<std::uint64_t>(k));
      if (bgr.cols != in.frame_w || bgr.rows != in.frame_h) throw std::runtime_error("rendered frame size != card frame size");
      frames[k].copy_(torch::from_blob(bgr.data, {in.frame_h, in.frame_w, 3}, torch::kUInt8));
      const torch::Tensor frame = to_input(bgr, in, centre_crop_x(in));
      if (k == 0) input0 = frame.clone();
      const torch::Tensor x = m.card.net.motion_input ? with_motion(frame.unsqueeze(0), before, in)[0] : frame;
      before = frame;
      m.net.module()->eval();
      auto [y, next] = m.net.forward(x.unsqueeze(0).unsqueeze(0), state);
      state = next;
      output[k] = y.item<float>() * static_cast<float>(m.card.label_scale);
      m.net.module()->train();  // no dropout / batch norm in these nets: only the output ReLU differs
      auto [yl, next_l] = m.net.forward(x.unsqueeze(0).unsqueeze(0), state_train);
      state_train = next_l;
      linear[k] = yl.item<float>();
      if (recurrent) {
        h[k].copy_(state.h.reshape({hidden}));
        c[k].copy_(state.c.reshape({hidden}));
      }
    }
    torch::serialize::OutputArchive ar;
    ar.write("frames", frames, /*is_buffer=*/true);
    ar.write("input0", input0, true);
    ar.write("output", output, true);
    ar.write("linear", linear, true);
    ar.write("h", h, true);
    ar.write("c", c, true);
    ar.save_to(argv[2]);
    std::printf("%s: %d frames, outputs %.4f .. %.4f -> %s\n", argv[1], n, output.min().item<float>(),
                output.max().item<float>(), argv[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "torch_parity_dump: %s\n", e.what());
    return 1;
  }
}
