// BehaviorTreeFactory: node registry, XML tree registry and tree builder (BT.CPP v4 API).
//
// Contract:
//   - registerNodeType<T>("ID", extra...) registers a node class constructed as
//     T(name, config, extra...); its ports are T::providedPorts() when T declares one. The node
//     type (Action / Condition / Control / Decorator) follows T's base class.
//   - registerSimpleCondition / registerSimpleAction register a lambda NodeStatus(TreeNode&).
//   - registerBehaviorTreeFromText / FromFile parse `<root BTCPP_format="4">` documents and
//     validate every tree against the registered nodes at once: unknown node IDs, unknown ports,
//     bad literals, scripting attributes, wrong child counts, malformed XML are LoadError with
//     file, line and node path. `<TreeNodesModel>` declarations are checked against the
//     registered nodes; `<include path="..."/>` loads another file (relative to this one).
//     Includes are followed once per file (a file included twice is read once); a file that
//     includes itself, directly or through others, is a LoadError naming the chain. Files must
//     be regular files of at most kMaxTreeFileBytes; XML nesting is bounded by tinyxml2 (100).
//   - A document with a single <BehaviorTree> may omit its ID (BT.CPP): it is registered as
//     "BehaviorTree_N" (N counts such trees from 0) and is the main tree when it is the only one.
//   - registerScriptingEnum("NAME", value) makes NAME a number in scripts and Switch cases.
//   - createTree("ID") builds an independent Tree (SubTree IDs resolved here, with the line of
//     the SubTree element on error); createMainTree() uses main_tree_to_execute of the first
//     top-level document loaded (includes do not set it), or the only tree; the error names the
//     file.
//   - Every tree reads time from the clock given to the constructor (it must outlive the trees).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "bt/action_node.h"
#include "bt/condition_node.h"
#include "bt/control_node.h"
#include "bt/decorator_node.h"
#include "bt/script.h"
#include "bt/tree.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace sp::bt {

inline constexpr std::uintmax_t kMaxTreeFileBytes = 8u << 20;  ///< 8 MiB per tree file
inline constexpr int kMaxIncludeDepth = 32;     ///< nested <include> levels
inline constexpr std::size_t kMaxIncludedFiles = 1024;

/// What the factory knows about a node ID (what TreeNodesModel writes).
struct TreeNodeManifest {
  NodeType type = NodeType::Undefined;
  std::string registration_id;
  PortsList ports;
  std::string description;
  int min_children = 0;  ///< checked at load time
  int max_children = 0;  ///< -1: unbounded
};

using NodeBuilder =
    std::function<std::unique_ptr<TreeNode>(const std::string& name, const NodeConfig& config)>;

/// A BehaviorTree element kept for building, with where it came from.
struct TreeSource {
  const tinyxml2::XMLElement* element = nullptr;
  std::string file;
  std::shared_ptr<tinyxml2::XMLDocument> document;
};

template <typename T>
constexpr NodeType nodeTypeOf() {
  if constexpr (std::is_base_of_v<ControlNode, T>) return NodeType::Control;
  else if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeType::Decorator;
  else if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeType::Condition;
  else if constexpr (std::is_base_of_v<ActionNodeBase, T>) return NodeType::Action;
  else return NodeType::Undefined;
}

class BehaviorTreeFactory {
 public:
  explicit BehaviorTreeFactory(const sp::Clock& clock);
  ~BehaviorTreeFactory();
  BehaviorTreeFactory(const BehaviorTreeFactory&) = delete;
  BehaviorTreeFactory& operator=(const BehaviorTreeFactory&) = delete;

  template <typename T, typename... ExtraArgs>
  void registerNodeType(const std::string& id, ExtraArgs... extra);

  void registerBuilder(TreeNodeManifest manifest, NodeBuilder builder);
  void registerSimpleCondition(const std::string& id, SimpleConditionNode::TickFunctor tick,
                               PortsList ports = {});
  void registerSimpleAction(const std::string& id, SimpleActionNode::TickFunctor tick,
                            PortsList ports = {});
  /// Removes a custom node; returns false if `id` was not registered (built-ins stay).
  bool unregisterBuilder(const std::string& id);

  void registerBehaviorTreeFromText(std::string_view xml_text);
  void registerBehaviorTreeFromFile(const std::string& path);
  void clearRegisteredBehaviorTrees();

  /// Makes `name` a number in scripts (BT.CPP's registerScriptingEnum). LogicError when `name`
  /// is not an identifier or is registered with another value.
  void registerScriptingEnum(const std::string& name, int value);
  [[nodiscard]] const ScriptingEnums& scriptingEnums() const { return enums_; }

  [[nodiscard]] std::vector<std::string> registeredBehaviorTrees() const;
  [[nodiscard]] const std::string& mainTreeToExecute() const { return main_tree_to_execute_; }
  /// Overrides main_tree_to_execute (`tree check --main ID`); LoadError if ID is not registered.
  void setMainTreeToExecute(const std::string& tree_id);
  /// The BehaviorTree elements registered so far, by ID (what TreeXmlWriter reads).
  [[nodiscard]] const std::map<std::string, TreeSource>& treeSources() const { return trees_; }

  Tree createTree(const std::string& tree_id, Blackboard::Ptr blackboard = nullptr) const;
  Tree createMainTree(Blackboard::Ptr blackboard = nullptr) const;
  /// registerBehaviorTreeFromText + createMainTree.
  Tree createTreeFromText(std::string_view xml_text, Blackboard::Ptr blackboard = nullptr);

  [[nodiscard]] const std::map<std::string, TreeNodeManifest>& manifests() const {
    return manifests_;
  }
  [[nodiscard]] const TreeNodeManifest* manifest(const std::string& id) const;
  [[nodiscard]] bool isBuiltin(const std::string& id) const { return builtins_.count(id) > 0; }
  [[nodiscard]] const std::set<std::string>& builtinNodes() const { return builtins_; }
  /// Nodes declared by the `<TreeNodesModel>` sections read so far (by ID).
  [[nodiscard]] const std::map<std::string, TreeNodeManifest>& modelDeclarations() const {
    return model_declarations_;
  }
  [[nodiscard]] const sp::Clock& clock() const { return *clock_; }
  /// What the loader accepted but found questionable ("FILE:LINE: reason"), in load order.
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class XmlLoader;
  friend class TreeBuilder;

  void registerBuiltins();
  void loadDocument(std::string_view xml_text, const std::string& file);
  /// Reads a tree file (regular, bounded) and loads it; include_line > 0 for an <include>.
  void loadFile(const std::string& path, const std::string& includer, int include_line);

  const sp::Clock* clock_;
  std::map<std::string, TreeNodeManifest> manifests_;
  std::map<std::string, NodeBuilder> builders_;
  std::set<std::string> builtins_;
  std::map<std::string, TreeSource> trees_;
  std::map<std::string, TreeNodeManifest> model_declarations_;
  std::string main_tree_to_execute_;
  std::string first_file_;                  ///< first top-level document ("" for text)
  bool loaded_any_document_ = false;
  ScriptingEnums enums_;
  std::vector<std::string> include_stack_;  ///< canonical paths being loaded (cycle check)
  std::set<std::string> loaded_files_;      ///< canonical paths fully loaded
  int include_depth_ = 0;                   ///< > 0 while loading an included file
  int unnamed_trees_ = 0;
  std::vector<std::string> warnings_;
};

template <typename T, typename... ExtraArgs>
void BehaviorTreeFactory::registerNodeType(const std::string& id, ExtraArgs... extra) {
  static_assert(nodeTypeOf<T>() != NodeType::Undefined,
                "T must derive from SyncActionNode, StatefulActionNode, ConditionNode, "
                "ControlNode or DecoratorNode");
  static_assert(std::is_constructible_v<T, const std::string&, const NodeConfig&, ExtraArgs...>,
                "T needs a constructor T(const std::string& name, const NodeConfig& config, ...)");
  TreeNodeManifest manifest;
  manifest.type = nodeTypeOf<T>();
  manifest.registration_id = id;
  if constexpr (requires { T::providedPorts(); }) manifest.ports = T::providedPorts();
  registerBuilder(std::move(manifest),
                  [args = std::make_tuple(extra...)](const std::string& name,
                                                     const NodeConfig& config) {
                    return std::apply(
                        [&](const auto&... unpacked) -> std::unique_ptr<TreeNode> {
                          return std::make_unique<T>(name, config, unpacked...);
                        },
                        args);
                  });
}

}  // namespace sp::bt
