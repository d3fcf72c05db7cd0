// speedpilot behavior-tree core: everything an application includes.
//
// This is NOT BehaviorTree.CPP. Debian 12 ships no BehaviorTree.CPP package, so sp::bt is a small
// core written for this project that follows BehaviorTree.CPP v4's semantics, API names and XML
// format (`<root BTCPP_format="4">`, TreeNodesModel) closely enough that trees and node models
// round-trip through Groot2 and the BT.CPP documentation applies. Differences, all deliberate:
//   - no scripting language: scripting attributes (_skipIf, _post, ...) and Script nodes are
//     load errors;
//   - time comes from an injected sp::Clock (Timeout, Delay, Sleep), there are no threads and no
//     asynchronous actions; the caller advances the clock between ticks;
//   - Repeat / RetryUntilSuccessful with -1 do one cycle per tick (a tick always terminates);
//   - ReactiveSequence / ReactiveFallback halt a previously running child instead of throwing.
// See docs/behavior_tree.md.
#pragma once

#include "app/bt/action_node.h"
#include "app/bt/blackboard.h"
#include "app/bt/condition_node.h"
#include "app/bt/control_node.h"
#include "app/bt/decorator_node.h"
#include "app/bt/factory.h"
#include "app/bt/introspection.h"
#include "app/bt/subtree_node.h"
#include "app/bt/tree.h"
#include "app/bt/tree_node.h"
#include "app/bt/tree_nodes_model.h"
