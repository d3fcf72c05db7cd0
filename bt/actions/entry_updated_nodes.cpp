#include "bt/actions/entry_updated_nodes.h"

namespace sp::bt::detail {

std::string entryKey(const TreeNode& node) {
  const auto it = node.config().input_ports.find("entry");
  if (it == node.config().input_ports.end() || it->second.empty()) {
    throw LogicError("'" + node.registrationName() + "' needs the port 'entry'");
  }
  return blackboardPointer(it->second).value_or(it->second);
}

}  // namespace sp::bt::detail
