// The blocks' declared ranges as `par` will check them (check_parameter)
// and as the factories check their arguments.
#include <gtest/gtest.h>

#include "blocks/registry.hpp"
#include "interpreter/system/parameter_range.hpp"

namespace clyde::test {
namespace {

std::unique_ptr<interp::Block> make(const std::string& type, std::vector<std::string> args,
                                    std::string& error) {
  blocks::register_all();
  return interp::find_block_type(type)->make(args, error);
}

TEST(ParameterRanges, SpringBeam) {
  std::string error;
  const auto b = make("springbeam", {}, error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(interp::check_parameter(*b, b->find("E"), -1), "E must be > 0, not -1");
  EXPECT_EQ(interp::check_parameter(*b, b->find("L"), 0), "L must be > 0, not 0");
  EXPECT_EQ(interp::check_parameter(*b, b->find("eta"), -1e-4), "eta must be >= 0, not -0.0001");
  EXPECT_EQ(interp::check_parameter(*b, b->find("eta"), 0), std::nullopt);
  EXPECT_EQ(interp::check_parameter(*b, b->find("g"), -9.8), std::nullopt);  // gravity either way
  for (const char* n : {"0", "0.5", "4097"}) {
    EXPECT_FALSE(make("springbeam", {n}, error));
    EXPECT_EQ(error, "n must be an integer >= 1 and <= 4096, not " + std::string(n));
  }
  EXPECT_TRUE(make("springbeam", {"3", "a"}, error)) << error;
}

TEST(ParameterRanges, Arm) {
  std::string error;
  const auto b = make("arm", {}, error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(interp::check_parameter(*b, b->find("m2"), -1), "m2 must be >= 0, not -1");
  EXPECT_EQ(interp::check_parameter(*b, b->find("k1"), -3), "k1 must be >= 0, not -3");
  EXPECT_EQ(interp::check_parameter(*b, b->find("r1"), -3), std::nullopt);
  EXPECT_EQ(interp::check_parameter(*b, b->find("me"), -0.5), "me must be >= 0, not -0.5");
  EXPECT_EQ(b->variables()[static_cast<size_t>(b->find("k1"))].unit, "N m/rad");
}

}  // namespace
}  // namespace clyde::test
