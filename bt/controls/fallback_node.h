// Fallback (BT.CPP v4 "Fallback", a.k.a. Selector): tries its children in order, OR semantics.
//
// Status contract:
//   - A child returning FAILURE or SKIPPED moves on to the next child in the same tick.
//   - RUNNING: returns RUNNING and resumes at that child on the next tick.
//   - SUCCESS: all children are reset, index 0, SUCCESS.
//   - All children failed: reset, index 0, FAILURE (SKIPPED when every child was SKIPPED).
//   - halt(): halts the running child, resets the index.
// AsyncFallback (async = true): after a child that went from IDLE to FAILURE in one tick it
// returns RUNNING and tries the next child on the next tick.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class FallbackNode : public ControlNode {
 public:
  FallbackNode(const std::string& name, const NodeConfig& config, bool async = false)
      : ControlNode(name, config), async_(async) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  bool all_skipped_ = true;
  bool async_ = false;
};

}  // namespace sp::bt
