#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"

using ::testing::HasSubstr;

TEST(Error, InputErrorNamesWhere) {
  flapsim::InputError e("f.toml:3", "unknown key 'a.b'");
  EXPECT_STREQ(e.what(), "f.toml:3: unknown key 'a.b'");
  EXPECT_EQ(e.where(), "f.toml:3");
}

TEST(Error, RunErrorNamesStepAndQuantity) {
  flapsim::RunError e(42, "vorticity", "NaN");
  EXPECT_STREQ(e.what(), "step 42: vorticity: NaN");
  EXPECT_EQ(e.step(), 42);
}

TEST(Error, CheckIsOnInEveryBuild) {
  EXPECT_THAT([] { FLAPSIM_CHECK(1 + 1 == 3, "arithmetic"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("arithmetic")));
}
