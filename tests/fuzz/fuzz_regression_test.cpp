// Every seed of the fuzzing corpora and every kept finding (tests/fuzz/regressions/<reader>/)
// goes through the harness bodies of fuzz/fuzz_entries.hpp: each must be accepted or refused
// with an InputError, and an accepted one must pass the harness's property checks (a failed
// property aborts the test program: ctest reports it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files(const std::vector<std::string>& dirs, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& d : dirs) {
    const fs::path p = fs::path(FLAPSIM_SOURCE_DIR) / d;
    if (!fs::exists(p)) continue;
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext))
        out.push_back(e.path());
  }
  return out;
}

std::string bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

template <class F>
void feed(const std::vector<fs::path>& inputs, F entry) {
  for (const auto& p : inputs) {
    SCOPED_TRACE(p.string());
    const std::string b = bytes(p);
    EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
  }
}

}  // namespace

TEST(FuzzRegression, ScenarioSeedsAndFindings) {
  const auto seeds = files({"scenarios"}, ".toml");
  ASSERT_GE(seeds.size(), 3u);
  feed(seeds, flapsim::fuzz::scenario_input);
  feed(files({"tests/fuzz/regressions/scenario", "fuzz/seeds/scenario"}, ""),
       flapsim::fuzz::scenario_input);
}

TEST(FuzzRegression, PolarSeedsAndFindings) {
  const auto seeds = files({"data/airfoils", "tests/polar/data"}, ".pol");
  ASSERT_GE(seeds.size(), 4u);
  feed(seeds, flapsim::fuzz::polar_input);
  feed(files({"tests/fuzz/regressions/polar"}, ""), flapsim::fuzz::polar_input);
}

TEST(FuzzRegression, CheckpointSeedsAndFindings) {
  const auto seeds = files({"fuzz/seeds/checkpoint"}, "");
  ASSERT_GE(seeds.size(), 1u);
  feed(seeds, flapsim::fuzz::checkpoint_input);
  feed(files({"tests/fuzz/regressions/checkpoint"}, ""), flapsim::fuzz::checkpoint_input);
}
