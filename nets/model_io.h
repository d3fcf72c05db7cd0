// Model files: MODEL.pt (torch::save of the module) + MODEL.json (the card, model_card.h).
//
// Contract:
//  - save_model() writes both files (card parameter_count filled from the net); the weights
//    go through a temp file and rename, so a crash never leaves a half-written MODEL.pt.
//  - load_model() rebuilds the network from the card and loads the weights, checking every
//    parameter and buffer the card's architecture expects by name and shape, that the file
//    holds no tensor the architecture lacks, and the card's parameter_count. Any failure —
//    missing file, corrupt card or weights, arch/shape mismatch — throws ModelError naming
//    the file and the first difference. The loaded net is in eval() mode.
#pragma once

#include <string>

#include "nets/model_card.h"
#include "nets/net_factory.h"

namespace sp::nets {

struct LoadedModel {
  ModelCard card;
  Net net;
};

void save_model(const std::string& model, Net& net, ModelCard card);
LoadedModel load_model(const std::string& model);

}  // namespace sp::nets
