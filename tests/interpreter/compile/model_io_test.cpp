// Model::io(): the whole connected model as x' = f(x, u), y = g(x, u), the
// starting point of linearisation. The states are the continuous states in
// state-vector order; the inputs are what nothing connects (free inputs and
// parameters), never a connected input; the outputs are every system's.
#include "interpreter/compile/model.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class ModelIo : public SessionTest {
 protected:
  const interp::Model& load(const std::string& text) {
    write("sys.t", text);
    EXPECT_TRUE(run("syst sys")) << err();
    return *session().model();
  }
  static std::vector<std::string> names(const interp::Model& m, const std::vector<int>& vars) {
    std::vector<std::string> out;
    for (int v : vars) out.push_back(m.qualified_name(v));
    return out;
  }
  using Names = std::vector<std::string>;
};

constexpr const char* kLoop = R"(CONTINUOUS SYSTEM plant
INPUT u
OUTPUT x y
STATE x v
DER dx dv
dx = v
dv = (u - k*x)/m
y = 2*v
k: 4
m: 1
END
CONTINUOUS SYSTEM ctrl
INPUT r meas
OUTPUT uc
STATE z
DER dz
dz = r - meas
uc = kp*(r - meas) + ki*z
r: 1
kp: 2
ki: 0.5
END
DISCRETE SYSTEM clock
STATE n
NEW nn
TSAMP ts
TIME t
nn = n + 1
ts = t + 0.1
END
CONNECTING SYSTEM c
u[plant] = uc[ctrl]
meas[ctrl] = x[plant]
END
)";

TEST_F(ModelIo, StatesInputsAndOutputsOfAConnectedModel) {
  const interp::Model& m = load(kLoop);
  const interp::ModelIo& io = m.io();
  EXPECT_EQ(names(m, io.states), (Names{"x[plant]", "v[plant]", "z[ctrl]"}));
  EXPECT_EQ(io.states, m.state_variables());
  EXPECT_EQ(names(m, io.inputs), (Names{"k[plant]", "m[plant]", "r[ctrl]", "kp[ctrl]", "ki[ctrl]"}));
  EXPECT_EQ(names(m, io.outputs), (Names{"x[plant]", "y[plant]", "uc[ctrl]"}));
}

TEST_F(ModelIo, AnInputBecomesFreeWhenNothingConnectsIt) {
  const interp::Model& m = load(R"(CONTINUOUS SYSTEM lag
INPUT u
OUTPUT x
STATE x
DER dx
dx = (u - x)/tau
u: 1
tau: 0.5
END
)");
  const interp::ModelIo& io = m.io();
  EXPECT_EQ(names(m, io.inputs), (Names{"u[lag]", "tau[lag]"}));
  const interp::ModelVariable& u = m.variables()[m.find_variable("u", 0)];
  EXPECT_TRUE(u.free_input());
  EXPECT_TRUE(u.settable_by_par());
  EXPECT_FALSE(u.connected);
  EXPECT_EQ(names(m, io.outputs), (Names{"x[lag]"}));
}

TEST_F(ModelIo, AConnectedInputIsNeitherFreeNorSettable) {
  const interp::Model& m = load(kLoop);
  const interp::ModelVariable& u = m.variables()[m.find_variable("u", m.find_system("plant"))];
  EXPECT_TRUE(u.connected);
  EXPECT_FALSE(u.free_input());
  EXPECT_FALSE(u.settable_by_par());
  const interp::ModelVariable& x = m.variables()[m.find_variable("x", m.find_system("plant"))];
  EXPECT_TRUE(x.is_state());
  EXPECT_FALSE(x.settable_by_par());
}

}  // namespace
}  // namespace clyde::test
