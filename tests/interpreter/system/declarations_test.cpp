// The declarative block API: what the declarations make of a block's
// variables and units, the problems they are checked for, and parameter
// ranges checked with one message form.
#include <gtest/gtest.h>

#include <cmath>

#include "interpreter/system/block.hpp"
#include "interpreter/system/parameter_range.hpp"

namespace clyde::test {
namespace {

using interp::BlockVarKind;
using interp::BlockValues;

// Two inputs, one output fed through from `a` only, one from neither, a
// state, and an integer parameter.
class Shape final : public interp::Cloneable<Shape> {
 public:
  explicit Shape(bool mix = false) {
    a_ = declare_input({.name = "a", .unit = "V", .value = 1.5, .doc = "first"});
    b_ = declare_input({.name = "b", .doc = "second, must be connected"});
    s_ = declare_state({.name = "s", .unit = "m", .value = 2, .doc = "a state", .derivative = "ds",
                        .output = false});
    y_ = declare_output({.name = "y", .doc = "from a", .depends_on = interp::on_inputs({a_})});
    z_ = declare_output({.name = "z", .doc = "from s", .depends_on = interp::no_inputs()});
    n_ = declare_parameter({.name = "n", .value = 2, .min = 1, .max = 10, .integer = true, .doc = "parts"});
    g_ = declare_parameter({.name = "g", .value = 0.5, .above = 0, .below = 1, .doc = "gain"});
    if (mix) {
      declare_unit({y_, derivative_of(s_)});
      declare_unit({z_});
    } else {
      declare_unit({y_});
      declare_unit({z_});
      declare_unit({derivative_of(s_)});
    }
  }
  std::string on_start(BlockValues&) override {
    ++starts;
    return "";
  }
  void evaluate(int, BlockValues&) override {}
  int a_, b_, s_, y_, z_, n_, g_;
  int starts = 0;
};

TEST(Declarations, VariablesCarryWhatWasDeclared) {
  Shape s;
  const auto& v = s.variables();
  EXPECT_EQ(v[s.a_].kind, BlockVarKind::Input);
  EXPECT_TRUE(v[s.a_].has_value);
  EXPECT_EQ(v[s.a_].value, 1.5);
  EXPECT_EQ(v[s.a_].unit, "V");
  EXPECT_FALSE(v[s.b_].has_value);  // must be connected
  EXPECT_EQ(v[s.s_].kind, BlockVarKind::State);
  EXPECT_EQ(v[s.s_].value, 2);
  EXPECT_FALSE(v[s.s_].output);
  const int ds = v[s.s_].paired;
  EXPECT_EQ(v[ds].name, "ds");
  EXPECT_EQ(v[ds].kind, BlockVarKind::Derivative);
  EXPECT_EQ(v[ds].unit, "m/s");
  EXPECT_EQ(v[ds].paired, s.s_);
  EXPECT_EQ(v[s.n_].range.min, 1);
  EXPECT_TRUE(v[s.n_].range.integer);
  EXPECT_EQ(s.find("N"), s.n_);  // names are case-insensitive
}

TEST(Declarations, UnitsReadTheInputsTheirOutputsDependOn) {
  Shape s;
  ASSERT_EQ(s.units().size(), 3u);
  EXPECT_EQ(s.units()[0].reads, std::vector<int>({s.a_}));
  EXPECT_EQ(s.units()[0].writes, std::vector<int>({s.y_}));
  EXPECT_TRUE(s.units()[1].reads.empty());  // z: no feedthrough
  // A derivative may need any input.
  EXPECT_EQ(s.units()[2].reads, std::vector<int>({s.a_, s.b_}));
  EXPECT_EQ(s.variables()[s.y_].depends_on, std::vector<int>({s.a_}));
  EXPECT_TRUE(interp::declaration_problems(s).empty());
}

class Forgetful final : public interp::Cloneable<Forgetful> {
 public:
  Forgetful() {
    declare_input({.name = "u"});
    // No depends_on: the output depends on every input, declared before or after.
    y_ = declare_output({.name = "y"});
    declare_input({.name = "w"});
    declare_output({.name = "lost"});  // no unit writes it
    declare_parameter({.name = "p", .value = -1, .min = 0});
    declare_unit({y_});
    declare_unit({y_});
  }
  std::string on_start(BlockValues&) override { return ""; }
  void evaluate(int, BlockValues&) override {}
  int y_;
};

TEST(Declarations, AnOutputDependsOnEveryInputUnlessTold) {
  Forgetful f;
  EXPECT_EQ(f.units()[0].reads, std::vector<int>({0, 2}));
}

TEST(Declarations, ProblemsAreFound) {
  Forgetful f;
  const std::vector<std::string> p = interp::declaration_problems(f);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "'y' is written by 2 units");
  EXPECT_EQ(p[1], "'lost' is written by no unit");
  EXPECT_EQ(p[2], "the default of p is out of range: p must be >= 0, not -1");
  // y depends on a only, but shares its unit with a derivative that reads a and b.
  const std::vector<std::string> mixed = interp::declaration_problems(Shape(true));
  ASSERT_EQ(mixed.size(), 1u);
  EXPECT_NE(mixed[0].find("output 'y' shares a unit with derivatives"), std::string::npos) << mixed[0];
}

TEST(ParameterRange, OneMessageForm) {
  Shape s;
  EXPECT_EQ(interp::check_parameter(s, s.n_, 0.5), "n must be an integer >= 1 and <= 10, not 0.5");
  EXPECT_EQ(interp::check_parameter(s, s.n_, 11), "n must be an integer >= 1 and <= 10, not 11");
  EXPECT_EQ(interp::check_parameter(s, s.n_, 1), std::nullopt);
  EXPECT_EQ(interp::check_parameter(s, s.n_, 10), std::nullopt);
  EXPECT_EQ(interp::check_parameter(s, s.g_, 0), "g must be > 0 and < 1, not 0");
  EXPECT_EQ(interp::check_parameter(s, s.g_, 1), "g must be > 0 and < 1, not 1");
  EXPECT_EQ(interp::check_parameter(s, s.g_, 0.25), std::nullopt);
  EXPECT_EQ(interp::check_parameter(s, s.g_, std::nan("")), "g must be > 0 and < 1, not nan");
  // Only parameters have ranges.
  EXPECT_EQ(interp::check_parameter(s, s.a_, -1e9), std::nullopt);
  EXPECT_EQ(interp::check_parameter(s, 99, 0), std::nullopt);
}

TEST(ParameterRange, RangesInWords) {
  EXPECT_EQ(interp::range_text({}), "");
  EXPECT_EQ(interp::range_text({.min = 0}), ">= 0");
  EXPECT_EQ(interp::range_text({.integer = true}), "an integer");
  EXPECT_EQ(interp::range_text({.above = 0, .max = 2.5}), "> 0 and <= 2.5");
  EXPECT_EQ(interp::check_range("E", {.above = 0}, -2e11), "E must be > 0, not -2e+11");
}

TEST(ParameterRange, StartChecksEveryParameterBeforeTheBlockStarts) {
  Shape s;
  std::vector<double> slots(s.variables().size());
  std::vector<uint32_t> slot_of(slots.size());
  for (size_t i = 0; i < slots.size(); ++i) slot_of[i] = static_cast<uint32_t>(i);
  for (size_t i = 0; i < slots.size(); ++i) slots[i] = s.variables()[i].value;
  BlockValues values(slots.data(), slot_of.data());
  EXPECT_EQ(s.start(values), "");
  EXPECT_EQ(s.starts, 1);
  values.set(s.g_, 2);
  EXPECT_EQ(s.start(values), "g must be > 0 and < 1, not 2");
  EXPECT_EQ(s.starts, 1);
}

}  // namespace
}  // namespace clyde::test
