// `speedpilot train`: train SpeedNet (vanilla / lstm / lstm_lp) or LateralNet on recorded
// datasets and write MODEL.pt + MODEL.json (+ MODEL.log.csv, MODEL.train.png, MODEL.last.*).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "nets/model_card.h"
#include "nets/trainer.h"

namespace sp::app {

void register_train(CLI::App& app) {
  auto cfg = std::make_shared<nets::TrainConfig>();
  auto no_augment = std::make_shared<bool>(false);
  auto overwrite = std::make_shared<bool>(false);
  auto no_zoom = std::make_shared<bool>(false), no_cap = std::make_shared<bool>(false),
       no_crop = std::make_shared<bool>(false), no_filter = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("train", "Train SpeedNet or LateralNet on recorded datasets");
  cmd->add_option("--data", cfg->data_dirs, "Dataset directories")->required()->expected(1, -1);
  cmd->add_option("--arch", cfg->arch, "vanilla | lstm | lstm_lp | lateral")
      ->check(CLI::IsMember({"vanilla", "lstm", "lstm_lp", "lateral"}))->capture_default_str();
  cmd->add_option("--out", cfg->out, "Model path stem: writes OUT.pt and OUT.json (refused if they exist)")->required();
  cmd->add_flag("--overwrite", *overwrite, "Replace an existing model OUT.pt / OUT.json");
  cmd->add_option("--epochs", cfg->epochs, "Frame-phase epochs")->capture_default_str();
  cmd->add_option("--frame-batch", cfg->frame_batch, "Frame phase: random frames per step")->capture_default_str();
  cmd->add_option("--lr", cfg->lr, "Frame phase: Adam learning rate")->capture_default_str();
  cmd->add_option("--init-from", cfg->init_from, "lstm/lstm_lp: take the per-frame part of this vanilla model")
      ->check(CLI::ExistingFile | CLI::Validator([](std::string& p) {
                return std::filesystem::exists(p + ".json") ? std::string{} : p + ": no such model";
              }, "MODEL"));
  cmd->add_option("--head-steps", cfg->head_steps, "Temporal head: steps")->capture_default_str();
  cmd->add_option("--head-rounds", cfg->head_rounds, "Temporal head: validations")->capture_default_str();
  cmd->add_option("--head-lr", cfg->head_lr, "Temporal head: Adam learning rate")->capture_default_str();
  cmd->add_option("--window", cfg->window, "Temporal head: frames per window that count in the loss")
      ->capture_default_str();
  cmd->add_option("--burn-in", cfg->burn_in, "Temporal head: state warm-up frames before each window")
      ->capture_default_str();
  cmd->add_option("--batch", cfg->batch, "Temporal head: windows per step")->capture_default_str();
  cmd->add_option("--crop-copies", cfg->crop_copies, "Temporal head: sub-crop feature copies per sequence")
      ->capture_default_str();
  cmd->add_option("--schedule", cfg->schedule, "cosine | step")->capture_default_str();
  cmd->add_option("--seed", cfg->seed, "Seed (weights, order, sub-crop, split)")->capture_default_str();
  cmd->add_option("--threads", cfg->threads, "Torch intra-op threads")->capture_default_str();
  cmd->add_option("--lambda-p", cfg->lambda_p, "Temporal-difference weight (< 0: 5 for lstm_lp, else 0)")
      ->capture_default_str();
  cmd->add_option("--lambda-reg", cfg->lambda_reg, "Weight decay on weights")->capture_default_str();
  cmd->add_option("--val-fraction", cfg->val_fraction, "Share of drive sequences held for validation")
      ->capture_default_str();
  cmd->add_option("--patience", cfg->patience, "Early stop after N epochs without improvement")->capture_default_str();
  cmd->add_option("--max-steps", cfg->max_steps_per_epoch, "Cap on steps per epoch (0: all windows)")
      ->capture_default_str();
  cmd->add_option("--val-frames", cfg->val_max_frames, "Validation frames per epoch (0: all)")->capture_default_str();
  cmd->add_option("--cache-mb", cfg->cache_mb, "Decoded-frame cache budget in MiB (0: none)")->capture_default_str();
  cmd->add_flag("--no-augment", *no_augment, "Turn every augmentation off (ablation)");
  cmd->add_flag("--no-zoom-stop", *no_zoom, "Turn the zoom-stop augmentation off");
  cmd->add_flag("--no-zero-cap", *no_cap, "Turn the zero-speed cap off");
  cmd->add_flag("--no-sub-crop", *no_crop, "Use the centre crop only");
  cmd->add_flag("--no-filtering", *no_filter, "Keep hidden-cause restarts and uninferable frames");
  cmd->callback([=] {
    cfg->zoom_stop = !(*no_augment || *no_zoom);
    cfg->zero_cap = !(*no_augment || *no_cap);
    cfg->sub_crop = !(*no_augment || *no_crop);
    cfg->filtering = !(*no_augment || *no_filter);
    // A slip of --out must not replace a model (a long training, or a shipped one).
    cfg->out = nets::model_stem(cfg->out);
    for (const std::string& f : {nets::weights_path(cfg->out), nets::card_path(cfg->out)})
      if (!*overwrite && std::filesystem::exists(f))
        throw std::invalid_argument("train --out: " + f + " exists; pass --overwrite to replace that model");
    install_sigint_stop();
    cfg->should_stop = [] { return stop_requested(); };
    const nets::TrainReport r = nets::train(*cfg, std::cerr);
    if (r.interrupted) {
      std::printf("interrupted (Ctrl-C) after %zu epoch(s)/round(s); the cut-short one was validated and checkpointed. "
                  "Written:",
                  r.epochs.size());
      for (const char* suffix : {"", ".last", ".frames"})
        if (std::filesystem::exists(nets::card_path(cfg->out + suffix))) std::printf(" %s%s", cfg->out.c_str(), suffix);
      std::printf("\n");
    }
    std::printf("%s: best epoch %d of %zu, validation MAE %.4f %s%s\n", cfg->out.c_str(), r.best_epoch,
                r.epochs.size(), r.best_val_mae, cfg->arch == "lateral" ? "1/m" : "kph",
                r.early_stopped ? " (early stop)" : "");
  });
}

}  // namespace sp::app
