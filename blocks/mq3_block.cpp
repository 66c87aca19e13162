// The `mq3` block: the thesis's MQValue system (appendix listing) as a
// native block -- the same inputs, outputs and parameters -- computed by the
// arm dynamics instead of the printed formulas, so it can stand in for the
// parsed listing: `syst ThreeLinkSys MQValue=mq3 ConnectingSys`.
#include "blocks/mq3_block.hpp"

#include "blocks/arm/dynamics.hpp"
#include "blocks/arm/thesis.hpp"

namespace clyde::blocks {

namespace {

class Mq3Block final : public interp::Cloneable<Mq3Block> {
 public:
  Mq3Block() : ws_(3) {
    const char* joint[] = {"waist", "shoulder", "elbow"};
    const char* from[] = {"", ", from the horizontal", ", from the horizontal"};
    for (int i = 0; i < 3; ++i)
      in_.push_back(declare_input({.name = "theta" + std::to_string(i + 1), .unit = "rad",
                                   .doc = std::string("angle of the ") + joint[i] + from[i]}));
    for (int i = 0; i < 3; ++i)
      in_.push_back(declare_input({.name = "thetadot" + std::to_string(i + 1), .unit = "rad/s",
                                   .doc = std::string("angular velocity of the ") + joint[i]}));
    // M^-1 and Q are functions of the angles and velocities only.
    for (int i = 1; i <= 3; ++i)
      for (int j = 1; j <= 3; ++j)
        minv_.push_back(declare_output({.name = "MM" + std::to_string(i) + std::to_string(j),
                                        .doc = "entry of M(theta)^-1"}));
    for (int i = 1; i <= 3; ++i)
      q_.push_back(declare_output({.name = "Q" + std::to_string(i), .unit = "N m",
                                   .doc = "entry of Q(theta, thetadot) of eq. 2-14 (centrifugal, Coriolis, gravity)"}));
    // The listing's parameters and defaults (appendix, MQValue).
    struct Listed {
      const char* name;
      double value;
      const char* unit;
      std::string doc;
    };
    const std::string link[] = {"", "of link 1", "of link 2", "of link 3"};
    const Listed params[] = {
        {"l1", 0.3, "m", "length " + link[1]},
        {"l2", 0.5, "m", "length " + link[2]},
        {"l3", 0.4, "m", "length " + link[3]},
        {"m1", 25, "kg", "mass " + link[1] + " (centre of mass at mid-link)"},
        {"m2", 5, "kg", "mass " + link[2] + " (centre of mass at mid-link)"},
        {"m3", 10, "kg", "mass " + link[3] + " (centre of mass at mid-link)"},
        {"G", 9.801, "m/s^2", "gravity, down the waist axis"},
        {"I1X", 0.1875, "kg m^2", "inertia " + link[1] + " about its centre, on its frame's x axis"},
        {"I1Y", 0, "kg m^2", "inertia " + link[1] + " about its centre, on its frame's y axis"},
        {"I1Z", 0.1875, "kg m^2", "inertia " + link[1] + " about its centre, on its frame's z axis"},
        {"I2X", 0, "kg m^2", "inertia " + link[2] + " about its centre, on its frame's x axis"},
        {"I2Y", 0.104, "kg m^2", "inertia " + link[2] + " about its centre, on its frame's y axis"},
        {"I2Z", 0.104, "kg m^2", "inertia " + link[2] + " about its centre, on its frame's z axis"},
        {"I3X", 0, "kg m^2", "inertia " + link[3] + " about its centre, on its frame's x axis"},
        {"I3Y", 0.133, "kg m^2", "inertia " + link[3] + " about its centre, on its frame's y axis"},
        {"I3Z", 0.133, "kg m^2", "inertia " + link[3] + " about its centre, on its frame's z axis"}};
    for (const Listed& p : params)
      p_.push_back(declare_parameter({.name = p.name, .unit = p.unit, .value = p.value, .doc = p.doc}));
    std::vector<int> writes = minv_;
    writes.insert(writes.end(), q_.begin(), q_.end());
    declare_unit(writes);
  }

  std::string on_start(interp::BlockValues& v) override {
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
