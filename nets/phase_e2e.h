// Training phase 3, end to end (nets/trainer.h; lstm, lstm_lp; off unless cfg.e2e_steps > 0):
// trunk, FC layers and LSTM train together by truncated BPTT over short frame windows, so that
// the per-frame features can learn what only a sequence shows (motion: standing starts, the
// car at rest). It fine-tunes a net whose per-frame part and head are already trained (the
// phases before it, or --e2e-from MODEL).
//
// One step = e2e_accum micro-batches, one Adam step. A micro-batch draws e2e_batch windows
// (BurnInSampler, nets/window_sampler.h), each with its own sub-crop offset (uniform, or the
// centre without sub-crop) and mirror draw flip_drawn(seed, 3000, window index):
//   burn-in   frames [start - burn, start), burn = min(e2e_burn_in, start), run through the net
//             without gradient from a zero state (cfg.state_from_start: from the state the
//             head reaches over frames [0, start - burn) as features cached when the phase
//             begins, centre crop, not mirrored); only the LSTM state they reach is kept. The
//             burn-in thus counts in no loss and holds no activations (memory: the trunk stores
//             activations for e2e_batch x e2e_window frames only);
//   window    frames [start, start + e2e_window) from that state (detached), with gradient
//             through the LSTM over the window and through the trunk on every frame;
//   loss      MSE + lambda_p Lp + lambda_reg L2 (+ lambda_ego Lego with an ego-speed head)
//             (loss.h) over the window, divided by e2e_accum; the gradients add up over the
//             micro-batches.
// Learning rate e2e_lr on the run's schedule over e2e_steps steps; validated e2e_rounds times
// by streaming the validation sequences through the whole net (train_run.h). Before the first
// step the net is validated once (TrainReport::e2e_start_val_mae); cfg.out is replaced only
// when a round beats that figure, cfg.out.last every round.
//
// Contract: `net` is recurrent; throws std::invalid_argument when no training sequence holds
// e2e_window frames, std::runtime_error on a non-finite loss.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "nets/loss.h"
#include "nets/train_run.h"

namespace sp::nets {

void e2e_phase(Run& run, Net& net, ModelCard& card, const LossWeights& weights);

/// The two halves of a micro-batch, shared with bench/nets/nets_bench.cpp so that the benchmark
/// times this code: the LSTM state [1,B,hidden] after each window's burn-in frames from `from`
/// (undefined: the zero state), without gradient (burn [N,3,H,W] holds window b's counts[b]
/// frames back to back; 0 frames: the state it started from) ...
LstmState burn_in_state(SpeedNet& sn, const torch::Tensor& burn, const std::vector<int64_t>& counts,
                        const LstmState& from = {});
/// ... and forward x [B,W,3,H,W] from that state, loss against y [B,W] (and, for a net with an
/// ego-speed head, its output against `ego` [B,W]), backward of loss / accum (gradients
/// accumulate; the caller zeroes them and steps the optimizer).
LossTerms e2e_backward(Net& net, const torch::Tensor& x, const torch::Tensor& y, const LstmState& state,
                       const LossWeights& weights, int accum, const torch::Tensor& ego = {});

}  // namespace sp::nets
