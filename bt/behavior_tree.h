// speedpilot behavior-tree core: everything an application includes.
//
// This is NOT BehaviorTree.CPP. Debian 12 ships no BehaviorTree.CPP package, so sp::bt is a small
// core written for this project that follows BehaviorTree.CPP v4's semantics, API names and XML
// format (`<root BTCPP_format="4">`, TreeNodesModel) closely enough that trees and node models
// round-trip through Groot2 and the BT.CPP documentation applies. Differences, all deliberate:
//   - BT.CPP v4 scripting (bt/script.h: Script, ScriptCondition, Precondition, _skipIf, _post,
//     ...) is parsed at load time; the few BT.CPP nodes not implemented are load errors;
//   - time comes from an injected sp::Clock (Timeout, Delay, Sleep), there are no threads and no
//     asynchronous actions; the caller advances the clock between ticks;
//   - Repeat / RetryUntilSuccessful with -1 do one cycle per tick (a tick always terminates);
//   - ReactiveSequence / ReactiveFallback halt a previously running child instead of throwing.
// See docs/behavior_tree.md.
#pragma once

#include "bt/action_node.h"
#include "bt/blackboard.h"
#include "bt/condition_node.h"
#include "bt/control_node.h"
#include "bt/decorator_node.h"
#include "bt/factory.h"
#include "bt/introspection.h"
#include "bt/subtree_node.h"
#include "bt/tree.h"
#include "bt/tree_node.h"
#include "bt/script.h"
#include "bt/tree_nodes_model.h"
#include "bt/tree_xml_writer.h"
