#include "bt/errors.h"

namespace sp::bt {

std::string LoadError::format(const std::string& file, int line, const std::string& path,
                              const std::string& reason) {
  std::string out;
  out.reserve(file.size() + path.size() + reason.size() + 24);
  out.append(file.empty() ? "<text>" : file);
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(": ");
  if (!path.empty()) out.append(path).append(": ");
  out.append(reason);
  return out;
}

}  // namespace sp::bt
