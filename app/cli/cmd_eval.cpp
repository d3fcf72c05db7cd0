// `speedpilot eval`: offline scores of one or more models on datasets — per dataset and per
// situation — as JSON, the paper's Table 1 (markdown, CSV, PNG) and a speed-trace plot.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "plot/figure.h"
#include "nets/evaluator.h"
#include "nets/metrics.h"
#include "track_sim/track.h"

namespace sp::app {
namespace {

struct EvalCliOptions {
  std::vector<std::string> models, data;
  std::string json, out, frames_csv;
  std::vector<std::string> tracks;
  int threads = 2;
};

nlohmann::json stats_json(const nets::ErrorStats& s, bool speed) {
  if (!speed) return {{"frames", s.frames}, {"curvature_mae_1pm", s.mae}};
  nlohmann::json j = {{"frames", s.frames}, {"speed_mae_kph", s.mae}, {"accel_mae_mps2", s.accel_mae_mps2},
                      {"accel_f2f_mae_mps2", s.accel_f2f_mae_mps2}};
  if (s.ego_mae_kph >= 0.0) j["ego_speed_mae_kph"] = s.ego_mae_kph;
  return j;
}

void run_eval(EvalCliOptions o) {
  if (o.models.empty()) o.models.push_back(asset_path("assets/models/speednet"));
  nets::EvalOptions opt;
  opt.threads = o.threads;
  opt.frames_csv = o.frames_csv;
  if (o.tracks.size() > 1 && o.tracks.size() != o.data.size())
    throw std::invalid_argument("eval: " + std::to_string(o.tracks.size()) + " --track files for " +
                                std::to_string(o.data.size()) + " --data sets (give one, or one per data set)");
  for (const auto& file : o.tracks) {
    const auto track = std::make_shared<const sim::Track>(sim::Track::load(file));
    nets::EvalTrack t;
    for (const auto& c : track->spec().chicanes) t.chicane_s_m.emplace_back(c.s_m, c.s_m + c.length_m);
    t.curvature_1pm = [track](double s) { return track->lane_curvature_1pm(s); };
    opt.tracks.push_back(std::move(t));
  }
  // Keep the first sequence that contains a stop, for the speed-trace plot.
  std::string trace_seq;
  std::vector<std::vector<double>> trace_pred(o.models.size());
  std::vector<std::vector<double>> trace_ego(o.models.size());  // empty: the model has no ego-speed head
  std::vector<double> trace_label, trace_speed;
  opt.on_sequence = [&](const nets::SequenceTrace& q) {
    const std::string key = q.dataset + "/" + q.sequence;
    const bool has_stop = !q.label.empty() && *std::min_element(q.label.begin(), q.label.end()) < 0.1;
    if (trace_seq.empty() && has_stop) trace_seq = key, trace_label = q.label, trace_speed = q.speed;
    if (key == trace_seq) trace_pred[q.model] = q.pred, trace_ego[q.model] = q.ego;
  };
  const auto evals = nets::evaluate(o.models, o.data, opt, std::cerr);

  nlohmann::json j = {{"models", nlohmann::json::array()}, {"data", o.data}};
  for (const auto& e : evals) {
    nlohmann::json m = stats_json(e.overall.at("all"), e.speed);
    m["model"] = e.model;
    m["arch"] = e.arch;
    for (const auto& [sit, s] : e.overall) m["situations"][sit] = stats_json(s, e.speed);
    for (const auto& [id, sits] : e.by_dataset)
      for (const auto& [sit, s] : sits) m["datasets"][id][sit] = stats_json(s, e.speed);
    j["models"].push_back(m);
    const auto& a = e.overall.at("all");
    if (e.speed) {
      std::printf("%-40s %-8s speed MAE %.2f kph  accel MAE %.3f m/s^2 (frame-to-frame %.3f)  %zu frames\n",
                  e.model.c_str(), e.arch.c_str(), a.mae, a.accel_mae_mps2, a.accel_f2f_mae_mps2, a.frames);
      if (a.ego_mae_kph >= 0.0)
        std::printf("%-40s ego-speed head: MAE %.2f kph against the speed now\n", e.model.c_str(), a.ego_mae_kph);
    } else {
      std::printf("%-40s %-8s curvature MAE %.4f 1/m  %zu frames\n", e.model.c_str(), e.arch.c_str(), a.mae, a.frames);
    }
  }
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!(f << j.dump(2) << "\n")) throw std::runtime_error(o.json + ": cannot write");
  }
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    std::printf("%s", nets::write_table(evals, o.out + "/table1").c_str());
    if (!trace_seq.empty()) {
      plot::Figure fig(2, 1, 1200, 800);
      fig.title("held-out speed trace: " + trace_seq);
      std::vector<double> t, lab;
      for (std::size_t k = 0; k < trace_label.size(); ++k) t.push_back(0.05 * double(k)), lab.push_back(3.6 * trace_label[k]);
      auto& p0 = fig.panel(0, 0).title("speed").xlabel("t [s]").ylabel("v [kph]");
      auto& p1 = fig.panel(1, 0).title("acceleration (1 s central difference)").xlabel("t [s]").ylabel("a [m/s^2]");
      p0.line(t, lab, "label", plot::kBlack);
      p1.line(t, nets::central_accel(trace_label, 0.05), "label", plot::kBlack);
      bool any_ego = false;
      for (std::size_t mi = 0; mi < evals.size(); ++mi) {
        if (!evals[mi].speed || trace_pred[mi].size() != trace_label.size()) continue;
        std::vector<double> v;
        for (double x : trace_pred[mi]) v.push_back(3.6 * x);
        // One colour per model in both panels; its ego-speed head dashed in the same colour.
        const plot::Color color = plot::palette(1 + mi);
        p0.line(t, v, nets::model_label(evals, mi), color);
        p1.line(t, nets::central_accel(trace_pred[mi], 0.05), nets::model_label(evals, mi), color);
        if (trace_ego[mi].size() != trace_label.size()) continue;
        std::vector<double> e;
        for (double x : trace_ego[mi]) e.push_back(3.6 * x);
        p0.line(t, e, "ego-speed head, " + nets::model_label(evals, mi), color, plot::LineStyle::kDashed);
        any_ego = true;
      }
      if (any_ego) {  // what the ego-speed heads estimate: the speed now
        std::vector<double> now;
        for (double x : trace_speed) now.push_back(3.6 * x);
        p0.line(t, now, "speed now", plot::kGray, plot::LineStyle::kDashed);
      }
      fig.save(o.out + "/speed_trace.png");
    }
  }
}

}  // namespace

void register_eval(CLI::App& app) {
  auto o = std::make_shared<EvalCliOptions>();
  o->tracks = {asset_path("assets/tracks/test_track.yaml")};
  CLI::App* cmd = app.add_subcommand("eval", "Offline speed / acceleration / curvature errors of models on datasets");
  cmd->add_option("--model", o->models, "Models (default: the shipped SpeedNet)")->expected(1, -1);
  cmd->add_option("--data", o->data, "Dataset directories")->required()->expected(1, -1);
  cmd->add_option("--json", o->json, "Write the scores as JSON");
  cmd->add_option("--out", o->out, "Directory for Table 1 (md, csv, png) and the speed-trace plot");
  cmd->add_option("--frames-csv", o->frames_csv, "Write one row per scored frame and model (label, prediction, situations)");
  cmd->add_option("--track", o->tracks,
                  "Track file of the turn and chicane situations: one for every --data set, or one per set, in order")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Torch threads")->capture_default_str();
  cmd->callback([o] { run_eval(*o); });
}

}  // namespace sp::app
