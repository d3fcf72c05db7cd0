// Streaming prediction over one whole sequence, as the car would see it: centre crop, state
// zeroed at the first frame and carried to the last. Frames go through in chunks of `chunk`
// (same result as frame by frame: see the streaming test) to amortize the per-call overhead.
//
// Contract: returns one SI value (label units x label_scale) per frame, in order; `frame(k)`
// must return the BGR camera frame k. With `ego` given and a SpeedNet with an ego-speed head, it
// receives that head's estimate of the speed now per frame (m/s; left empty without the head).
#pragma once

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

#include "nets/model_card.h"
#include "nets/net_factory.h"

namespace sp::nets {

std::vector<double> predict_frames(Net& net, const ModelCard& card, const std::function<cv::Mat(std::size_t)>& frame,
                                   std::size_t n, int chunk = 32, std::vector<double>* ego = nullptr);

}  // namespace sp::nets
