#include "bt/factory.h"

#include <tinyxml2.h>

#include <fstream>
#include <sstream>

#include "bt/actions/always_failure_node.h"
#include "bt/actions/always_success_node.h"
#include "bt/actions/set_blackboard_node.h"
#include "bt/actions/sleep_node.h"
#include "bt/controls/fallback_node.h"
#include "bt/controls/if_then_else_node.h"
#include "bt/controls/parallel_node.h"
#include "bt/controls/reactive_fallback.h"
#include "bt/controls/reactive_sequence.h"
#include "bt/controls/sequence_node.h"
#include "bt/controls/sequence_with_memory_node.h"
#include "bt/controls/while_do_else_node.h"
#include "bt/decorators/delay_node.h"
#include "bt/decorators/force_failure_node.h"
#include "bt/decorators/force_success_node.h"
#include "bt/decorators/inverter_node.h"
#include "bt/decorators/keep_running_until_failure_node.h"
#include "bt/decorators/repeat_node.h"
#include "bt/decorators/retry_node.h"
#include "bt/decorators/run_once_node.h"
#include "bt/decorators/timeout_node.h"
#include "bt/tree_builder.h"
#include "bt/xml_loader.h"

namespace sp::bt {

namespace {

// Names that mean something in the XML format itself and cannot be node IDs.
bool isReservedId(const std::string& id) {
  return explicitTagType(id) != NodeType::Undefined || id == "root" || id == "BehaviorTree" ||
         id == "TreeNodesModel" || id == "include";
}

}  // namespace

BehaviorTreeFactory::BehaviorTreeFactory(const sp::Clock& clock) : clock_(&clock) {
  registerBuiltins();
}

BehaviorTreeFactory::~BehaviorTreeFactory() = default;

void BehaviorTreeFactory::registerBuiltins() {
  registerNodeType<SequenceNode>("Sequence");
  registerNodeType<SequenceWithMemoryNode>("SequenceWithMemory");
  registerNodeType<ReactiveSequence>("ReactiveSequence");
  registerNodeType<FallbackNode>("Fallback");
  registerNodeType<ReactiveFallback>("ReactiveFallback");
  registerNodeType<ParallelNode>("Parallel");
  registerNodeType<IfThenElseNode>("IfThenElse");
  registerNodeType<WhileDoElseNode>("WhileDoElse");
  for (const char* id : {"IfThenElse", "WhileDoElse"}) {
    manifests_.at(id).min_children = 2;
    manifests_.at(id).max_children = 3;
  }

  registerNodeType<InverterNode>("Inverter");
  registerNodeType<ForceSuccessNode>("ForceSuccess");
  registerNodeType<ForceFailureNode>("ForceFailure");
  registerNodeType<RetryNode>("RetryUntilSuccessful");
  registerNodeType<RepeatNode>("Repeat");
  registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure");
  registerNodeType<TimeoutNode>("Timeout");
  registerNodeType<DelayNode>("Delay");
  registerNodeType<RunOnceNode>("RunOnce");

  registerNodeType<AlwaysSuccessNode>("AlwaysSuccess");
  registerNodeType<AlwaysFailureNode>("AlwaysFailure");
  registerNodeType<SleepNode>("Sleep");
  registerNodeType<SetBlackboardNode>("SetBlackboard");

  for (const auto& [id, manifest] : manifests_) builtins_.insert(id);
}

void BehaviorTreeFactory::registerBuilder(TreeNodeManifest manifest, NodeBuilder builder) {
  const std::string id = manifest.registration_id;
  if (id.empty() || isReservedId(id)) {
    throw LogicError("cannot register a node with the ID '" + id + "' (reserved by the format)");
  }
  if (manifests_.count(id) > 0) throw LogicError("node ID '" + id + "' is already registered");
  if (manifest.type == NodeType::Undefined || manifest.type == NodeType::SubTree) {
    throw LogicError("node '" + id + "' needs a node type (Action, Condition, Control, Decorator)");
  }
  switch (manifest.type) {
    case NodeType::Control:
      manifest.min_children = 1;
      manifest.max_children = -1;
      break;
    case NodeType::Decorator:
      manifest.min_children = 1;
      manifest.max_children = 1;
      break;
    default:
      manifest.min_children = 0;
      manifest.max_children = 0;
      break;
  }
  manifests_.emplace(id, std::move(manifest));
  builders_.emplace(id, std::move(builder));
}

void BehaviorTreeFactory::registerSimpleCondition(const std::string& id,
                                                  SimpleConditionNode::TickFunctor tick,
                                                  PortsList ports) {
  TreeNodeManifest manifest{NodeType::Condition, id, std::move(ports), {}, 0, 0};
  registerBuilder(std::move(manifest),
                  [tick = std::move(tick)](const std::string& name, const NodeConfig& config) {
                    return std::make_unique<SimpleConditionNode>(name, config, tick);
                  });
}

void BehaviorTreeFactory::registerSimpleAction(const std::string& id,
                                               SimpleActionNode::TickFunctor tick,
                                               PortsList ports) {
  TreeNodeManifest manifest{NodeType::Action, id, std::move(ports), {}, 0, 0};
  registerBuilder(std::move(manifest),
                  [tick = std::move(tick)](const std::string& name, const NodeConfig& config) {
                    return std::make_unique<SimpleActionNode>(name, config, tick);
                  });
}

bool BehaviorTreeFactory::unregisterBuilder(const std::string& id) {
  if (builtins_.count(id) > 0 || manifests_.count(id) == 0) return false;
  manifests_.erase(id);
  builders_.erase(id);
  return true;
}

const TreeNodeManifest* BehaviorTreeFactory::manifest(const std::string& id) const {
  const auto it = manifests_.find(id);
  return it != manifests_.end() ? &it->second : nullptr;
}

void BehaviorTreeFactory::loadDocument(std::string_view xml_text, const std::string& file) {
  XmlLoader::load(*this, xml_text, file);
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(std::string_view xml_text) {
  loadDocument(xml_text, "");
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError(path, 0, "", "cannot open the file");
  std::stringstream content;
  content << in.rdbuf();
  loadDocument(content.str(), path);
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() {
  trees_.clear();
  main_tree_to_execute_.clear();
}

std::vector<std::string> BehaviorTreeFactory::registeredBehaviorTrees() const {
  std::vector<std::string> ids;
  for (const auto& [id, source] : trees_) ids.push_back(id);
  return ids;
}

Tree BehaviorTreeFactory::createTree(const std::string& tree_id, Blackboard::Ptr blackboard) const {
  return TreeBuilder::build(*this, tree_id, std::move(blackboard));
}

Tree BehaviorTreeFactory::createMainTree(Blackboard::Ptr blackboard) const {
  if (!main_tree_to_execute_.empty()) return createTree(main_tree_to_execute_, std::move(blackboard));
  if (trees_.size() == 1) return createTree(trees_.begin()->first, std::move(blackboard));
  throw LoadError("", 0, "",
                  "no main_tree_to_execute attribute and " + std::to_string(trees_.size()) +
                      " trees registered: name the tree to create");
}

Tree BehaviorTreeFactory::createTreeFromText(std::string_view xml_text, Blackboard::Ptr blackboard) {
  registerBehaviorTreeFromText(xml_text);
  return createMainTree(std::move(blackboard));
}

}  // namespace sp::bt
