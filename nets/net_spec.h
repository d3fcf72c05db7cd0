// Network shapes as data: the architecture of SpeedNet / LateralNet is fully described by a
// NetSpec, which the model card stores and the loader rebuilds from. Torch-free.
//
// Contract: validate() throws std::invalid_argument naming the offending field; a NetSpec that
// validates builds a network (conv maps stay >= 1 x 1 for the input size) of at most
// NetLimits::kMaxParameters parameters and kMaxActivations conv-map values per frame, every
// field within NetLimits — so a card cannot make LibTorch allocate terabytes.
// parameter_count() is computed from the shapes alone, in 64 bits, and equals the built net's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sp::nets {

/// Bounds on every architecture field (far above the shipped nets: SpeedNet has 7 convs of at
/// most 48 channels and ~1.0 M parameters).
struct NetLimits {
  static constexpr int kMaxInputPixels = 4096;      ///< input_h, input_w
  static constexpr int kMaxConvs = 32;
  static constexpr int kMaxChannels = 2048;          ///< out_channels
  static constexpr int kMaxKernel = 64;
  static constexpr int kMaxStride = 64;
  static constexpr int kMaxFcLayers = 8;
  static constexpr int kMaxWidth = 65536;            ///< fc widths, temporal
  static constexpr std::int64_t kMaxParameters = 100'000'000;   ///< 400 MB of float weights
  static constexpr std::int64_t kMaxActivations = 100'000'000;  ///< conv-map values per frame
};

struct ConvSpec {
  int out_channels = 16;
  int kernel = 3;  ///< square kernel, pixels
  int stride = 1;  ///< pixels; no padding
};

/// Which network and which training loss.
enum class Arch {
  kVanilla,  ///< SpeedNet, an FC layer in place of the LSTM: no temporal state
  kLstm,     ///< SpeedNet with LSTM, lambda_p = 0
  kLstmLp,   ///< SpeedNet with LSTM, lambda_p > 0 (temporal-difference penalty)
  kLateral,  ///< LateralNet: curvature from one frame
};

Arch arch_from_string(const std::string& name);  ///< "vanilla" | "lstm" | "lstm_lp" | "lateral"
std::string to_string(Arch arch);
[[nodiscard]] inline bool is_recurrent(Arch a) { return a == Arch::kLstm || a == Arch::kLstmLp; }
[[nodiscard]] inline bool is_speed(Arch a) { return a != Arch::kLateral; }

struct NetSpec {
  Arch arch = Arch::kLstmLp;
  int input_h = 240;  ///< network input, pixels (after the sub-crop)
  int input_w = 300;
  std::vector<ConvSpec> convs;
  std::vector<int> fc;     ///< hidden FC widths before the temporal layer (SpeedNet: 2 of them)
  int temporal = 32;       ///< LSTM hidden size (vanilla: width of the FC in its place); 0: none
  /// SpeedNet with LSTM only: a second linear output of the LSTM state, trained on the ego speed
  /// now (an auxiliary task, as the speed branch of Codevilla et al. 2019, CILRS). The target
  /// speed stays the net's one output; the head asks the state to carry how fast the car moves.
  bool ego_head = false;
  /// SpeedNet only: the trunk sees each frame and its difference from the frame before it (six
  /// channels, preprocess.h with_motion()), so a single frame's features can tell how the scene
  /// moves, which the per-frame trunk cannot (docs/results.md, the ego-speed head).
  bool motion_input = false;
  [[nodiscard]] int input_channels() const { return motion_input ? 6 : 3; }
  void validate() const;
  /// Trainable parameters of the network this spec builds (call on a validated spec).
  [[nodiscard]] std::int64_t parameter_count() const;
};

/// The default shapes: SpeedNet has 7 convs (kernels 7,5,5,3,3,3,3; strides 3,2,2,2,1,1,1),
/// FC 100 -> 50, LSTM 32, FC -> 1 (3 FC + 1 LSTM); LateralNet has 5 convs, FC 64 -> 1.
NetSpec default_spec(Arch arch);

}  // namespace sp::nets
