#include "bt/xml_loader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>

namespace sp::bt {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;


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
          checkSpecialAttribute(*a, fail);
        }
      }
      if (childElementCount(element) != 0) fail(line, "<SubTree> must not have children");
      return;
    }

    const TreeNodeManifest* manifest = factory_.manifest(id);
    if (manifest == nullptr) {
      if (id == "SetBlackboardIf" || id == "PopFromQueue" || id == "ConsumeQueue" ||
          id == "ManualSelector") {
        fail(line, "'" + id + "' is not supported by this core (BT.CPP nodes outside its v4 "
                   "built-ins, or needing threads or a terminal)");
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
        checkSpecialAttribute(*a, fail);
        continue;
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
  static void checkSpecialAttribute(const XMLAttribute& a, const Fail& fail) {
    const std::string attribute = a.Name();
    if (!isScriptingAttribute(attribute)) {
      fail(a.GetLineNum(), "unknown special attribute '" + attribute +
                               "' (known: _autoremap on <SubTree>, _failureIf, _successIf, "
                               "_skipIf, _while, _onSuccess, _onFailure, _onHalted, _post)");
    }
    const Expected<Script> script = Script::parse(a.Value());
    if (!script) fail(a.GetLineNum(), attribute + ": script error at " + script.error());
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
  return std::find(kPreCondAttributes.begin(), kPreCondAttributes.end(), attribute) !=
             kPreCondAttributes.end() ||
         std::find(kPostCondAttributes.begin(), kPostCondAttributes.end(), attribute) !=
             kPostCondAttributes.end();
}

void parseConditionAttributes(const XMLElement& element, NodeConfig& config) {
  for (std::size_t i = 0; i < kPreCondAttributes.size(); ++i) {
    if (const char* text = element.Attribute(kPreCondAttributes[i].data())) {
      Expected<Script> script = Script::parse(text);
      if (script) config.pre_conditions[i] = std::move(script).value();
    }
  }
  for (std::size_t i = 0; i < kPostCondAttributes.size(); ++i) {
    if (const char* text = element.Attribute(kPostCondAttributes[i].data())) {
      Expected<Script> script = Script::parse(text);
      if (script) config.post_conditions[i] = std::move(script).value();
    }
  }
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
                     const std::string& file, bool top_level) {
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
    // BT.CPP v4 reads such a file as format 4 with a warning; so do we.
    factory.warnings_.push_back(LoadError(file, root->GetLineNum(), "",
                                          "<root> has no BTCPP_format attribute: read as "
                                          "BTCPP_format=\"4\"").what());
  } else if (std::string_view(format) != "4") {
    throw LoadError(file, root->GetLineNum(), "",
                    "BTCPP_format=\"" + std::string(format) + "\" is not supported (only 4)");
  }

  int tree_elements = 0;
  for (const XMLElement* child = root->FirstChildElement("BehaviorTree"); child != nullptr;
       child = child->NextSiblingElement("BehaviorTree")) {
    ++tree_elements;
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
      if (child->Attribute("ros_pkg") != nullptr) {
        throw LoadError(file, line, "", "<include ros_pkg=...> is not supported (no ROS here): "
                                        "give a path relative to this file");
      }
      std::filesystem::path resolved(include);
      if (resolved.is_relative() && !file.empty()) {
        resolved = std::filesystem::path(file).parent_path() / resolved;
      }
      factory.loadFile(resolved.string(), file, line);
    } else if (tag == "TreeNodesModel") {
      for (auto& [id, manifest] : parseModel(*child, file, &model_lines)) model[id] = std::move(manifest);
    } else if (tag == "BehaviorTree") {
      std::string id = text(child->Attribute("ID"));
      if (id.empty()) {
        if (tree_elements > 1) {
          throw LoadError(file, line, "", "<BehaviorTree> needs an ID attribute (the file holds " +
                                              std::to_string(tree_elements) + " trees)");
        }
        id = "BehaviorTree_" + std::to_string(factory.unnamed_trees_++);
      }
      if (factory.manifest(id) != nullptr) {
        throw LoadError(file, line, id, "BehaviorTree ID '" + id +
                                            "' is the name of a registered node");
      }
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
  if (const char* main = root->Attribute("main_tree_to_execute"); main != nullptr && top_level) {
    factory.main_tree_to_execute_ = main;
  }
}

}  // namespace sp::bt
