#include "server/robot_profile.h"

#include <fstream>
#include <sstream>

namespace rcl::lsp {

std::shared_ptr<const CommandTable> loadRobotProfile(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read robot profile '" + path + "'";
    return nullptr;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return std::make_shared<const CommandTable>(CommandTable::fromYaml(text.str(), path));
  } catch (const std::exception& e) {
    error = e.what();
    return nullptr;
  }
}

} // namespace rcl::lsp
