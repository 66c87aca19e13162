// Model's name and slot lookups (find_variables, resolve_name, display_name,
// variables_in_slot), answered from indices built in assembly: each checked
// against its definition by a scan over every variable, on a model where
// names are shared, an input copies another system's state and two systems
// declare TIME.
#include <algorithm>

#include "interpreter/compile/model.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kShared = R"(CONTINUOUS SYSTEM a
OUTPUT x
STATE x
DER dx
TIME t
dx = -k*x
k: 2
END
CONTINUOUS SYSTEM b
INPUT x
OUTPUT y
STATE y
DER dy
TIME t
dy = x - k*y
k: 1
END
CONTINUOUS SYSTEM c
STATE x
DER dx
dx = -x
END
CONNECTING SYSTEM w
x[b] = x[a]
END
)";

class ModelLookup : public SessionTest {
 protected:
  const interp::Model& load() {
    write("sys.t", kShared);
    EXPECT_TRUE(run("syst sys")) << err();
    return *session().model();
  }
  static int var(const interp::Model& m, const char* name, const char* system) {
    return m.find_variable(name, m.find_system(system));
  }
};

TEST_F(ModelLookup, SharedNamesAreQualifiedAndACopiedInputGivesWay) {
  const interp::Model& m = load();
  // x is a's state, b's input fed from it and c's state: two mean "x".
  EXPECT_EQ(m.resolve_name("x"), (std::vector<int>{var(m, "x", "a"), var(m, "x", "c")}));
  EXPECT_EQ(m.display_name(var(m, "x", "a")), "x[a]");
  EXPECT_EQ(m.display_name(var(m, "x", "b")), "x[b]");
  EXPECT_EQ(m.display_name(var(m, "x", "c")), "x[c]");
  EXPECT_EQ(m.display_name(var(m, "k", "a")), "k[a]");
  // Unique names stay bare; the TIME variables count as one, the first.
  EXPECT_EQ(m.display_name(var(m, "y", "b")), "y");
  EXPECT_EQ(m.resolve_name("t"), (std::vector<int>{var(m, "t", "a")}));
  EXPECT_EQ(m.display_name(var(m, "t", "a")), "t");
  EXPECT_EQ(m.display_name(var(m, "t", "b")), "t[b]");
  EXPECT_TRUE(m.find_variables("nosuch").empty());
  EXPECT_TRUE(m.resolve_name("nosuch").empty());
}

TEST_F(ModelLookup, ASlotListsEveryVariableStoredInIt) {
  const interp::Model& m = load();
  const int xa = var(m, "x", "a"), xb = var(m, "x", "b");
  // The plain connection x[b] = x[a] made the input share the state's slot.
  EXPECT_EQ(m.variables()[xa].slot, m.variables()[xb].slot);
  const auto in_x = m.variables_in_slot(m.variables()[xa].slot);
  EXPECT_EQ(std::vector<int>(in_x.begin(), in_x.end()), (std::vector<int>{xa, xb}));
  const auto in_t = m.variables_in_slot(m.time_slot());
  EXPECT_EQ(std::vector<int>(in_t.begin(), in_t.end()),
            (std::vector<int>{var(m, "t", "a"), var(m, "t", "b")}));
  const auto in_y = m.variables_in_slot(m.variables()[var(m, "y", "b")].slot);
  EXPECT_EQ(std::vector<int>(in_y.begin(), in_y.end()), (std::vector<int>{var(m, "y", "b")}));
  EXPECT_TRUE(m.variables_in_slot(static_cast<uint32_t>(m.slot_count() + 5)).empty());
}

TEST_F(ModelLookup, TheIndicesAgreeWithAScanOverEveryVariable) {
  const interp::Model& m = load();
  const auto& vars = m.variables();
  for (size_t i = 0; i < vars.size(); ++i) {
    const int v = static_cast<int>(i);
    std::vector<int> named;
    for (size_t j = 0; j < vars.size(); ++j)
      if (vars[j].key == vars[i].key) named.push_back(static_cast<int>(j));
    EXPECT_EQ(m.find_variables(vars[i].key), named) << vars[i].key;
    const std::vector<int> meant = m.resolve_name(vars[i].key);
    const bool plain = meant.size() == 1 && meant[0] == v;
    EXPECT_EQ(m.display_name(v), plain ? vars[i].name : m.qualified_name(v));
    std::vector<int> sharing;
    for (size_t j = 0; j < vars.size(); ++j)
      if (vars[j].slot == vars[i].slot) sharing.push_back(static_cast<int>(j));
    const auto in_slot = m.variables_in_slot(vars[i].slot);
    EXPECT_EQ(std::vector<int>(in_slot.begin(), in_slot.end()), sharing) << m.qualified_name(v);
  }
}

}  // namespace
}  // namespace clyde::test
