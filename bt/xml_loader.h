// XmlLoader: parse and validate a `<root BTCPP_format="4">` document, then register its trees.
//
// Contract (all-or-nothing per document, errors are LoadError "FILE:LINE: TREE/PATH: reason"):
//   parse     malformed XML (tinyxml2's message and line), root element, BTCPP_format="4",
//             <BehaviorTree ID> with exactly one child (the ID may be omitted when the document
//             holds one tree), duplicate tree IDs, <include path> (followed by the factory).
//   validate  every node element: compact (<Sequence>) or explicit (<Action ID="X">) form,
//             known ID with matching node type, declared ports only, literals convertible to the
//             port type, outputs remapped to "{key}", child counts (decorator 1, control >= 1 or
//             the node's own range, leaves 0), the scripting attributes (_skipIf, _successIf,
//             _failureIf, _while, _onSuccess, _onFailure, _onHalted, _post) parsed as scripts
//             (a script error names the attribute and its line), other "_x" attributes refused.
//   model     <TreeNodesModel> entries are parsed and checked against registered nodes.
// SubTree IDs are resolved later, by TreeBuilder, because a tree may use one from another file.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "bt/factory.h"

namespace sp::bt {

class XmlLoader {
 public:
  /// `top_level`: false for a file read through <include> (it does not set the main tree).
  static void load(BehaviorTreeFactory& factory, std::string_view xml_text,
                   const std::string& file, bool top_level = true);

  /// Parses the node declarations of a <TreeNodesModel> element (no registry check).
  /// `lines`, when given, receives each declaration's XML line.
  static std::map<std::string, TreeNodeManifest> parseModel(
      const tinyxml2::XMLElement& model, const std::string& file,
      std::map<std::string, int>* lines = nullptr);
};

/// The XML tag of an explicit node element ("Action", ...) as a NodeType; Undefined otherwise.
NodeType explicitTagType(std::string_view tag);

/// True for the BT.CPP attributes that carry scripts (_skipIf, _post, ...).
bool isScriptingAttribute(std::string_view attribute);

/// Parses the pre/post-condition attributes of `element` into `config` (already validated).
void parseConditionAttributes(const tinyxml2::XMLElement& element, NodeConfig& config);

}  // namespace sp::bt
