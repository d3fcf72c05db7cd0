#include "bt/blackboard.h"

namespace sp::bt {

Blackboard& Blackboard::root() {
  Blackboard* board = this;
  while (board->parent_) board = board->parent_.get();
  return *board;
}

void Blackboard::addSubtreeRemapping(const std::string& internal, const std::string& external) {
  internal_to_external_[internal] = external;
}

bool Blackboard::forwardsToParent(const std::string& key) const {
  if (!parent_) return false;
  return internal_to_external_.count(key) > 0 || (auto_remap_ && !key.empty() && key[0] != '_');
}

std::shared_ptr<Blackboard::Entry> Blackboard::getEntry(const std::string& key) const {
  if (!key.empty() && key[0] == '@') {
    const Blackboard* board = this;
    while (board->parent_) board = board->parent_.get();
    return board->getEntry(key.substr(1));
  }
  if (const auto it = entries_.find(key); it != entries_.end()) return it->second;
  if (!forwardsToParent(key)) return nullptr;
  const auto remap = internal_to_external_.find(key);
  return parent_->getEntry(remap != internal_to_external_.end() ? remap->second : key);
}

std::shared_ptr<Blackboard::Entry> Blackboard::createEntry(const std::string& key) {
  if (!key.empty() && key[0] == '@') return root().createEntry(key.substr(1));
  if (const auto it = entries_.find(key); it != entries_.end()) return it->second;
  if (forwardsToParent(key)) {
    const auto remap = internal_to_external_.find(key);
    return parent_->createEntry(remap != internal_to_external_.end() ? remap->second : key);
  }
  auto entry = std::make_shared<Entry>();
  entries_[key] = entry;
  return entry;
}

bool Blackboard::unset(const std::string& key) {
  if (!key.empty() && key[0] == '@') return root().unset(key.substr(1));
  if (entries_.erase(key) > 0) return true;
  if (!forwardsToParent(key)) return false;
  const auto remap = internal_to_external_.find(key);
  return parent_->unset(remap != internal_to_external_.end() ? remap->second : key);
}

Result Blackboard::copyEntry(const std::string& source, const std::string& destination) {
  const std::shared_ptr<Entry> from = getEntry(source);
  if (!from || !from->value.has_value()) {
    return unexpected("blackboard entry '" + source + "' not found");
  }
  const std::shared_ptr<Entry> to = createEntry(destination);
  if (to == from) return {};
  const bool typed = to->type != typeid(void) && to->type != typeid(std::string);
  if (typed && to->type != from->type) {
    return unexpected("blackboard entry '" + destination + "' holds " + to->type_name +
                      ", cannot copy " + from->type_name + " from '" + source + "'");
  }
  const std::uint64_t sequence = to->sequence_id;
  *to = *from;
  to->sequence_id = sequence + 1;
  return {};
}

std::vector<std::string> Blackboard::localKeys() const {
  std::vector<std::string> keys;
  keys.reserve(entries_.size());
  for (const auto& [key, entry] : entries_) keys.push_back(key);
  return keys;
}

std::optional<std::string> Blackboard::getAsText(const std::string& key) const {
  const std::shared_ptr<Entry> entry = getEntry(key);
  if (!entry || !entry->value.has_value() || !entry->to_text) return std::nullopt;
  return entry->to_text(entry->value);
}

}  // namespace sp::bt
