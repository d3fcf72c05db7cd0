// `speedpilot explain`: VisualBackProp overlays of a model on one dataset sequence — PNGs every
// N frames and an MJPG video of the whole sequence (frame | overlay, predicted vs label speed).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/cli/commands.h"
#include "nets/dataset/dataset.h"
#include "nets/predictor.h"

namespace sp::app {
namespace {

struct ExplainOptions {
  std::string model, data, out;
  int seq = -1;          // -1: the first drive sequence that ends with a stop
  int png_every = 25;
  int max_frames = 600;
  int threads = 2;
};

cv::Mat overlay(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat m8, heat, out;
  mask.convertTo(m8, CV_8U, 255.0);
  cv::applyColorMap(m8, heat, cv::COLORMAP_JET);
  cv::addWeighted(bgr, 0.55, heat, 0.45, 0.0, out);
  return out;
}

void run_explain(const ExplainOptions& o) {
  nets::Predictor net = nets::Predictor::load(o.model, o.threads);
  const data::Dataset ds = data::Dataset::open(o.data);
  std::size_t seq = 0;
  if (o.seq >= 0) {
    seq = static_cast<std::size_t>(o.seq);
    if (seq >= ds.size()) throw std::invalid_argument("--seq " + std::to_string(o.seq) + " out of range");
  } else {
    while (seq < ds.size() && !(ds.info(seq).kind == "drive" && ds.info(seq).ends_with_stop)) ++seq;
    if (seq == ds.size()) seq = 0;
  }
  std::filesystem::create_directories(o.out);
  const auto& labels = ds.labels(seq);
  const std::size_t n = std::min<std::size_t>(labels.size(), static_cast<std::size_t>(o.max_frames));
  const std::string video = o.out + "/explain.avi";
  cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), ds.meta().camera.rate_hz,
                         {2 * ds.meta().camera.width, ds.meta().camera.height});
  if (!writer.isOpened()) throw std::runtime_error(video + ": cannot open video writer");
  const bool speed = net.card().output == "label_speed_mps";
  net.reset();
  for (std::size_t k = 0; k < n; ++k) {
    const cv::Mat frame = ds.frame(seq, k);
    const float y = net.predict(frame);
    cv::Mat side;
    cv::hconcat(frame, overlay(frame, net.explain(frame)), side);
    char text[128];
    if (speed)
      std::snprintf(text, sizeof text, "pred %.1f kph  label %.1f kph", 3.6 * y, 3.6 * labels[k].label_speed_mps);
    else
      std::snprintf(text, sizeof text, "pred %.3f 1/m  label %.3f 1/m", y, labels[k].curvature_1pm);
    cv::putText(side, text, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    writer.write(side);
    if (o.png_every > 0 && k % static_cast<std::size_t>(o.png_every) == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "/explain_%06zu.png", k);
      if (!cv::imwrite(o.out + name, side)) throw std::runtime_error(o.out + name + ": cannot write");
    }
  }
  std::printf("explain: %s on %s/%s: %zu frames -> %s (video) and PNGs every %d frames\n", o.model.c_str(),
              ds.id().c_str(), ds.info(seq).name.c_str(), n, video.c_str(), o.png_every);
}

}  // namespace

void register_explain(CLI::App& app) {
  auto o = std::make_shared<ExplainOptions>();
  o->model = asset_path("assets/models/speednet");
  CLI::App* cmd = app.add_subcommand("explain", "VisualBackProp overlays (PNG + MJPG video) of a model on a sequence");
  cmd->add_option("--model", o->model, "Model (MODEL, MODEL.pt or MODEL.json)")->capture_default_str();
  cmd->add_option("--data", o->data, "Dataset directory")->required();
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_option("--seq", o->seq, "Sequence index (default: first drive sequence ending with a stop)");
  cmd->add_option("--png-every", o->png_every, "Write a PNG every N frames (0: none)")->capture_default_str();
  cmd->add_option("--max-frames", o->max_frames, "Frames of the sequence to process")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Torch threads")->capture_default_str();
  cmd->callback([o] { run_explain(*o); });
}

}  // namespace sp::app
