// TreeNode: the base of every node (BT.CPP v4's TreeNode), with typed port access.
//
// Status contract:
//   - executeTick() calls tick() once and records its result; a tick never returns IDLE
//     (LogicError).
//   - Pre-conditions (BT.CPP v4, scripts from the XML attributes), checked before tick() in the
//     order _failureIf, _successIf, _skipIf, _while: while the node is IDLE a true _failureIf /
//     _successIf / _skipIf returns FAILURE / SUCCESS / SKIPPED without ticking, a false _while
//     returns SKIPPED; while RUNNING only _while is checked, and a false one halts the node and
//     returns SKIPPED. A node skipped by a pre-condition stays IDLE.
//   - Post-conditions run when the node completes: _onSuccess (SUCCESS), _onFailure (FAILURE),
//     then _post (any completed status); _onHalted runs when a RUNNING node is halted.
//   - haltNode() calls halt() only when the node is RUNNING, then sets the node to IDLE; a node in
//     any other state is just reset to IDLE. Parents use it both to interrupt and to reset.
//   - getInput<T>(port) resolves the port's XML attribute or declared default: a literal is
//     converted with convertFromString<T>, "{key}" reads the blackboard. Errors are returned.
//   - setOutput(port, value) writes the blackboard entry the port is remapped to.
// Time comes from the injected clock (clock()), never from the wall clock.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "bt/blackboard.h"
#include "bt/expected.h"
#include "bt/node_status.h"
#include "bt/ports.h"
#include "bt/script.h"
#include "common/clock.h"

namespace sp::bt {

/// Per-tree state shared by its nodes (owned by Tree, stable address).
struct TreeContext {
  const sp::Clock* clock = nullptr;
  std::uint64_t tick_seq = 0;        ///< incremented at each node's executeTick()
  std::uint64_t tree_tick_start = 0; ///< tick_seq when the current Tree::tickOnce() began
  const ScriptingEnums* enums = nullptr;  ///< the factory's scripting enums
};

/// BT.CPP v4's pre-conditions, in the order they are checked (attribute names in XML).
enum class PreCond { FAILURE_IF, SUCCESS_IF, SKIP_IF, WHILE_TRUE, COUNT_ };
/// BT.CPP v4's post-conditions.
enum class PostCond { ON_HALTED, ON_FAILURE, ON_SUCCESS, ALWAYS, COUNT_ };
inline constexpr std::array<std::string_view, 4> kPreCondAttributes = {"_failureIf", "_successIf",
                                                                      "_skipIf", "_while"};
inline constexpr std::array<std::string_view, 4> kPostCondAttributes = {"_onHalted", "_onFailure",
                                                                       "_onSuccess", "_post"};

struct NodeConfig {
  Blackboard::Ptr blackboard;
  PortsRemapping input_ports;   ///< INPUT and INOUT ports given in XML: port -> attribute text
  PortsRemapping output_ports;  ///< OUTPUT and INOUT ports given in XML
  PortsList ports;              ///< the node type's declared ports (defaults, types)
  std::string registration_id;  ///< "Sequence", "MoveBase", ...
  std::string path;             ///< "MainTree/root/approach" (for errors and introspection)
  int xml_line = 0;
  TreeContext* context = nullptr;
  /// Scripts of the _failureIf/_successIf/_skipIf/_while and _onHalted/_onFailure/_onSuccess/
  /// _post attributes (parsed at load time), indexed by PreCond / PostCond.
  std::array<std::optional<Script>, 4> pre_conditions;
  std::array<std::optional<Script>, 4> post_conditions;
};

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode() = default;
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  NodeStatus executeTick();
  void haltNode();

  [[nodiscard]] virtual NodeType type() const = 0;
  [[nodiscard]] NodeStatus status() const { return status_; }
  /// Result of the most recent tick (kept after the parent resets the node to IDLE).
  [[nodiscard]] NodeStatus lastTickStatus() const { return last_tick_status_; }
  /// TreeContext::tick_seq value of the most recent tick (0: never ticked).
  [[nodiscard]] std::uint64_t lastTickSeq() const { return last_tick_seq_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& registrationName() const { return config_.registration_id; }
  [[nodiscard]] const std::string& fullPath() const { return config_.path; }
  [[nodiscard]] const NodeConfig& config() const { return config_; }
  [[nodiscard]] const sp::Clock& clock() const;
  /// The scripting enums registered with the factory (nullptr outside a factory-built tree).
  [[nodiscard]] const ScriptingEnums* scriptingEnums() const {
    return config_.context != nullptr ? config_.context->enums : nullptr;
  }

  [[nodiscard]] virtual std::size_t childrenCount() const { return 0; }
  [[nodiscard]] virtual const TreeNode* childAt(std::size_t /*index*/) const { return nullptr; }

  template <typename T>
  [[nodiscard]] Expected<T> getInput(const std::string& port) const;

  template <typename T>
  Result setOutput(const std::string& port, const T& value);

  /// getInput<T> for ports a node cannot run without: throws RuntimeError with the reason.
  template <typename T>
  [[nodiscard]] T requireInput(const std::string& port) const {
    Expected<T> value = getInput<T>(port);
    if (!value) throw RuntimeError(value.error());
    return std::move(value).value();
  }

  /// The port's attribute text (or declared default), before any conversion.
  [[nodiscard]] Expected<std::string> getRawPortValue(const std::string& port) const;

 protected:
  virtual NodeStatus tick() = 0;
  /// Interrupt a RUNNING node (release resources, halt children). Only called when RUNNING.
  virtual void halt() = 0;

  /// SyncActionNode and ConditionNode answer false: a RUNNING result from them is a LogicError.
  [[nodiscard]] virtual bool mayReturnRunning() const { return true; }
  void setStatus(NodeStatus status) { status_ = status; }
  void resetStatus() { status_ = NodeStatus::IDLE; }

  [[nodiscard]] const Blackboard::Ptr& blackboard() const { return config_.blackboard; }
  /// Blackboard key named by a "{...}" pointer found on `port` ("=" resolved to the port name).
  [[nodiscard]] static std::string resolveKey(const std::string& pointer, const std::string& port);

 private:
  std::optional<NodeStatus> checkPreConditions();
  void checkPostConditions(NodeStatus status);
  void runCondition(const std::optional<Script>& script, std::string_view attribute);
  bool evaluateCondition(const Script& script, std::string_view attribute);

  std::string name_;
  NodeConfig config_;
  NodeStatus status_ = NodeStatus::IDLE;
  NodeStatus last_tick_status_ = NodeStatus::IDLE;
  std::uint64_t last_tick_seq_ = 0;
};

template <typename T>
Expected<T> TreeNode::getInput(const std::string& port) const {
  Expected<std::string> raw = getRawPortValue(port);
  if (!raw) return unexpected(raw.error());
  if (const auto pointer = blackboardPointer(*raw)) {
    Expected<T> value = config_.blackboard->get<T>(resolveKey(*pointer, port));
    if (!value) return unexpected(fullPath() + ": input port '" + port + "': " + value.error());
    return value;
  }
  try {
    return convertFromString<T>(*raw);
  } catch (const std::exception& e) {
    return unexpected(fullPath() + ": input port '" + port + "': " + e.what());
  }
}

template <typename T>
Result TreeNode::setOutput(const std::string& port, const T& value) {
  std::string text;
  if (const auto it = config_.output_ports.find(port); it != config_.output_ports.end()) {
    text = it->second;
  } else if (const auto declared = config_.ports.find(port);
             declared != config_.ports.end() && declared->second.default_value &&
             declared->second.direction != PortDirection::INPUT) {
    text = *declared->second.default_value;
  } else {
    return unexpected(fullPath() + ": output port '" + port + "' is not remapped");
  }
  const auto pointer = blackboardPointer(text);
  if (!pointer) {
    return unexpected(fullPath() + ": output port '" + port + "' is not a {key}: \"" + text + "\"");
  }
  Result written = config_.blackboard->set(resolveKey(*pointer, port), value);
  if (!written) return unexpected(fullPath() + ": output port '" + port + "': " + written.error());
  return {};
}

}  // namespace sp::bt
