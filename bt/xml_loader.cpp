#include "bt/xml_loader.h"

#include <tinyxml2.h>

#include <array>
#include <filesystem>
#include <set>

namespace sp::bt {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

constexpr std::array<std::string_view, 8> kScriptingAttributes = {
    "_skipIf", "_successIf", "_failureIf", "_while", "_onSuccess", "_onFailure", "_onHalted",
    "_post"};
constexpr std::array<std::string_view, 4> kScriptingNodes = {"Script", "ScriptCondition",
                                                             "Precondition", "SetBlackboardIf"};

std::string text(const char* c_string) { return c_string != nullptr ? c_string : ""; }

int childElementCount(const XMLElement& element) {
  int count = 0;
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    ++count;
  }
  return count;
}

std::string listPorts(const PortsList& ports) {
  if (ports.empty()) return "it declares no ports";
  std::string out = "declared ports:";
  for (const auto& [name, info] : ports) out += " " + name;
  return out;
}

class Validator {
 public:
  Validator(const BehaviorTreeFactory& factory, std::set<std::string> tree_ids, std::string file)
      : factory_(factory), tree_ids_(std::move(tree_ids)), file_(std::move(file)) {}

  void validate(const XMLElement& element, const std::string& parent_path) const {
    const std::string tag = element.Name();
    const NodeType tag_type = explicitTagType(tag);
    const bool is_explicit = tag_type != NodeType::Undefined;
    const std::string id = is_explicit ? text(element.Attribute("ID")) : tag;
    const std::string name = element.Attribute("name") != nullptr ? element.Attribute("name") : id;
    const std::string path = parent_path + "/" + (name.empty() ? tag : name);
    const int line = element.GetLineNum();
    const auto fail = [&](int at_line, const std::string& reason) {
      throw LoadError(file_, at_line, path, reason);
    };
    if (is_explicit && id.empty()) fail(line, "<" + tag + "> needs an ID attribute");

    if (tag_type == NodeType::SubTree) {
      for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string attribute = a->Name();
        if (attribute == "_autoremap") {
          try {
            static_cast<void>(convertFromString<bool>(a->Value()));
          } catch (const std::exception&) {
            fail(a->GetLineNum(), "_autoremap must be true or false, got \"" +
                                      std::string(a->Value()) + "\"");
          }
        } else if (!attribute.empty() && attribute[0] == '_') {
          checkSpecialAttribute(attribute, a->GetLineNum(), fail);
        }
      }
      if (childElementCount(element) != 0) fail(line, "<SubTree> must not have children");
      return;
    }

    const TreeNodeManifest* manifest = factory_.manifest(id);
    if (manifest == nullptr) {
      for (const std::string_view scripting : kScriptingNodes) {
        if (id == scripting) {
          fail(line, "<" + id + "> is a scripting node; scripting is not supported "
                     "(this core has no scripting language)");
        }
      }
      if (tree_ids_.count(id) > 0) {
        fail(line, "unknown node '" + id + "': to run the tree '" + id + "' write <SubTree ID=\"" +
                       id + "\"/>");
      }
      fail(line, "unknown node '" + id + "' (not registered in the factory)");
    }
    if (is_explicit && tag_type != manifest->type) {
      fail(line, "<" + tag + " ID=\"" + id + "\">: '" + id + "' is registered with type " +
                     std::string(toStr(manifest->type)));
    }

    for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string attribute = a->Name();
      if (attribute == "name" || (is_explicit && attribute == "ID")) continue;
      if (attribute[0] == '_') {
        if (attribute == "_autoremap") fail(a->GetLineNum(), "_autoremap is only valid on <SubTree>");
        checkSpecialAttribute(attribute, a->GetLineNum(), fail);
      }
      const auto port = manifest->ports.find(attribute);
      if (port == manifest->ports.end()) {
        fail(a->GetLineNum(), "unknown port '" + attribute + "' for node '" + id + "' (" +
                                  listPorts(manifest->ports) + ")");
      }
      const std::string value = a->Value();
      if (blackboardPointer(value)) continue;
      if (port->second.direction == PortDirection::OUTPUT) {
        fail(a->GetLineNum(), "output port '" + attribute +
                                  "' must name a blackboard entry like \"{key}\", got \"" + value +
                                  "\"");
      }
      if (port->second.check_literal) {
        const std::string problem = port->second.check_literal(value);
        if (!problem.empty()) fail(a->GetLineNum(), "port '" + attribute + "': " + problem);
      }
    }

    const int children = childElementCount(element);
    const bool too_few = children < manifest->min_children;
    const bool too_many = manifest->max_children >= 0 && children > manifest->max_children;
    if (too_few || too_many) {
      std::string expected = std::to_string(manifest->min_children);
      if (manifest->max_children < 0) {
        expected = "at least " + expected;
      } else if (manifest->max_children != manifest->min_children) {
        expected += " to " + std::to_string(manifest->max_children);
      }
      fail(line, "'" + id + "' (" + std::string(toStr(manifest->type)) + ") needs " + expected +
                     " children, has " + std::to_string(children));
    }
    for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      validate(*child, path);
    }
  }

 private:
  template <typename Fail>
  static void checkSpecialAttribute(const std::string& attribute, int line, const Fail& fail) {
    if (isScriptingAttribute(attribute)) {
      fail(line, "scripting attributes are not supported: '" + attribute +
                     "' (this core has no scripting language)");
    }
    fail(line, "unknown special attribute '" + attribute + "'");
  }

  const BehaviorTreeFactory& factory_;
  std::set<std::string> tree_ids_;
  std::string file_;
};

}  // namespace

NodeType explicitTagType(std::string_view tag) {
  if (tag == "Action") return NodeType::Action;
  if (tag == "Condition") return NodeType::Condition;
  if (tag == "Control") return NodeType::Control;
  if (tag == "Decorator") return NodeType::Decorator;
  if (tag == "SubTree") return NodeType::SubTree;
  return NodeType::Undefined;
}

bool isScriptingAttribute(std::string_view attribute) {
  for (const std::string_view scripting : kScriptingAttributes) {
    if (attribute == scripting) return true;
  }
  return false;
}

std::map<std::string, TreeNodeManifest> XmlLoader::parseModel(const XMLElement& model,
                                                              const std::string& file,
                                                              std::map<std::string, int>* lines) {
  std::map<std::string, TreeNodeManifest> declared;
  for (const XMLElement* node = model.FirstChildElement(); node != nullptr;
       node = node->NextSiblingElement()) {
    const std::string tag = node->Name();
    const std::string path = "TreeNodesModel/" + text(node->Attribute("ID"));
    const auto fail = [&](int line, const std::string& reason) {
      throw LoadError(file, line, path, reason);
    };
    TreeNodeManifest manifest;
    manifest.type = explicitTagType(tag);
    manifest.registration_id = text(node->Attribute("ID"));
    if (manifest.type == NodeType::Undefined) {
      fail(node->GetLineNum(), "unexpected <" + tag + "> in <TreeNodesModel>");
    }
    if (manifest.registration_id.empty()) fail(node->GetLineNum(), "<" + tag + "> needs an ID");
    if (declared.count(manifest.registration_id) > 0) {
      fail(node->GetLineNum(), "'" + manifest.registration_id + "' is declared twice");
    }
    for (const XMLElement* port = node->FirstChildElement(); port != nullptr;
         port = port->NextSiblingElement()) {
      const std::string port_tag = port->Name();
      PortInfo info;
      if (port_tag == "input_port") {
        info.direction = PortDirection::INPUT;
      } else if (port_tag == "output_port") {
        info.direction = PortDirection::OUTPUT;
      } else if (port_tag == "inout_port") {
        info.direction = PortDirection::INOUT;
      } else if (port_tag == "description" || port_tag == "metadata") {
        if (port_tag == "description") manifest.description = text(port->GetText());
        continue;
      } else {
        fail(port->GetLineNum(), "unexpected <" + port_tag + "> in a node model");
      }
      const std::string port_name = text(port->Attribute("name"));
      if (port_name.empty()) fail(port->GetLineNum(), "<" + port_tag + "> needs a name");
      info.type_name = text(port->Attribute("type"));
      if (port->Attribute("default") != nullptr) info.default_value = port->Attribute("default");
      info.description = text(port->GetText());
      if (!manifest.ports.emplace(port_name, std::move(info)).second) {
        fail(port->GetLineNum(), "port '" + port_name + "' declared twice");
      }
    }
    if (lines != nullptr) (*lines)[manifest.registration_id] = node->GetLineNum();
    declared.emplace(manifest.registration_id, std::move(manifest));
  }
  return declared;
}

void XmlLoader::load(BehaviorTreeFactory& factory, std::string_view xml_text,
                     const std::string& file) {
  auto document = std::make_shared<tinyxml2::XMLDocument>();
  if (document->Parse(xml_text.data(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    throw LoadError(file, document->ErrorLineNum(), "",
                    std::string("malformed XML: ") + document->ErrorStr());
  }
  const XMLElement* root = document->RootElement();
  if (root == nullptr) throw LoadError(file, 0, "", "empty XML document");
  if (std::string_view(root->Name()) != "root") {
    throw LoadError(file, root->GetLineNum(), "",
                    "the top element must be <root BTCPP_format=\"4\">, found <" +
                        std::string(root->Name()) + ">");
  }
  const char* format = root->Attribute("BTCPP_format");
  if (format == nullptr) {
    throw LoadError(file, root->GetLineNum(), "", "<root> needs BTCPP_format=\"4\"");
  }
  if (std::string_view(format) != "4") {
    throw LoadError(file, root->GetLineNum(), "",
                    "BTCPP_format=\"" + std::string(format) + "\" is not supported (only 4)");
  }

  std::map<std::string, const XMLElement*> trees;
  std::map<std::string, TreeNodeManifest> model;
  std::map<std::string, int> model_lines;
  for (const XMLElement* child = root->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    const int line = child->GetLineNum();
    if (tag == "include") {
      const std::string include = text(child->Attribute("path"));
      if (include.empty()) throw LoadError(file, line, "", "<include> needs a path attribute");
      std::filesystem::path resolved(include);
      if (resolved.is_relative() && !file.empty()) {
        resolved = std::filesystem::path(file).parent_path() / resolved;
      }
      factory.registerBehaviorTreeFromFile(resolved.string());
    } else if (tag == "TreeNodesModel") {
      for (auto& [id, manifest] : parseModel(*child, file, &model_lines)) model[id] = std::move(manifest);
    } else if (tag == "BehaviorTree") {
      const std::string id = text(child->Attribute("ID"));
      if (id.empty()) throw LoadError(file, line, "", "<BehaviorTree> needs an ID attribute");
      if (trees.count(id) > 0 || factory.trees_.count(id) > 0) {
        throw LoadError(file, line, id, "BehaviorTree ID '" + id + "' is already registered");
      }
      if (childElementCount(*child) != 1) {
        throw LoadError(file, line, id, "<BehaviorTree> must have exactly one child, has " +
                                            std::to_string(childElementCount(*child)));
      }
      trees.emplace(id, child);
    } else {
      throw LoadError(file, line, "", "unexpected <" + tag + "> under <root>");
    }
  }

  for (const auto& [id, declared] : model) {
    const TreeNodeManifest* registered = factory.manifest(id);
    if (registered == nullptr || declared.type == NodeType::SubTree) continue;
    const std::string where = "TreeNodesModel/" + id;
    const int line = model_lines[id];
    if (registered->type != declared.type) {
      throw LoadError(file, line, where, "declared as " + std::string(toStr(declared.type)) +
                                          " but registered as " +
                                          std::string(toStr(registered->type)));
    }
    for (const auto& [port, info] : declared.ports) {
      const auto actual = registered->ports.find(port);
      if (actual == registered->ports.end()) {
        throw LoadError(file, line, where, "declares port '" + port + "', which '" + id +
                                            "' does not provide (" +
                                            listPorts(registered->ports) + ")");
      }
      if (actual->second.direction != info.direction) {
        throw LoadError(file, line, where, "port '" + port + "' declared " +
                                            std::string(toStr(info.direction)) + ", registered " +
                                            std::string(toStr(actual->second.direction)));
      }
    }
  }

  std::set<std::string> tree_ids;
  for (const auto& [id, source] : factory.trees_) tree_ids.insert(id);
  for (const auto& [id, element] : trees) tree_ids.insert(id);
  const Validator validator(factory, std::move(tree_ids), file);
  for (const auto& [id, element] : trees) validator.validate(*element->FirstChildElement(), id);

  for (const auto& [id, element] : trees) factory.trees_[id] = TreeSource{element, file, document};
  for (auto& [id, manifest] : model) factory.model_declarations_[id] = std::move(manifest);
  if (const char* main = root->Attribute("main_tree_to_execute")) {
    factory.main_tree_to_execute_ = main;
  }
}

}  // namespace sp::bt
