#include "bt/tree_builder.h"

#include <tinyxml2.h>

#include <algorithm>

#include "bt/subtree_node.h"
#include "bt/xml_loader.h"

namespace sp::bt {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

struct Origin {
  std::string file;
  int line = 0;
  std::string path;
};

class Builder {
 public:
  Builder(const BehaviorTreeFactory& factory, const std::map<std::string, TreeSource>& trees,
          const std::map<std::string, NodeBuilder>& builders, TreeContext* context,
          std::vector<std::unique_ptr<TreeNode>>& nodes, std::vector<Tree::Subtree>& subtrees)
      : factory_(factory),
        trees_(trees),
        builders_(builders),
        context_(context),
        nodes_(nodes),
        subtrees_(subtrees) {}

  TreeNode* buildTree(const std::string& tree_id, const Blackboard::Ptr& blackboard,
                      const std::string& instance_path, const Origin& origin) {
    const auto source = trees_.find(tree_id);
    if (source == trees_.end()) {
      std::string known;
      for (const auto& [id, unused] : trees_) known += (known.empty() ? "" : ", ") + id;
      throw LoadError(origin.file, origin.line, origin.path,
                      "unknown BehaviorTree ID '" + tree_id + "' (registered: " +
                          (known.empty() ? std::string("none") : known) + ")");
    }
    if (std::find(stack_.begin(), stack_.end(), tree_id) != stack_.end()) {
      std::string chain;
      for (const std::string& id : stack_) chain += id + " -> ";
      throw LoadError(origin.file, origin.line, origin.path,
                      "recursive SubTree: " + chain + tree_id);
    }
    stack_.push_back(tree_id);
    subtrees_.push_back(Tree::Subtree{blackboard, tree_id, instance_path});
    TreeNode* root = buildNode(*source->second.element->FirstChildElement(), blackboard,
                               instance_path, source->second.file);
    stack_.pop_back();
    return root;
  }

 private:
  TreeNode* buildNode(const XMLElement& element, const Blackboard::Ptr& blackboard,
                      const std::string& parent_path, const std::string& file) {
    const std::string tag = element.Name();
    const NodeType tag_type = explicitTagType(tag);
    const std::string id = tag_type != NodeType::Undefined ? element.Attribute("ID") : tag;
    const std::string name = element.Attribute("name") != nullptr ? element.Attribute("name") : id;

    NodeConfig config;
    config.blackboard = blackboard;
    config.path = parent_path + "/" + name;
    config.xml_line = element.GetLineNum();
    config.context = context_;
    parseConditionAttributes(element, config);

    if (tag_type == NodeType::SubTree) return buildSubTree(element, id, name, config, file);

    const auto manifest = factory_.manifests().find(id);
    const auto builder = builders_.find(id);
    if (manifest == factory_.manifests().end() || builder == builders_.end()) {
      throw LoadError(file, config.xml_line, config.path, "unknown node '" + id + "'");
    }
    config.registration_id = id;
    config.ports = manifest->second.ports;
    for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
      const auto port = config.ports.find(a->Name());
      if (port == config.ports.end()) continue;  // name / ID (validated at load)
      if (port->second.direction != PortDirection::OUTPUT) config.input_ports[a->Name()] = a->Value();
      if (port->second.direction != PortDirection::INPUT) config.output_ports[a->Name()] = a->Value();
    }
    const int line = config.xml_line;
    const std::string path = config.path;
    std::unique_ptr<TreeNode> owned;
    try {
      owned = builder->second(name, config);
    } catch (const LoadError&) {
      throw;
    } catch (const std::exception& e) {  // a node's constructor refusing its ports
      throw LoadError(file, line, path, e.what());
    }
    if (!owned) throw LogicError(path + ": the builder of '" + id + "' returned no node");
    TreeNode* node = owned.get();
    nodes_.push_back(std::move(owned));

    for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      TreeNode* built = buildNode(*child, blackboard, path, file);
      if (auto* control = dynamic_cast<ControlNode*>(node)) {
        control->addChild(built);
      } else if (auto* decorator = dynamic_cast<DecoratorNode*>(node)) {
        decorator->setChild(built);
      } else {
        throw LoadError(file, line, path, "'" + id + "' is a leaf and cannot have children");
      }
    }
    return node;
  }

  TreeNode* buildSubTree(const XMLElement& element, const std::string& id,
                         const std::string& name, NodeConfig config, const std::string& file) {
    Blackboard::Ptr child_board = Blackboard::create(config.blackboard);
    for (const XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string attribute = a->Name();
      if (attribute == "ID" || attribute == "name" || isScriptingAttribute(attribute)) continue;
      if (attribute == "_autoremap") {
        child_board->enableAutoRemapping(convertFromString<bool>(a->Value()));
      } else if (const auto pointer = blackboardPointer(a->Value())) {
        child_board->addSubtreeRemapping(attribute, *pointer == "=" ? attribute : *pointer);
      } else {
        static_cast<void>(child_board->set(attribute, std::string(a->Value())));
      }
      config.input_ports[attribute] = a->Value();
    }
    config.registration_id = "SubTree";
    const Origin origin{file, config.xml_line, config.path};
    auto owned = std::make_unique<SubTreeNode>(name, config, id);
    SubTreeNode* node = owned.get();
    nodes_.push_back(std::move(owned));
    node->setChild(buildTree(id, child_board, origin.path, origin));
    return node;
  }

  const BehaviorTreeFactory& factory_;
  const std::map<std::string, TreeSource>& trees_;
  const std::map<std::string, NodeBuilder>& builders_;
  TreeContext* context_;
  std::vector<std::unique_ptr<TreeNode>>& nodes_;
  std::vector<Tree::Subtree>& subtrees_;
  std::vector<std::string> stack_;
};

}  // namespace

Tree TreeBuilder::build(const BehaviorTreeFactory& factory, const std::string& tree_id,
                        Blackboard::Ptr blackboard) {
  Tree tree;
  tree.context_->clock = &factory.clock();
  tree.context_->enums = &factory.scriptingEnums();
  if (!blackboard) blackboard = Blackboard::create();
  Builder builder(factory, factory.trees_, factory.builders_, tree.context_.get(),
                  tree.nodes_, tree.subtrees_);
  tree.root_ = builder.buildTree(tree_id, blackboard, tree_id, Origin{factory.first_file_, 0, ""});
  return tree;
}

}  // namespace sp::bt
