#include "nets/train_run.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "nets/dataset/json_doc.h"
#include "nets/dataset/metadata_json.h"
#include "nets/dataset/seed_mix.h"
#include "nets/metrics.h"
#include "nets/model_io.h"
#include "nets/sequence_predict.h"

namespace sp::nets {
namespace {

constexpr int kStateVersion = 1;

std::string state_path(const std::string& stem) { return stem + ".state.json"; }
std::string optim_path(const std::string& stem) { return stem + ".optim.pt"; }

nlohmann::json to_json(const PhaseState& s, const std::string& digest) {
  nlohmann::json epochs = nlohmann::json::array();
  for (const EpochLog& e : s.report.epochs)
    epochs.push_back({{"epoch", e.epoch}, {"phase", e.phase}, {"train_loss", e.train_loss}, {"train_mse", e.train_mse},
                      {"train_lp", e.train_lp}, {"val_mae", e.val_mae}, {"val_accel_mae", e.val_accel_mae}, {"lr", e.lr},
                      {"frames_per_s", e.frames_per_s}, {"seconds", e.seconds}});
  return {{"trainer_state", kStateVersion}, {"phase", s.phase}, {"done", s.done}, {"finished", s.finished},
          {"global_step", s.global_step}, {"best", s.best}, {"since_best", s.since_best}, {"e2e_start", s.e2e_start},
          {"windows", s.windows}, {"weights_digest", digest},
          {"report", {{"epochs", epochs}, {"best_epoch", s.report.best_epoch}, {"best_val_mae", s.report.best_val_mae},
                      {"early_stopped", s.report.early_stopped}, {"e2e_start_val_mae", s.report.e2e_start_val_mae}}},
          {"step_loss", s.step_loss}};
}

}  // namespace

std::optional<PhaseState> read_phase_state(const std::string& stem) {
  const std::string path = state_path(stem);
  if (!std::filesystem::exists(path)) return std::nullopt;
  const data::JsonDoc d = data::JsonDoc::load(path, 64u << 20, 8);
  if (d.integer("/trainer_state", kStateVersion, kStateVersion) != kStateVersion) d.fail("/trainer_state", "version");
  constexpr double kBig = 1e300;
  PhaseState s;
  s.phase = d.string("/phase", 16);
  if (s.phase != "frames" && s.phase != "head" && s.phase != "e2e") d.fail("/phase", "not frames, head or e2e");
  s.done = static_cast<int>(d.integer("/done", 0, 1'000'000));
  s.finished = d.boolean("/finished");
  s.global_step = static_cast<long>(d.integer("/global_step", 0, std::int64_t{1} << 50));
  s.best = d.number("/best", -kBig, kBig);
  s.since_best = static_cast<int>(d.integer("/since_best", 0, 1'000'000));
  s.e2e_start = d.number("/e2e_start", -kBig, kBig);
  s.windows = d.uinteger("/windows");
  const std::size_t n = d.array("/report/epochs", 1'000'000);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = "/report/epochs/" + std::to_string(i) + "/";
    EpochLog e;
    e.epoch = static_cast<int>(d.integer(p + "epoch", 0, 1'000'000));
    e.phase = d.string(p + "phase", 16);
    e.train_loss = d.number(p + "train_loss", -kBig, kBig);
    e.train_mse = d.number(p + "train_mse", -kBig, kBig);
    e.train_lp = d.number(p + "train_lp", -kBig, kBig);
    e.val_mae = d.number(p + "val_mae", -kBig, kBig);
    e.val_accel_mae = d.number(p + "val_accel_mae", -kBig, kBig);
    e.lr = d.number(p + "lr", -kBig, kBig);
    e.frames_per_s = d.number(p + "frames_per_s", -kBig, kBig);
    e.seconds = d.number(p + "seconds", -kBig, kBig);
    s.report.epochs.push_back(e);
  }
  s.report.best_epoch = static_cast<int>(d.integer("/report/best_epoch", 0, 1'000'000));
  s.report.best_val_mae = d.number("/report/best_val_mae", -kBig, kBig);
  s.report.early_stopped = d.boolean("/report/early_stopped");
  s.report.e2e_start_val_mae = d.number("/report/e2e_start_val_mae", -kBig, kBig);
  const std::size_t m = d.array("/step_loss", 100'000'000);
  s.step_loss.reserve(m);
  for (std::size_t i = 0; i < m; ++i) s.step_loss.push_back(d.number("/step_loss/" + std::to_string(i), -kBig, kBig));
  return s;
}

void save_checkpoint(Run& run, const std::string& stem, Net& net, const ModelCard& card, torch::optim::Optimizer& opt,
                     const PhaseState& state) {
  if (!run.dp.root()) return;
  save_model(stem, net, card);
  const std::string optim = optim_path(stem);
  torch::save(opt, optim + ".tmp");
  std::filesystem::rename(optim + ".tmp", optim);
  data::write_file_atomic(state_path(stem), to_json(state, read_card(card_path(stem)).weights_digest).dump(1) + "\n");
}

std::optional<PhaseState> resume_checkpoint(Run& run, const std::string& stem, const std::string& phase, Net& net,
                                            torch::optim::Optimizer* opt) {
  if (!run.cfg.resume) return std::nullopt;
  std::optional<PhaseState> s = read_phase_state(stem);
  if (!s || s->phase != phase) return std::nullopt;
  const data::JsonDoc d = data::JsonDoc::load(state_path(stem), 64u << 20, 8);
  LoadedModel m = load_model(stem);
  if (m.card.weights_digest != d.string("/weights_digest", 64))
    throw ModelError("train --resume: " + state_path(stem) + ": the checkpoint is incomplete (its weights digest is not " +
                     weights_path(stem) + "'s: the run was killed while writing it); resume from an earlier copy or start again");
  copy_parameters(m.net, net, {}, "train --resume " + stem);
  if (opt != nullptr && !s->finished) {
    if (!std::filesystem::exists(optim_path(stem)))
      throw ModelError("train --resume: " + optim_path(stem) + ": missing (the optimizer state of the checkpoint)");
    try {
      torch::load(*opt, optim_path(stem));
    } catch (const c10::Error& e) {
      std::string msg = e.what();
      if (const auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
      throw ModelError("train --resume: " + optim_path(stem) + ": " + msg);
    }
  }
  run.progress << "resume: " << phase << " phase from " << stem << " after " << (phase == "frames" ? "epoch " : "round ")
               << s->done << (s->finished ? " (the phase had ended)" : "") << "\n";
  run.report = s->report;
  run.step_loss = s->step_loss;
  return s;
}

std::mt19937_64 epoch_engine(const Run& run, const std::string& phase, int epoch) {
  const std::uint64_t p = phase == "frames" ? 1 : phase == "head" ? 2 : 3;
  return std::mt19937_64(data::mix3(run.cfg.seed, p, static_cast<std::uint64_t>(epoch)) ^
                         static_cast<std::uint64_t>(run.dp.rank()) * 0xD1B54A32D192ED03ull);
}

double lr_at(double base, const std::string& schedule, long step, long total) {
  const double f = total > 0 ? static_cast<double>(step) / static_cast<double>(total) : 0.0;
  if (schedule == "step") return base * std::pow(0.5, std::floor(3.0 * f));
  return base * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(M_PI * f)));
}

bool sync_step(Run& run, const std::vector<torch::Tensor>& params, double& total, double& mse, double& lp, bool stop) {
  if (!run.dp.enabled()) return false;
  const double n = run.dp.world();
  const std::vector<double> sum = run.dp.average_gradients(params, {total, mse, lp, stop ? 1.0 : 0.0});
  total = sum[0] / n, mse = sum[1] / n, lp = sum[2] / n;
  return sum[3] > 0.5;
}

Validation validate_stream(Net& net, const ModelCard& card, const TrainingSet& set, FrameCache& cache, int max_frames,
                           double dt_s) {
  MaeAccumulator mae, acc, ego_mae;
  std::size_t used = 0;
  std::vector<double> ego;
  for (const auto& seq : set.val) {
    if (max_frames > 0 && used >= static_cast<std::size_t>(max_frames)) break;
    auto pred = predict_frames(net, card, [&](std::size_t k) { return cache.get(seq.frames[k]); }, seq.frames.size(), 32,
                               &ego);
    for (std::size_t k = 0; k < ego.size(); ++k)
      if (std::isfinite(seq.frames[k].ego)) ego_mae.add(ego[k] * kMpsToKph, seq.frames[k].ego * kMpsToKph);
    std::vector<double> label;
    for (const auto& f : seq.frames) label.push_back(f.label);
    const double unit = is_speed(card.net.arch) ? kMpsToKph : 1.0;
    for (std::size_t k = 0; k < pred.size(); ++k) mae.add(pred[k] * unit, label[k] * unit);
    if (is_speed(card.net.arch)) {
      auto ap = central_accel(pred, dt_s), al = central_accel(label, dt_s);
      for (std::size_t k = 0; k < ap.size(); ++k) acc.add(ap[k], al[k]);
    }
    used += seq.frames.size();
  }
  return {mae.mean(), is_speed(card.net.arch) ? acc.mean() : 0.0, card.net.ego_head ? ego_mae.mean() : -1.0};
}

void copy_parameters(Net& from, Net& to, const std::vector<std::string>& prefixes, const std::string& what) {
  torch::NoGradGuard no_grad;
  auto dst = to.module()->named_parameters();
  for (const auto& p : from.module()->named_parameters()) {
    const std::string& name = p.key();
    bool wanted = prefixes.empty();
    for (const auto& pre : prefixes) wanted = wanted || name.rfind(pre, 0) == 0;
    if (!wanted) continue;
    torch::Tensor* d = dst.find(name);
    const bool widened = name == "trunk.conv0.weight" && !from.spec().motion_input && to.spec().motion_input;
    const torch::Tensor src = p.value();
    if (d != nullptr && widened && d->dim() == 4 && src.dim() == 4 && d->size(1) == 2 * src.size(1) &&
        d->narrow(1, 0, src.size(1)).sizes() == src.sizes()) {
      d->zero_();
      d->narrow(1, 0, src.size(1)).copy_(src);  // the difference channels start at zero
      continue;
    }
    if (d == nullptr || d->sizes() != src.sizes())
      throw std::invalid_argument(what + ": parameter " + name + " does not match the new net");
    d->copy_(src);
  }
}

void set_lr(torch::optim::Adam& opt, double lr) {
  for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

}  // namespace sp::nets
