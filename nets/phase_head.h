// Training phase 2, the temporal head (nets/trainer.h; lstm, lstm_lp): the per-frame part is
// frozen; its fc2 features of every training sequence are computed once (cfg.crop_copies copies
// per sequence, copy k at sub-crop offset crop_offset(seed, 1000 + k, seq) and mirrored when
// flip_drawn(seed, 1000 + k, seq)); the LSTM + output layer train on them by truncated BPTT:
// each step draws cfg.batch windows (WindowSampler, nets/window_sampler.h) of burn_in + window
// frames from a zero state, the burn-in masked out of the loss; with cfg.state_from_start, windows
// of `window` frames, all counted, each from the state the LSTM (no gradient) reaches over its
// sequence's frames before it — the state it has there at inference, where the state is zero
// only at a sequence's first frame. Loss MSE + lambda_p Lp +
// lambda_reg L2 (loss.h) over head_steps steps, validated head_rounds times by streaming the
// validation features through the head. Saves cfg.out at each improvement, cfg.out.last every
// round.
//
// Contract: `net` is recurrent with its per-frame part trained; throws std::invalid_argument
// when no training sequence is long enough for one window, std::runtime_error on a non-finite
// loss. On return the per-frame parameters are still frozen (requires_grad false).
#pragma once

#include "nets/loss.h"
#include "nets/train_run.h"

namespace sp::nets {

void head_phase(Run& run, Net& net, ModelCard& card, const LossWeights& weights);

/// fc2 features [n, F] of every frame of `seq` at sub-crop offset crop_x (mirrored if flip), no
/// gradient; shared with the end-to-end phase's state from the start.
torch::Tensor sequence_features(SpeedNet& net, const ModelCard& card, FrameCache& cache, const TrainSequence& seq,
                                int crop_x, bool flip);
/// The LSTM state [1,B,hidden] the head reaches over each of `prefixes` (features [n_b, F]) from
/// window b's slice of `from` (undefined: the zero state); an undefined or empty prefix keeps
/// the state it starts from. No gradient.
LstmState states_after(SpeedNet& sn, const std::vector<torch::Tensor>& prefixes, const LstmState& from = {});

}  // namespace sp::nets
