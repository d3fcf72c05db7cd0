// TreeNodesModel: the node declarations Groot2 needs to edit our trees (BT.CPP v4 format).
//
//   writeTreeNodesModelXML(factory) returns a complete `<root BTCPP_format="4">` document whose
//   <TreeNodesModel> lists every registered custom node (built-ins too when asked) with its
//   ports: <input_port|output_port|inout_port name type default>description</...>.
//   parseTreeNodesModelXML(text) reads such a document back (what registerBehaviorTreeFromText
//   does with the model sections of a tree file, without the registry check).
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "bt/factory.h"

namespace sp::bt {

/// `include_subtrees`: also a <SubTree ID> model (with its ports, see subtreeModels in
/// bt/tree_xml_writer.h) for every registered BehaviorTree.
std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory,
                                   bool include_builtin = false, bool include_subtrees = false);

std::map<std::string, TreeNodeManifest> parseTreeNodesModelXML(std::string_view xml_text);

}  // namespace sp::bt
