#include "nets/predictor.h"

#include "nets/model_io.h"
#include "nets/preprocess.h"
#include "nets/visual_backprop.h"

namespace sp::nets {

struct Predictor::Impl {
  LoadedModel model;
  LstmState state;
  torch::Tensor last, before_last;  ///< motion input: the last two frames' inputs [3,H,W]

  /// The net's input for `bgr` [1,C,H,W], its difference taken from `before` (motion input).
  [[nodiscard]] torch::Tensor input(const cv::Mat& bgr, int crop_x, const torch::Tensor& before) const {
    torch::Tensor x = to_input(bgr, model.card.input, crop_x).unsqueeze(0);
    return model.card.net.motion_input ? with_motion(x, before, model.card.input) : x;
  }
};

Predictor::Predictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;
Predictor::~Predictor() = default;

Predictor Predictor::load(const std::string& model, int threads) {
  if (threads > 0) torch::set_num_threads(threads);
  return Predictor(std::make_unique<Impl>(Impl{load_model(model), {}, {}, {}}));
}

const ModelCard& Predictor::card() const { return impl_->model.card; }

float Predictor::predict(const cv::Mat& bgr) {
  const ModelCard& c = impl_->model.card;
  const torch::Tensor x = impl_->input(bgr, centre_crop_x(c.input), impl_->last);
  torch::NoGradGuard no_grad;
  auto [y, next] = impl_->model.net.forward(x.unsqueeze(0), impl_->state);
  impl_->state = next;
  if (c.net.motion_input) impl_->before_last = impl_->last, impl_->last = x[0].narrow(0, 0, 3);
  return y.item<float>() * static_cast<float>(c.label_scale);
}

void Predictor::reset() { impl_->state = {}, impl_->last = torch::Tensor(), impl_->before_last = torch::Tensor(); }

cv::Mat Predictor::explain(const cv::Mat& bgr) const {
  const ModelCard& c = impl_->model.card;
  const int x0 = centre_crop_x(c.input);
  // A motion input differences against the frame before the one predict() saw last: explained
  // after predict(frame), the mask shows what that prediction saw.
  auto mask = visual_backprop(impl_->model.net.trunk(), impl_->input(bgr, x0, impl_->before_last)).contiguous();
  cv::Mat out = cv::Mat::zeros(c.input.frame_h, c.input.frame_w, CV_32FC1);
  cv::Mat(c.input.crop_h, c.input.crop_w, CV_32FC1, mask.data_ptr<float>())
      .copyTo(out(cv::Rect(x0, 0, c.input.crop_w, c.input.crop_h)));
  return out;
}

}  // namespace sp::nets
