#include "bt/tree_nodes_model.h"

#include <tinyxml2.h>

#include "bt/tree_xml_writer.h"
#include "bt/xml_loader.h"

namespace sp::bt {

namespace {

void writeNode(tinyxml2::XMLDocument& document, tinyxml2::XMLElement& model,
               const std::string& id, const TreeNodeManifest& manifest) {
  tinyxml2::XMLElement* node = document.NewElement(toStr(manifest.type).data());
  node->SetAttribute("ID", id.c_str());
  for (const auto& [name, port] : manifest.ports) {
    const char* tag = port.direction == PortDirection::INPUT    ? "input_port"
                      : port.direction == PortDirection::OUTPUT ? "output_port"
                                                                : "inout_port";
    tinyxml2::XMLElement* element = document.NewElement(tag);
    element->SetAttribute("name", name.c_str());
    if (!port.type_name.empty()) element->SetAttribute("type", port.type_name.c_str());
    if (port.default_value) element->SetAttribute("default", port.default_value->c_str());
    if (!port.description.empty()) element->SetText(port.description.c_str());
    node->InsertEndChild(element);
  }
  if (!manifest.description.empty()) {
    tinyxml2::XMLElement* description = document.NewElement("description");
    description->SetText(manifest.description.c_str());
    node->InsertEndChild(description);
  }
  model.InsertEndChild(node);
}

}  // namespace

std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory, bool include_builtin,
                                   bool include_subtrees) {
  tinyxml2::XMLDocument document;
  tinyxml2::XMLElement* root = document.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  document.InsertFirstChild(root);
  tinyxml2::XMLElement* model = document.NewElement("TreeNodesModel");
  root->InsertEndChild(model);

  for (const auto& [id, manifest] : factory.manifests()) {
    if (!include_builtin && factory.isBuiltin(id)) continue;
    writeNode(document, *model, id, manifest);
  }
  if (include_subtrees) {
    for (const auto& [id, manifest] : subtreeModels(factory)) writeNode(document, *model, id, manifest);
  }
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

std::map<std::string, TreeNodeManifest> parseTreeNodesModelXML(std::string_view xml_text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml_text.data(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    throw LoadError("", document.ErrorLineNum(), "",
                    std::string("malformed XML: ") + document.ErrorStr());
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string_view(root->Name()) != "root") {
    throw LoadError("", root != nullptr ? root->GetLineNum() : 0, "", "expected <root>");
  }
  std::map<std::string, TreeNodeManifest> declared;
  for (const tinyxml2::XMLElement* model = root->FirstChildElement("TreeNodesModel");
       model != nullptr; model = model->NextSiblingElement("TreeNodesModel")) {
    for (auto& [id, manifest] : XmlLoader::parseModel(*model, "")) {
      declared[id] = std::move(manifest);
    }
  }
  return declared;
}

}  // namespace sp::bt
