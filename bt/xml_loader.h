// XmlLoader: parse and validate a `<root BTCPP_format="4">` document, then register its trees.
//
// Contract (all-or-nothing per document, errors are LoadError "FILE:LINE: TREE/PATH: reason"):
//   parse     malformed XML (tinyxml2's message and line), root element, BTCPP_format="4",
//             <BehaviorTree ID> with exactly one child, duplicate tree IDs, <include path>.
//   validate  every node element: compact (<Sequence>) or explicit (<Action ID="X">) form,
//             known ID with matching node type, declared ports only, literals convertible to the
//             port type, outputs remapped to "{key}", child counts (decorator 1, control >= 1 or
//             the node's own range, leaves 0), the scripting attributes (_skipIf, _successIf,
//             _failureIf, _while, _onSuccess, _onFailure, _onHalted, _post) refused.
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
  static void load(BehaviorTreeFactory& factory, std::string_view xml_text,
                   const std::string& file);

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

}  // namespace sp::bt
