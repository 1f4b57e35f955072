// The module graph of DESIGN.md, enforced on the #include lines of src/flapsim/: a module may
// include only itself and the modules listed for it here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"io", {"core"}},
    {"scenario", {"core", "io"}},
    {"multibody", {"core"}},
    {"vpm", {"core"}},
    {"polar", {"core"}},
    {"geometry", {"core"}},
    {"liftingline", {"polar", "geometry", "core"}},
    {"bird", {"multibody", "geometry", "core"}},
    {"control", {"core"}},
    {"wake", {"vpm", "core"}},
    {"coupling",
     {"bird", "liftingline", "vpm", "multibody", "control", "wake", "polar", "geometry", "io",
      "core"}},
    // Validation drivers, reference solutions and studies: may use every physics module.
    {"validation",
     {"coupling", "bird", "liftingline", "vpm", "multibody", "control", "wake", "polar", "geometry",
      "io", "core"}},
    // Scenario kinds glue everything together for `flapsim run` / `validate`.
    {"cases",
     {"scenario", "io", "validation", "coupling", "bird", "liftingline", "vpm", "multibody",
      "control", "wake", "polar", "geometry", "core"}},
    {"app", {"scenario", "io", "core"}},
};

}  // namespace

TEST(ModuleGraph, IncludesFollowDesign) {
  const fs::path src = fs::path(FLAPSIM_SOURCE_DIR) / "src" / "flapsim";
  ASSERT_TRUE(fs::exists(src));
  const std::regex inc(R"re(^\s*#\s*include\s*"flapsim/(\w+)/)re");
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string module = fs::relative(entry.path(), src).begin()->string();
    auto it = kAllowed.find(module);
    ASSERT_NE(it, kAllowed.end()) << "module '" << module << "' is not in DESIGN's graph ("
                                  << entry.path() << ")";
    std::ifstream f(entry.path());
    std::string line;
    int n = 0;
    while (std::getline(f, line)) {
      ++n;
      std::smatch m;
      if (!std::regex_search(line, m, inc)) continue;
      const std::string dep = m[1];
      EXPECT_TRUE(dep == module || it->second.count(dep))
          << entry.path().string() << ":" << n << ": module '" << module << "' may not include '"
          << dep << "' (DESIGN.md module graph)";
    }
    ++files;
  }
  EXPECT_GT(files, 10);
}
