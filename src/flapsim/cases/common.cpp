#include "flapsim/cases/common.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace flapsim::cases {

std::string data_path(const std::string& p) {
  if (fs::path(p).is_absolute() || fs::exists(p)) return p;
  if (const char* h = std::getenv("FLAPSIM_HOME"))
    if (fs::exists(fs::path(h) / p)) return (fs::path(h) / p).string();
  const fs::path src = fs::path(__FILE__).parent_path().parent_path().parent_path().parent_path();
  if (fs::exists(src / p)) return (src / p).string();
  return p;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace flapsim::cases
