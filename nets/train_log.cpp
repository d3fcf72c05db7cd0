#include "nets/train_log.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "plot/figure.h"
#include "nets/model_card.h"

namespace sp::nets {

ProgressBar::ProgressBar(std::ostream& out, std::size_t total, std::string prefix)
    : out_(out), total_(total == 0 ? 1 : total), prefix_(std::move(prefix)),
      start_(std::chrono::steady_clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::update(std::size_t done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  draw(done, extra);
}

ProgressBar::~ProgressBar() {
  if (drawn_ && !finished_) out_ << "\n" << std::flush;
}

void ProgressBar::finish(const std::string& extra) {
  draw(total_, extra);
  out_ << "\n" << std::flush;
  finished_ = true;
}

void ProgressBar::draw(std::size_t done, const std::string& extra) {
  constexpr int kWidth = 24;
  const double frac = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = frac > 0.0 ? elapsed * (1.0 - frac) / frac : 0.0;
  std::string bar(kWidth, '.');
  for (int i = 0; i < static_cast<int>(frac * kWidth); ++i) bar[static_cast<std::size_t>(i)] = '#';
  char buf[96];
  std::snprintf(buf, sizeof buf, " %3.0f%% %zu/%zu ETA %d:%02d ", 100.0 * frac, done, total_,
                static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  out_ << "\r" << prefix_ << " [" << bar << "]" << buf << extra << "   " << std::flush;
  drawn_ = true;
}

void write_train_log(const std::string& model, const std::vector<EpochLog>& epochs,
                     const std::vector<double>& step_loss, bool speed) {
  const std::string csv = model_stem(model) + ".log.csv";
  std::ofstream out(csv);
  if (!out) throw std::runtime_error(csv + ": cannot write training log");
  out << "epoch,phase,train_loss,train_mse,train_lp," << (speed ? "val_speed_mae_kph,val_accel_mae_mps2" : "val_curvature_mae_1pm,unused")
      << ",lr,frames_per_s,seconds\n";
  for (const auto& e : epochs)
    out << e.epoch << ',' << e.phase << ',' << e.train_loss << ',' << e.train_mse << ',' << e.train_lp << ',' << e.val_mae << ','
        << e.val_accel_mae << ',' << e.lr << ',' << e.frames_per_s << ',' << e.seconds << '\n';

  plot::Figure fig(/*rows=*/2, /*cols=*/1, /*width_px=*/1000, /*height_px=*/800);
  fig.title("training: " + model_stem(model));
  std::vector<double> steps, smooth;
  double ema = step_loss.empty() ? 0.0 : step_loss.front();
  for (std::size_t i = 0; i < step_loss.size(); ++i) {
    ema = 0.95 * ema + 0.05 * step_loss[i];
    steps.push_back(static_cast<double>(i));
    smooth.push_back(std::log10(std::max(ema, 1e-9)));
  }
  fig.panel(0, 0).title("training loss (EMA 0.95)").xlabel("step").ylabel("log10 loss").line(steps, smooth, "total");
  std::vector<double> ep, mae;
  for (const auto& e : epochs) {
    ep.push_back(e.epoch);
    mae.push_back(e.val_mae);
  }
  fig.panel(1, 0).title("validation").xlabel("epoch (frame phase, then head, then e2e rounds)").ylabel(speed ? "speed MAE [kph]" : "curvature MAE [1/m]")
      .line(ep, mae, "val MAE", plot::kOrange);
  fig.save(model_stem(model) + ".train.png");
}

}  // namespace sp::nets
