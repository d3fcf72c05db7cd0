#include "bt/actions/set_blackboard_node.h"

namespace sp::bt {

NodeStatus SetBlackboardNode::tick() {
  const Expected<std::string> key_text = getRawPortValue("output_key");
  if (!key_text) throw RuntimeError(key_text.error());
  const std::string key = blackboardPointer(*key_text).value_or(*key_text);
  const Expected<std::string> value_text = getRawPortValue("value");
  if (!value_text) throw RuntimeError(value_text.error());

  Result written;
  if (const auto source = blackboardPointer(*value_text)) {
    written = blackboard()->copyEntry(resolveKey(*source, "value"), key);
  } else {
    written = blackboard()->set(key, *value_text);
  }
  last_error_ = written ? std::string() : fullPath() + ": " + written.error();
  return written ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace sp::bt
