// Model files: MODEL.pt (torch::save of the module) + MODEL.json (the card, model_card.h).
//
// Contract:
//  - save_model() writes both files (card parameter_count and weights_digest filled from the
//    net) so that a reader never uses a mismatched pair, whenever a kill strikes:
//      1. MODEL.pt.tmp  <- the weights;  digest = fnv1a64(their bytes)
//      2. MODEL.json.tmp <- the card with that digest (itself written atomically)
//      3. rename MODEL.pt.tmp -> MODEL.pt      (new weights, old card: digests differ)
//      4. rename MODEL.json.tmp -> MODEL.json  (new pair)
//    Before 3 a reader sees the old pair; after 4 the new one; between 3 and 4 (or after a
//    kill there) the card's digest does not match MODEL.pt, and load_model() rolls forward to
//    MODEL.json.tmp, whose digest does. No directory rename is needed, so the shipped
//    file layout (MODEL.pt beside MODEL.json) stays as it is.
//  - load_model() rebuilds the network from the card and loads the weights, checking every
//    parameter and buffer the card's architecture expects by name and shape, that the file
//    holds no tensor the architecture lacks, and the card's parameter_count. Any failure —
//    missing file, corrupt card or weights, arch/shape mismatch — throws ModelError naming
//    the file and the first difference. The weights are read once into memory (at most
//    kMaxWeightsBytes); the card's weights_digest (when it has one) must match their bytes,
//    or MODEL.json.tmp's must (the interrupted save above); otherwise ModelError "card/weights
//    mismatch". The loaded net is in eval() mode.
#pragma once

#include <string>

#include "nets/model_card.h"
#include "nets/net_factory.h"

namespace sp::nets {

inline constexpr std::size_t kMaxWeightsBytes = 4u * 100'000'000u + (64u << 20);

struct LoadedModel {
  ModelCard card;
  Net net;
};

void save_model(const std::string& model, Net& net, ModelCard card);
LoadedModel load_model(const std::string& model);

}  // namespace sp::nets
