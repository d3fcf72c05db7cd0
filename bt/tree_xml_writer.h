// TreeXmlWriter: writes the trees a factory has loaded back as one BTCPP_format="4" document, and
// the SubTree models Groot2 needs to show a SubTree's remapped ports.
//
//   subtreeModels(factory)  one TreeNodeManifest (type SubTree) per registered BehaviorTree: its
//                           ports are the attributes the <SubTree ID="X" .../> elements remap
//                           plus the ports a <TreeNodesModel><SubTree ID="X"> declares. A declared
//                           port keeps its direction; otherwise the direction is read from the
//                           subtree's body (the "{port}" entry used by an input, an output or
//                           both: input_port, output_port, inout_port); unused ports are inputs.
//   writeTreeXML(factory)   <root BTCPP_format="4" main_tree_to_execute=...> with every
//                           registered BehaviorTree (sorted by ID, included files flattened in),
//                           then a <TreeNodesModel> of the custom nodes and the SubTree models.
// Round trip: loading the written text into a factory with the same nodes registers the same
// trees, builds the same nodes with the same ports (describe() is equal), and writing again gives
// the same text.
#pragma once

#include <map>
#include <string>

#include "bt/factory.h"

namespace sp::bt {

std::map<std::string, TreeNodeManifest> subtreeModels(const BehaviorTreeFactory& factory);

std::string writeTreeXML(const BehaviorTreeFactory& factory);

}  // namespace sp::bt
