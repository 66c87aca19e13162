// The `mq3` block: the thesis's MQValue system (appendix listing) as a
// native block -- the same inputs, outputs and parameters -- computed by the
// arm dynamics instead of the printed formulas, so it can stand in for the
// parsed listing: `syst ThreeLinkSys MQValue=mq3 ConnectingSys`.
#include "blocks/mq3_block.hpp"

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/thesis.hpp"

namespace clyde::blocks {

using interp::BlockVarKind;

namespace {

class Mq3Block final : public interp::Block {
 public:
  Mq3Block() : ws_(3) {
    const char* angles[] = {"theta1", "theta2", "theta3", "thetadot1", "thetadot2", "thetadot3"};
    for (const char* a : angles)
      in_.push_back(add({a, BlockVarKind::Input, 0, false, "", "", -1, false}));
    for (int i = 1; i <= 3; ++i)
      for (int j = 1; j <= 3; ++j)
        minv_.push_back(add({"MM" + std::to_string(i) + std::to_string(j), BlockVarKind::Output, 0,
                             false, "", "entry of M(theta)^-1", -1, false}));
    for (int i = 1; i <= 3; ++i)
      q_.push_back(add({"Q" + std::to_string(i), BlockVarKind::Output, 0, false, "",
                        "entry of Q(theta, thetadot)", -1, false}));
    // The listing's parameters and defaults (appendix, MQValue).
    const std::pair<const char*, double> params[] = {
        {"l1", 0.3},    {"l2", 0.5},  {"l3", 0.4},    {"m1", 25},    {"m2", 5},  {"m3", 10},
        {"G", 9.801},   {"I1X", 0.1875}, {"I1Y", 0}, {"I1Z", 0.1875}, {"I2X", 0}, {"I2Y", 0.104},
        {"I2Z", 0.104}, {"I3X", 0},   {"I3Y", 0.133}, {"I3Z", 0.133}};
    for (const auto& [name, value] : params)
      p_.push_back(add({name, BlockVarKind::Parameter, value, true, "", "as in MQValue", -1, false}));
    std::vector<int> writes = minv_;
    writes.insert(writes.end(), q_.begin(), q_.end());
    add_unit(in_, writes);
  }

  std::string start(interp::BlockValues& v) override {
    auto p = [&](int i) { return v.get(p_[i]); };
    chain_ = arm::thesis_three_link(p(3), p(4), p(5), p(0), p(1), p(2), p(6), p(7), p(8), p(9),
                                    p(10), p(11), p(12), p(13), p(14), p(15));
    return "";
  }

  void evaluate(int, interp::BlockValues& v) override {
    Eigen::Vector3d q, qd, bias;
    for (int i = 0; i < 3; ++i) {
      q(i) = v.get(in_[i]);
      qd(i) = v.get(in_[3 + i]);
    }
    Eigen::MatrixXd m(3, 3);
    arm::mass_matrix(chain_, ws_, q, m);
    arm::bias(chain_, ws_, q, qd, bias);
    // MQValue's interface is M^-1 itself; a singular M (m3 = 0) gives
    // non-finite entries, as the listing's cofactors do.
    const Eigen::Matrix3d inverse = m.inverse();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) v.set(minv_[i * 3 + j], inverse(i, j));
      v.set(q_[i], bias(i));
    }
  }

 private:
  arm::Chain chain_;
  arm::Workspace ws_;
  std::vector<int> in_, minv_, q_, p_;
};

}  // namespace

std::unique_ptr<interp::Block> make_mq3(const std::vector<std::string>& args, std::string& error) {
  if (!args.empty()) {
    error = "mq3 takes no arguments";
    return nullptr;
  }
  return std::make_unique<Mq3Block>();
}

}  // namespace clyde::blocks
