#include "bt/factory.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "bt/actions/always_failure_node.h"
#include "bt/actions/always_success_node.h"
#include "bt/actions/entry_updated_nodes.h"
#include "bt/actions/script_nodes.h"
#include "bt/actions/unset_blackboard_node.h"
#include "bt/actions/set_blackboard_node.h"
#include "bt/actions/sleep_node.h"
#include "bt/controls/fallback_node.h"
#include "bt/controls/if_then_else_node.h"
#include "bt/controls/parallel_all_node.h"
#include "bt/controls/parallel_node.h"
#include "bt/controls/reactive_fallback.h"
#include "bt/controls/reactive_sequence.h"
#include "bt/controls/sequence_node.h"
#include "bt/controls/sequence_with_memory_node.h"
#include "bt/controls/switch_node.h"
#include "bt/controls/try_catch_node.h"
#include "bt/controls/while_do_else_node.h"
#include "bt/decorators/delay_node.h"
#include "bt/decorators/force_failure_node.h"
#include "bt/decorators/force_success_node.h"
#include "bt/decorators/inverter_node.h"
#include "bt/decorators/keep_running_until_failure_node.h"
#include "bt/decorators/loop_node.h"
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
  registerNodeType<SequenceNode>("AsyncSequence", true);
  registerNodeType<SequenceWithMemoryNode>("SequenceWithMemory");
  registerNodeType<SequenceWithMemoryNode>("SequenceStar");  // BT.CPP's v3 name, kept by v4
  registerNodeType<ReactiveSequence>("ReactiveSequence");
  registerNodeType<FallbackNode>("Fallback");
  registerNodeType<FallbackNode>("AsyncFallback", true);
  registerNodeType<ReactiveFallback>("ReactiveFallback");
  registerNodeType<ParallelNode>("Parallel");
  registerNodeType<ParallelAllNode>("ParallelAll");
  registerNodeType<IfThenElseNode>("IfThenElse");
  registerNodeType<WhileDoElseNode>("WhileDoElse");
  registerNodeType<TryCatchNode>("TryCatch");
  registerNodeType<SwitchNode<2>>("Switch2");
  registerNodeType<SwitchNode<3>>("Switch3");
  registerNodeType<SwitchNode<4>>("Switch4");
  registerNodeType<SwitchNode<5>>("Switch5");
  registerNodeType<SwitchNode<6>>("Switch6");
  for (const char* id : {"IfThenElse", "WhileDoElse"}) {
    manifests_.at(id).min_children = 2;
    manifests_.at(id).max_children = 3;
  }
  manifests_.at("TryCatch").min_children = 2;
  for (int cases = 2; cases <= 6; ++cases) {
    TreeNodeManifest& manifest = manifests_.at("Switch" + std::to_string(cases));
    manifest.min_children = cases + 1;  // the cases and the default
    manifest.max_children = cases + 1;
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
  registerNodeType<LoopNode<int>>("LoopInt");
  registerNodeType<LoopNode<bool>>("LoopBool");
  registerNodeType<LoopNode<double>>("LoopDouble");
  registerNodeType<LoopNode<std::string>>("LoopString");
  registerNodeType<EntryUpdatedDecorator>("SkipUnlessUpdated", NodeStatus::SKIPPED);
  registerNodeType<EntryUpdatedDecorator>("WaitValueUpdate", NodeStatus::RUNNING);
  registerNodeType<PreconditionNode>("Precondition");

  registerNodeType<AlwaysSuccessNode>("AlwaysSuccess");
  registerNodeType<AlwaysFailureNode>("AlwaysFailure");
  registerNodeType<SleepNode>("Sleep");
  registerNodeType<SetBlackboardNode>("SetBlackboard");
  registerNodeType<UnsetBlackboardNode>("UnsetBlackboard");
  registerNodeType<EntryUpdatedAction>("WasEntryUpdated");
  registerNodeType<ScriptNode>("Script");
  registerNodeType<ScriptCondition>("ScriptCondition");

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
  const bool top_level = include_depth_ == 0;
  if (top_level && !loaded_any_document_) first_file_ = file;
  XmlLoader::load(*this, xml_text, file, top_level);
  if (top_level) loaded_any_document_ = true;
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(std::string_view xml_text) {
  loadDocument(xml_text, "");
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::string& path) {
  loadFile(path, "", 0);
}

void BehaviorTreeFactory::loadFile(const std::string& path, const std::string& includer,
                                   int include_line) {
  // Errors about the file itself are reported at the <include> that named it, if any.
  const auto fail = [&](const std::string& reason) {
    if (include_line > 0) {
      throw LoadError(includer, include_line, "", "<include path=\"" + path + "\">: " + reason);
    }
    throw LoadError(path, 0, "", reason);
  };
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail("cannot open the file (it does not exist)");
  if (!std::filesystem::is_regular_file(status)) {
    fail("not a regular file (a tree must be a file of at most " +
         std::to_string(kMaxTreeFileBytes) + " bytes)");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) fail("cannot read the file size: " + ec.message());
  if (size > kMaxTreeFileBytes) {
    fail("file of " + std::to_string(size) + " bytes, more than the " +
         std::to_string(kMaxTreeFileBytes) + " a tree file may have");
  }
  std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) canonical = path;
  if (std::find(include_stack_.begin(), include_stack_.end(), canonical) != include_stack_.end()) {
    std::string chain;
    for (const std::string& file : include_stack_) chain += file + " -> ";
    fail("include cycle: " + chain + canonical);
  }
  if (include_line > 0 && loaded_files_.count(canonical) > 0) return;  // already read once
  if (static_cast<int>(include_stack_.size()) >= kMaxIncludeDepth) {
    fail("includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
  }
  if (loaded_files_.size() >= kMaxIncludedFiles) {
    fail("more than " + std::to_string(kMaxIncludedFiles) + " tree files loaded");
  }

  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open the file");
  std::string content(static_cast<std::size_t>(size), '\0');
  in.read(content.data(), static_cast<std::streamsize>(size));
  content.resize(static_cast<std::size_t>(in.gcount()));
  if (in.peek() != std::char_traits<char>::eof()) fail("the file grew while being read");

  include_stack_.push_back(canonical);
  if (include_line > 0) ++include_depth_;
  try {
    loadDocument(content, path);
  } catch (...) {
    include_stack_.pop_back();
    if (include_line > 0) --include_depth_;
    throw;
  }
  include_stack_.pop_back();
  if (include_line > 0) --include_depth_;
  loaded_files_.insert(canonical);
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() {
  trees_.clear();
  main_tree_to_execute_.clear();
  first_file_.clear();
  loaded_any_document_ = false;
  loaded_files_.clear();
  model_declarations_.clear();
  unnamed_trees_ = 0;
}

void BehaviorTreeFactory::registerScriptingEnum(const std::string& name, int value) {
  const bool identifier =
      !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) != 0 || name[0] == '_') &&
      std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
      });
  if (!identifier || name == "true" || name == "false") {
    throw LogicError("scripting enum '" + name + "' is not an identifier");
  }
  if (const auto it = enums_.find(name); it != enums_.end() && it->second != value) {
    throw LogicError("scripting enum '" + name + "' is already registered with the value " +
                     std::to_string(it->second));
  }
  enums_[name] = value;
}

void BehaviorTreeFactory::setMainTreeToExecute(const std::string& tree_id) {
  if (trees_.count(tree_id) == 0) {
    std::string known;
    for (const auto& [id, source] : trees_) known += (known.empty() ? "" : ", ") + id;
    throw LoadError(first_file_, 0, "",
                    "no BehaviorTree with ID '" + tree_id + "' (registered: " +
                        (known.empty() ? std::string("none") : known) + ")");
  }
  main_tree_to_execute_ = tree_id;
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
  std::string known;
  for (const auto& [id, source] : trees_) known += (known.empty() ? "" : ", ") + id;
  throw LoadError(first_file_, 0, "",
                  "no main_tree_to_execute attribute and " + std::to_string(trees_.size()) +
                      " trees registered (" + (known.empty() ? std::string("none") : known) +
                      "): name the tree to create (tree check --main ID)");
}

Tree BehaviorTreeFactory::createTreeFromText(std::string_view xml_text, Blackboard::Ptr blackboard) {
  registerBehaviorTreeFromText(xml_text);
  return createMainTree(std::move(blackboard));
}

}  // namespace sp::bt
