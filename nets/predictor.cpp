#include "nets/predictor.h"

#include "nets/model_io.h"
#include "nets/preprocess.h"
#include "nets/visual_backprop.h"

namespace sp::nets {

struct Predictor::Impl {
  LoadedModel model;
  LstmState state;
};

Predictor::Predictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;
Predictor::~Predictor() = default;

Predictor Predictor::load(const std::string& model, int threads) {
  if (threads > 0) torch::set_num_threads(threads);
  return Predictor(std::make_unique<Impl>(Impl{load_model(model), {}}));
}

const ModelCard& Predictor::card() const { return impl_->model.card; }

float Predictor::predict(const cv::Mat& bgr) {
  const ModelCard& c = impl_->model.card;
  auto x = to_input(bgr, c.input, centre_crop_x(c.input)).unsqueeze(0).unsqueeze(0);
  torch::NoGradGuard no_grad;
  auto [y, next] = impl_->model.net.forward(x, impl_->state);
  impl_->state = next;
  return y.item<float>() * static_cast<float>(c.label_scale);
}

void Predictor::reset() { impl_->state = {}; }

cv::Mat Predictor::explain(const cv::Mat& bgr) const {
  const ModelCard& c = impl_->model.card;
  const int x0 = centre_crop_x(c.input);
  auto mask = visual_backprop(impl_->model.net.trunk(), to_input(bgr, c.input, x0).unsqueeze(0)).contiguous();
  cv::Mat out = cv::Mat::zeros(c.input.frame_h, c.input.frame_w, CV_32FC1);
  cv::Mat(c.input.crop_h, c.input.crop_w, CV_32FC1, mask.data_ptr<float>())
      .copyTo(out(cv::Rect(x0, 0, c.input.crop_w, c.input.crop_h)));
  return out;
}

}  // namespace sp::nets
