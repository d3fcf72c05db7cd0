// `speedpilot train`: train SpeedNet (vanilla / lstm / lstm_lp) or LateralNet on recorded
// datasets and write MODEL.pt + MODEL.json (+ MODEL.log.csv, MODEL.train.png, MODEL.last.*).
// Phases, options and the loss: docs/nets.md.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "nets/dataset/dataset.h"
#include "nets/model_card.h"
#include "nets/trainer.h"

namespace sp::app {

void register_train(CLI::App& app) {
  auto cfg = std::make_shared<nets::TrainConfig>();
  auto no_augment = std::make_shared<bool>(false);
  auto overwrite = std::make_shared<bool>(false);
  auto no_zoom = std::make_shared<bool>(false), no_cap = std::make_shared<bool>(false),
       no_crop = std::make_shared<bool>(false), no_filter = std::make_shared<bool>(false),
       no_flip = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("train", "Train SpeedNet or LateralNet on recorded datasets");
  cmd->add_option("--data", cfg->data_dirs, "Dataset directories; a folder without dataset.json stands for every dataset below it (4 levels)")->required()->expected(1, -1);
  cmd->add_option("--arch", cfg->arch, "vanilla | lstm | lstm_lp | lateral")
      ->check(CLI::IsMember({"vanilla", "lstm", "lstm_lp", "lateral"}))->capture_default_str();
  cmd->add_option("--out", cfg->out, "Model path stem: writes OUT.pt and OUT.json (refused if they exist)")->required();
  cmd->add_flag("--overwrite", *overwrite, "Replace an existing model OUT.pt / OUT.json");
  cmd->add_option("--epochs", cfg->epochs, "Frame-phase epochs")->capture_default_str();
  cmd->add_option("--frame-batch", cfg->frame_batch, "Frame phase: random frames per step")->capture_default_str();
  cmd->add_option("--lr", cfg->lr, "Frame phase: Adam learning rate")->capture_default_str();
  cmd->add_option("--init-from", cfg->init_from, "lstm/lstm_lp: take the per-frame part of this vanilla model, or every weight of a model of the same arch (the head phase goes on from its head); vanilla/lateral: start from this model of the same arch (warm start, e.g. a DAgger round)")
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
  cmd->add_flag("--state-from-start", cfg->state_from_start,
                "Temporal head and end to end: start each window from the state reached over its sequence's earlier "
                "frames (as at inference) instead of a zero state --burn-in / --e2e-burn-in frames before it");
  cmd->add_option("--batch", cfg->batch, "Temporal head: windows per step")->capture_default_str();
  cmd->add_option("--crop-copies", cfg->crop_copies, "Temporal head: sub-crop feature copies per sequence")
      ->capture_default_str();
  cmd->add_option("--e2e-steps", cfg->e2e_steps,
                  "End to end (lstm, lstm_lp): steps training trunk + LSTM together (0: off)")
      ->capture_default_str();
  cmd->add_option("--e2e-rounds", cfg->e2e_rounds, "End to end: validations")->capture_default_str();
  cmd->add_option("--e2e-lr", cfg->e2e_lr, "End to end: Adam learning rate")->capture_default_str();
  cmd->add_option("--e2e-window", cfg->e2e_window, "End to end: frames per window with gradient")
      ->capture_default_str();
  cmd->add_option("--e2e-burn-in", cfg->e2e_burn_in, "End to end: gradient-free warm-up frames before each window")
      ->capture_default_str();
  cmd->add_option("--e2e-batch", cfg->e2e_batch, "End to end: windows per micro-batch")->capture_default_str();
  cmd->add_option("--e2e-accum", cfg->e2e_accum, "End to end: micro-batches per Adam step")->capture_default_str();
  cmd->add_option("--e2e-from", cfg->e2e_from, "End to end only, from this trained lstm/lstm_lp model")
      ->check(CLI::Validator([](std::string& p) {
                return std::filesystem::exists(p + ".json") ? std::string{} : p + ": no such model";
              }, "MODEL"));
  cmd->add_option("--flip-probability", cfg->flip_probability, "Share of samples mirrored by the flip augmentation")
      ->capture_default_str();
  cmd->add_option("--style", cfg->style, "Train on this driver style only (calm | normal | sporty | ...)");
  cmd->add_flag("--mix-styles", cfg->mix_styles, "Allow several driver styles in one training set");
  cmd->add_option("--schedule", cfg->schedule, "cosine | step")->capture_default_str();
  cmd->add_option("--seed", cfg->seed, "Seed (weights, order, sub-crop, split)")->capture_default_str();
  cmd->add_option("--threads", cfg->threads, "Torch intra-op threads")->capture_default_str();
  cmd->add_option("--lambda-p", cfg->lambda_p, "Temporal-difference weight (< 0: 5 for lstm_lp, else 0)")
      ->capture_default_str();
  cmd->add_option("--lambda-reg", cfg->lambda_reg, "Weight decay on weights")->capture_default_str();
  cmd->add_option("--ego-weight", cfg->ego_weight,
                  "lstm/lstm_lp: add an ego-speed head trained on the speed now, its MSE weighted so (0: none)")
      ->capture_default_str();
  cmd->add_flag("--motion-input", cfg->motion_input,
                "SpeedNet: feed the trunk each frame and its difference from the frame before (6 channels); "
                "from a model without it, the difference weights start at zero");
  auto* val_fraction =
      cmd->add_option("--val-fraction", cfg->val_fraction, "Share of drive sequences held for validation")
          ->capture_default_str();
  cmd->add_option("--patience", cfg->patience, "Early stop after N epochs without improvement")->capture_default_str();
  cmd->add_option("--max-steps", cfg->max_steps_per_epoch, "Cap on steps per epoch (0: all windows)")
      ->capture_default_str();
  cmd->add_option("--val-frames", cfg->val_max_frames, "Validation frames per epoch (0: all)")->capture_default_str();
  cmd->add_option("--val-data", cfg->val_data,
                  "Validation-only datasets (tracks and seeds the training never sees; replaces --val-fraction)")
      ->expected(1, -1)
      ->excludes(val_fraction);
  cmd->add_option("--cache-mb", cfg->cache_mb, "Decoded-frame cache budget in MiB (0: none)")->capture_default_str();
  cmd->add_flag("--no-augment", *no_augment, "Turn every augmentation off (ablation)");
  cmd->add_flag("--no-zoom-stop", *no_zoom, "Turn the zoom-stop augmentation off");
  cmd->add_flag("--no-zero-cap", *no_cap, "Turn the zero-speed cap off");
  cmd->add_flag("--no-sub-crop", *no_crop, "Use the centre crop only");
  cmd->add_flag("--no-filtering", *no_filter, "Keep hidden-cause restarts and uninferable frames");
  cmd->add_flag("--no-flip", *no_flip, "Turn the horizontal-flip augmentation off");
  cmd->add_flag("--resume", cfg->resume,
                "Continue an earlier run of the same command from its last checkpoint (OUT.last.state.json, "
                "OUT.frames.last.state.json): phases that ended are skipped, the one that did not goes on");
  auto dist = std::make_shared<bool>(false);
  auto dist_store = std::make_shared<std::string>();
  auto dist_timeout = std::make_shared<double>(1800.0);
  cmd->add_flag("--dist", *dist,
                "Data parallel over c10d Gloo: rank and world from RANK / WORLD_SIZE (torchrun) or SLURM_PROCID / "
                "SLURM_NTASKS (srun), rendezvous at MASTER_ADDR:MASTER_PORT (docs/scaling.md)");
  cmd->add_option("--dist-store", *dist_store, "With --dist: rendezvous through this file on a shared file system "
                                               "instead of MASTER_ADDR (a fresh path per run)");
  cmd->add_option("--dist-timeout", *dist_timeout,
                  "With --dist: seconds a rank waits for the others before it ends with an error")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([=] {
    if (*dist) cfg->dist = nets::dist_from_env([](const char* n) { return std::getenv(n); }, *dist_store, *dist_timeout);
    else if (!dist_store->empty()) throw std::invalid_argument("train --dist-store needs --dist");
    const bool root = cfg->dist.rank == 0;
    cfg->zoom_stop = !(*no_augment || *no_zoom);
    cfg->zero_cap = !(*no_augment || *no_cap);
    cfg->sub_crop = !(*no_augment || *no_crop);
    cfg->filtering = !(*no_augment || *no_filter);
    cfg->flip = !(*no_augment || *no_flip);
    cfg->data_dirs = data::find_datasets(cfg->data_dirs);
    cfg->val_data = data::find_datasets(cfg->val_data);
    // A slip of --out must not replace a model (a long training, or a shipped one).
    cfg->out = nets::model_stem(cfg->out);
    if (cfg->resume && !std::filesystem::exists(cfg->out + ".last.state.json") &&
        !std::filesystem::exists(cfg->out + ".frames.last.state.json"))
      throw std::invalid_argument("train --resume: no checkpoint to resume from (" + cfg->out + ".last.state.json, " +
                                  cfg->out + ".frames.last.state.json)");
    for (const std::string& f : {nets::weights_path(cfg->out), nets::card_path(cfg->out)})
      if (root && !cfg->resume && !*overwrite && std::filesystem::exists(f))  // rank 0 alone writes the model
        throw std::invalid_argument("train --out: " + f + " exists; pass --overwrite to replace that model");
    install_sigint_stop();
    cfg->should_stop = [] { return stop_requested(); };
    const nets::TrainReport r = nets::train(*cfg, std::cerr);
    if (!root) {
      std::printf("rank %d of %d: done (rank 0 wrote %s)\n", cfg->dist.rank, cfg->dist.world_size, cfg->out.c_str());
      return;
    }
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
