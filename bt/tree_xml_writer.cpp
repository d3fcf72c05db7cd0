#include "bt/tree_xml_writer.h"

#include <tinyxml2.h>

#include <set>

#include "bt/tree_nodes_model.h"
#include "bt/xml_loader.h"

namespace sp::bt {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

struct Usage {
  bool read = false;
  bool written = false;
};

// Records, for every "{key}" attribute in the body of a tree, whether a node reads or writes it.
void scanBody(const BehaviorTreeFactory& factory, const XMLElement& element,
              std::map<std::string, Usage>& usage) {
  const std::string tag = element.Name();
  const NodeType tag_type = explicitTagType(tag);
  const char* id_attribute = element.Attribute("ID");
  const std::string id = tag_type != NodeType::Undefined ? (id_attribute ? id_attribute : "") : tag;
  const TreeNodeManifest* manifest = tag_type == NodeType::SubTree ? nullptr : factory.manifest(id);
  for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    const auto pointer = blackboardPointer(a->Value());
    if (!pointer) continue;
    const std::string key = *pointer == "=" ? a->Name() : *pointer;
    if (key.empty() || key[0] == '@') continue;
    Usage& use = usage[key];
    if (manifest == nullptr) {  // a nested SubTree remapping: either way
      use.read = use.written = true;
      continue;
    }
    const auto port = manifest->ports.find(a->Name());
    if (port == manifest->ports.end()) continue;
    if (port->second.direction != PortDirection::OUTPUT) use.read = true;
    if (port->second.direction != PortDirection::INPUT) use.written = true;
  }
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    scanBody(factory, *child, usage);
  }
}

// Every <SubTree ID=X> attribute (the remapped ports), per X.
void scanSubTreeUses(const XMLElement& element, std::map<std::string, std::set<std::string>>& uses) {
  if (std::string_view(element.Name()) == "SubTree" && element.Attribute("ID") != nullptr) {
    std::set<std::string>& ports = uses[element.Attribute("ID")];
    for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "ID" || name == "name" || name.empty() || name[0] == '_') continue;
      ports.insert(name);
    }
  }
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    scanSubTreeUses(*child, uses);
  }
}

}  // namespace

std::map<std::string, TreeNodeManifest> subtreeModels(const BehaviorTreeFactory& factory) {
  std::map<std::string, std::set<std::string>> uses;
  for (const auto& [id, source] : factory.treeSources()) scanSubTreeUses(*source.element, uses);

  std::map<std::string, TreeNodeManifest> models;
  for (const auto& [id, source] : factory.treeSources()) {
    TreeNodeManifest model;
    model.type = NodeType::SubTree;
    model.registration_id = id;
    const auto declared = factory.modelDeclarations().find(id);
    const bool has_declaration =
        declared != factory.modelDeclarations().end() && declared->second.type == NodeType::SubTree;
    if (has_declaration) {
      model.ports = declared->second.ports;
      model.description = declared->second.description;
    }
    std::map<std::string, Usage> usage;
    scanBody(factory, *source.element, usage);
    for (const std::string& port : uses[id]) {
      if (model.ports.count(port) > 0) continue;
      PortInfo info;
      const auto use = usage.find(port);
      if (use != usage.end() && use->second.written) {
        info.direction = use->second.read ? PortDirection::INOUT : PortDirection::OUTPUT;
      }
      model.ports.emplace(port, std::move(info));
    }
    models.emplace(id, std::move(model));
  }
  return models;
}

std::string writeTreeXML(const BehaviorTreeFactory& factory) {
  tinyxml2::XMLDocument document;
  XMLElement* root = document.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  if (!factory.mainTreeToExecute().empty()) {
    root->SetAttribute("main_tree_to_execute", factory.mainTreeToExecute().c_str());
  }
  document.InsertFirstChild(root);
  for (const auto& [id, source] : factory.treeSources()) {
    auto* copy = source.element->DeepClone(&document)->ToElement();
    copy->SetAttribute("ID", id.c_str());  // unnamed trees get their registered name
    root->InsertEndChild(copy);
  }
  // The model: custom nodes and SubTrees, as writeTreeNodesModelXML writes them.
  tinyxml2::XMLDocument model_document;
  const std::string model_text = writeTreeNodesModelXML(factory, false, true);
  model_document.Parse(model_text.c_str(), model_text.size());
  if (const XMLElement* model = model_document.RootElement() != nullptr
                                    ? model_document.RootElement()->FirstChildElement("TreeNodesModel")
                                    : nullptr) {
    root->InsertEndChild(model->DeepClone(&document));
  }
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace sp::bt
