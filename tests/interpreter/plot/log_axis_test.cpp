// A panel of a Bode run draws its frequency on a log axis, and the next
// panel of the same multiplot does not inherit it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "interpreter/plot/gnuplot_script.hpp"

namespace clyde::test {
namespace {

using namespace interp;
using interp::gnuplot_detail::build_script;

TEST(LogAxis, OnlyThePanelThatAsksForItIsLogarithmic) {
  Figure f;
  f.rows = 2;
  Panel bode, time;
  Series s;
  s.label = "dB";
  s.x = {0.1, 1, 10};
  s.y = {-14, -13, -40};
  bode.series.push_back(s);
  bode.log_x = true;
  s.label = "x";
  s.x = {0, 1, 2};
  time.series.push_back(s);
  f.panels = {bode, time};
  const std::string script =
      build_script(f, "set terminal svg size 800,600 noenhanced background rgb 'white'", {"d0", "d1"});
  const size_t log = script.find("set logscale x\n"), unlog = script.find("unset logscale x\n");
  ASSERT_NE(log, std::string::npos) << script;
  ASSERT_NE(unlog, std::string::npos) << script;
  EXPECT_LT(script.find("# panel 1"), log);
  EXPECT_LT(script.find("# panel 2"), unlog);
  EXPECT_LT(log, script.find("# panel 2"));
}

}  // namespace
}  // namespace clyde::test
