// Training-run output that is not the model: the progress bar with ETA, the per-epoch CSV log
// and the loss/metric plot. Torch-free.
//
// Contract: ProgressBar redraws one line (\r) at most every 0.25 s of wall time (UI only, never
// on a simulated path); write_train_log() writes OUT.log.csv and OUT.train.png and throws
// std::runtime_error naming the file when it cannot.
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "nets/trainer.h"

namespace sp::nets {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::size_t total, std::string prefix);
  /// A bar left unfinished (an error unwinding the step loop) ends its line, so the error
  /// message that follows starts on a line of its own.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void update(std::size_t done, const std::string& extra);
  void finish(const std::string& extra);

 private:
  void draw(std::size_t done, const std::string& extra);
  std::ostream& out_;
  std::size_t total_;
  std::string prefix_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false;
};

/// step_loss: the training loss of every step (plotted smoothed), for the first panel.
void write_train_log(const std::string& model, const std::vector<EpochLog>& epochs,
                     const std::vector<double>& step_loss, bool speed);

}  // namespace sp::nets
