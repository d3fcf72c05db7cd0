// TreeBuilder: instantiates a validated BehaviorTree (and its SubTrees) into a Tree.
//
// Contract: every node gets its NodeConfig (blackboard, port attributes split into input/output
// remappings, declared ports, path, XML line, the tree's clock context); nodes are stored
// parents-first. Each SubTree instance gets a child blackboard with the remappings of its
// attributes. Unknown SubTree IDs and recursive SubTrees are LoadError with the SubTree's line.
#pragma once

#include <string>

#include "bt/factory.h"

namespace sp::bt {

class TreeBuilder {
 public:
  static Tree build(const BehaviorTreeFactory& factory, const std::string& tree_id,
                    Blackboard::Ptr blackboard);
};

}  // namespace sp::bt
