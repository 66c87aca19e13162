// Each variable's one role (check/variable_role.hpp) as the checker gives
// it, with OUTPUT the only fact beside it: DER, NEW and TSAMP names are
// computed variables of their own kinds, and OUTPUT may name a state, a
// derivative or an auxiliary, declared before or after.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "interpreter/check/checked_system.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {
namespace {

class Roles : public ::testing::Test {
 protected:
  const CheckedSystem& check(std::string text) {
    auto src = std::make_shared<const Source>("roles.t", std::move(text));
    file_ = std::make_shared<ast::SystemFile>(parse_system_file(src, diags_));
    systems_ = check_systems(file_, diags_);
    EXPECT_FALSE(diags_.has_errors());
    EXPECT_EQ(systems_.size(), 1u);
    return *systems_.at(0);
  }
  static const Variable& var(const CheckedSystem& cs, std::string_view key) {
    const int i = cs.find(key);
    EXPECT_GE(i, 0) << key;
    return cs.vars.at(static_cast<size_t>(i));
  }

  Diagnostics diags_;
  std::shared_ptr<ast::SystemFile> file_;
  std::vector<CheckedSystemPtr> systems_;
};

TEST_F(Roles, AContinuousSystemsVariables) {
  const CheckedSystem& cs = check(R"(CONTINUOUS SYSTEM proc
OUTPUT x y dx
INPUT u
STATE x
DER dx
TIME t
dx = (k*u - x)/tau
y = 2*x
w = y + 1
k: 1
tau: 2
u: 0
END
)");
  struct Expected {
    const char* key;
    VarKind kind;
    bool output;
  };
  for (const Expected& e : {Expected{"x", VarKind::State, true}, {"y", VarKind::Auxiliary, true},
                            {"dx", VarKind::Derivative, true}, {"u", VarKind::Input, false},
                            {"t", VarKind::Time, false}, {"w", VarKind::Auxiliary, false},
                            {"k", VarKind::Parameter, false}, {"tau", VarKind::Parameter, false}}) {
    const Variable& v = var(cs, e.key);
    EXPECT_EQ(v.kind, e.kind) << e.key;
    EXPECT_EQ(v.output, e.output) << e.key;
  }
  EXPECT_TRUE(var(cs, "x").is_state());
  EXPECT_EQ(var(cs, "x").paired, cs.find("dx"));
  EXPECT_EQ(var(cs, "dx").paired, cs.find("x"));
  EXPECT_TRUE(var(cs, "dx").computed());
  EXPECT_FALSE(var(cs, "u").computed());
  EXPECT_FALSE(var(cs, "k").is_state());
}

TEST_F(Roles, ADiscreteSystemsVariables) {
  const CheckedSystem& cs = check(R"(DISCRETE SYSTEM reg
STATE z
NEW nz
TSAMP ts
TIME t
OUTPUT z
nz = z + 1
ts = t + h
h: 0.1
END
)");
  EXPECT_EQ(var(cs, "z").kind, VarKind::DiscreteState);
  EXPECT_TRUE(var(cs, "z").output);
  EXPECT_TRUE(var(cs, "z").is_state());
  EXPECT_EQ(var(cs, "nz").kind, VarKind::NextValue);
  EXPECT_EQ(var(cs, "ts").kind, VarKind::SampleTime);
  EXPECT_EQ(cs.tsamp_var, cs.find("ts"));
  for (const char* k : {"nz", "ts"}) EXPECT_TRUE(var(cs, k).computed()) << k;
}

TEST(RoleNames, ComputedRolesShareOneNameInMessages) {
  EXPECT_EQ(kind_name(VarKind::Input), "input");
  EXPECT_EQ(kind_name(VarKind::DiscreteState), "discrete state");
  for (VarKind k : {VarKind::Derivative, VarKind::NextValue, VarKind::SampleTime, VarKind::Auxiliary})
    EXPECT_EQ(kind_name(k), "computed variable");
}

}  // namespace
}  // namespace clyde::interp
