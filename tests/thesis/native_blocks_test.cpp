// The native blocks at the session level, against the thesis: mq3 in place
// of the parsed MQValue (section 3.3.3), the arm block beside the listings
// (threelink_native.t), energy of an arm from a table, and the spring beam
// of chapter 5 (eqs. 4-38, 4-38a; section 5.4's frequencies).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <Eigen/Eigenvalues>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tests/interpreter/support/session_fixture.hpp"
#include "blocks/arm/dh_table.hpp"
#include "blocks/arm/dynamics.hpp"
#include "blocks/registry.hpp"
#include "blocks/spring_beam.hpp"
#include "interpreter/analysis/frequency.hpp"

namespace clyde::test {
namespace {

// Section 5.4's beam: E I = 200 GPa * 0.01^3 * 0.02 / 12 m^4, rho, L.
constexpr double kEI = 200e9 * 0.01 * 0.01 * 0.01 * 0.02 / 12, kRho = 1.56, kL = 0.6;

// The stored columns of the last run, by name.
struct Trajectory {
  std::vector<double> t;
  std::vector<std::vector<double>> columns;
};

class NativeBlocks : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    blocks::register_all();
    setenv("CLYDE_PATH", CLYDE_SOURCE_DIR "/scripts/thesis", 1);
  }
  void TearDown() override {
    unsetenv("CLYDE_PATH");
    SessionTest::TearDown();
  }

  // The value `disp NAME` shows ("name = value").
  double shown(const std::string& name) {
    EXPECT_TRUE(run("disp " + name)) << err();
    const std::string text = out();
    const size_t eq = text.find(" = ");
    if (eq == std::string::npos) {
      ADD_FAILURE() << "disp " << name << " printed: " << text;
      return NAN;
    }
    return std::strtod(text.c_str() + eq + 3, nullptr);
  }

  Trajectory stored(const std::vector<std::string>& names) {
    const interp::Results& r = results();
    Trajectory out;
    out.t = r.time;
    for (const std::string& n : names) {
      const int c = r.column_of(n);
      EXPECT_GE(c, 0) << n;
      std::vector<double> col;
      for (size_t i = 0; c >= 0 && i < r.rows(); ++i) col.push_back(r.at(i, static_cast<size_t>(c)));
      out.columns.push_back(col);
    }
    return out;
  }

  // The dominant frequency of stored `name` over the last run (rad/s).
  interp::FrequencyEstimate frequency(const std::string& name) {
    const Trajectory tr = stored({name});
    std::string why;
    const auto f = interp::dominant_frequency(tr.t, tr.columns[0], why);
    EXPECT_TRUE(f.has_value()) << why;
    return f.value_or(interp::FrequencyEstimate{});
  }
};

double largest_difference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.t.size(), b.t.size());
  EXPECT_EQ(a.columns.size(), b.columns.size());
  double worst = 0;
  for (size_t c = 0; c < a.columns.size() && c < b.columns.size(); ++c)
    for (size_t i = 0; i < a.columns[c].size() && i < b.columns[c].size(); ++i)
      worst = std::max(worst, std::fabs(a.columns[c][i] - b.columns[c][i]));
  return worst;
}

// ---- (a) mq3 stands in for MQValue ------------------------------------------

// Section 3.3.3's arm: thin rods m = (5, 1, 0.5) kg, l = (0.3, 0.5, 0.4) m,
// G = 9.8; the parameter names are MQValue's, which mq3 shares.
constexpr const char* kSection333 =
    "par m1: 5\npar m2: 1\npar m3: 0.5\npar G: 9.8\n"
    "par I1X: 5*0.3^2/12\npar I1Y: 0\npar I1Z: 5*0.3^2/12\n"
    "par I2X: 0\npar I2Y: 1*0.5^2/12\npar I2Z: 1*0.5^2/12\n"
    "par I3X: 0\npar I3Y: 0.5*0.4^2/12\npar I3Z: 0.5*0.4^2/12\n"
    "store theta1 theta2 theta3 thetadot1 thetadot2 thetadot3\n"
    "algor dopri45\nerror 1e-12 1e-14\n";

TEST_F(NativeBlocks, Mq3ReproducesTheMQValueListing) {
  const std::vector<std::string> names = {"theta1",    "theta2",    "theta3",
                                          "thetadot1", "thetadot2", "thetadot3"};
  struct Case {
    const char* figure;
    const char* settings;
  };
  const Case cases[] = {
      {"Fig 3.5", ""},
      {"Fig 3.6", "init theta2: -1.55\n"},
      {"Fig 3.11", "par torque1: 0.1\npar torque2: 5.88\npar torque3: 0.98\n"},
  };
  for (const Case& c : cases) {
    const std::string body = std::string(kSection333) + c.settings + "simu 0 10 0.01\n";
    ASSERT_TRUE(run("syst ThreeLinkSys MQValue ConnectingSys\n" + body)) << c.figure << err();
    const Trajectory listing = stored(names);
    ASSERT_TRUE(run("syst ThreeLinkSys MQValue=mq3 ConnectingSys\n" + body)) << c.figure << err();
    const Trajectory block = stored(names);
    ASSERT_EQ(listing.t.size(), 1001u);
    const double worst = largest_difference(listing, block);
    std::printf("  %-8s mq3 vs MQValue: largest difference %.3g (rad, rad/s)\n", c.figure, worst);
    EXPECT_LT(worst, 1e-9) << c.figure;
  }
}

// ---- (b) the arm block beside the listings ------------------------------------

TEST_F(NativeBlocks, ArmBlockMatchesTheListingsInEveryChapter3Case) {
  ASSERT_TRUE(run("threelink_native")) << err();
  std::istringstream lines(out());
  std::string line, figure;
  int cases = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("Fig ", 0) == 0) figure = line;
    if (line.rfind("worst = ", 0) != 0) continue;
    const double worst = std::strtod(line.c_str() + 8, nullptr);
    std::printf("  %-8s arm vs listings: %s\n", figure.c_str(), line.c_str());
    EXPECT_LT(worst, 1e-7) << figure;
    ++cases;
  }
  EXPECT_EQ(cases, 9) << out();
}

TEST_F(NativeBlocks, ArmWithMqShowsQBesideThePositions) {
  // Q_i, not Qi, which would be qi (names are case-insensitive). At rest
  // and horizontal Q is the gravity torque that Fig. 3.11's tau2 = 5.88 and
  // tau3 = 0.98 N m balance.
  ASSERT_TRUE(run("syst arm(mq)\nsimu 0 1e-6 1e-6")) << err();
  EXPECT_NEAR(shown("Q_1"), 0, 1e-9);
  EXPECT_NEAR(shown("Q_2"), 5.88, 1e-5);
  EXPECT_NEAR(shown("Q_3"), 0.98, 1e-5);
  EXPECT_NEAR(shown("q2"), 0, 1e-9);
  EXPECT_NEAR(shown("M_2_3"), shown("M_3_2"), 1e-12);
}

// ---- (c) an arm from a table conserves energy ---------------------------------

// Six joints, revolute and prismatic, three of them with springs, none with
// friction; gravity the table's default (0 0 -9.81).
constexpr const char* kSixLinkTable =
    "\" six joints: R R P R R P\n"
    "\"  a    alpha  d    theta mass cx    cy    cz    Ixx   Iyy   Izz\n"
    "R   0    pi/2   0.3  0     2    0     -0.15 0     0.02  0.005 0.02\n"
    "R   0.4  0      0    0     1.5  -0.2  0     0     0.002 0.02  0.02  spring=5 rest=0.3\n"
    "P   0    pi/2   0.1  0     1    0     0     -0.05 0.01  0.01  0.005 spring=50 rest=0.1\n"
    "R   0    -pi/2  0    0     0.8  0     0.02  0     0.004 0.004 0.002\n"
    "R   0.2  pi/2   0    0     0.5  -0.1  0     0     0.001 0.003 0.003 spring=2\n"
    "P   0    0      0.05 0     0.3  0     0     0     0.001 0.001 0.001 spring=20\n";

TEST_F(NativeBlocks, ArmFromATableConservesEnergyAndFrictionDissipatesIt) {
  write("six.dh", kSixLinkTable);
  const blocks::arm::DhTable table = blocks::arm::read_dh_table((dir() / "six.dh").string());
  ASSERT_TRUE(table.ok()) << table.errors.front();
  const blocks::arm::Chain& chain = table.chain;
  blocks::arm::Workspace ws(chain);
  std::vector<std::string> names;
  for (const char* s : {"q", "qd"})
    for (int i = 1; i <= 6; ++i) names.push_back(s + std::to_string(i));
  std::string store = "store";
  for (const std::string& n : names) store += " " + n;
  const std::string start = "syst arm(six.dh)\n" + store +
                            "\ninit q1: 0.2\ninit q2: -0.5\ninit q3: 0.05\ninit q5: 1\n"
                            "init qd1: 0.5\ninit qd4: -2\ninit qd6: 0.3\n"
                            "algor dopri45\nerror 1e-10 1e-12\n";

  // Energies along a run, and the largest kinetic energy.
  auto energies = [&](double& kinetic) {
    const Trajectory tr = stored(names);
    std::vector<double> e;
    kinetic = 0;
    Eigen::VectorXd q(6), qd(6);
    for (size_t i = 0; i < tr.t.size(); ++i) {
      for (int j = 0; j < 6; ++j) {
        q(j) = tr.columns[static_cast<size_t>(j)][i];
        qd(j) = tr.columns[static_cast<size_t>(6 + j)][i];
      }
      e.push_back(blocks::arm::energy(chain, ws, q, qd));
      kinetic = std::max(kinetic, blocks::arm::kinetic_energy(chain, ws, q, qd));
    }
    return e;
  };

  ASSERT_TRUE(run(start + "simu 0 10 0.01")) << err();
  double kinetic = 0;
  std::vector<double> e = energies(kinetic);
  ASSERT_EQ(e.size(), 1001u);
  double drift = 0;
  for (double x : e) drift = std::max(drift, std::fabs(x - e.front()));
  std::printf("  six joints, no friction: energy drift %.3g of the largest kinetic energy %.4g J\n",
              drift / kinetic, kinetic);
  EXPECT_GT(kinetic, 0.1);
  EXPECT_LT(drift / kinetic, 1e-7);

  // Viscous friction (eq. 2-12) on every joint: the energy only falls.
  ASSERT_TRUE(run(start + "par b1: 0.05\npar b2: 0.05\npar b3: 0.5\npar b4: 0.01\n"
                          "par b5: 0.01\npar b6: 0.2\nsimu 0 10 0.01"))
      << err();
  e = energies(kinetic);
  for (size_t i = 1; i < e.size(); ++i) EXPECT_LE(e[i], e[i - 1] + 1e-9 * kinetic) << "row " << i;
  EXPECT_LT(e.back(), e.front() - 0.1 * kinetic);
}

// ---- (d) the spring beam: stiffness and first frequency ----------------------

TEST_F(NativeBlocks, SpringBeamStiffnessFollowsEquations4_38And4_38a) {
  // k = (n+1) EI/L = 1666.67 N m and n EI/L = 1111.11 N m; the thesis
  // prints 1666 and 1111.
  ASSERT_TRUE(run("syst springbeam(2)\nsimu 0 1e-5 1e-5")) << err();
  EXPECT_NEAR(shown("k"), 3 * kEI / kL, 1e-6);  // disp shows 10 digits
  EXPECT_NEAR(shown("k"), 1666.67, 0.005);
  EXPECT_EQ(std::floor(shown("k")), 1666);
  ASSERT_TRUE(run("syst springbeam(2,a)\nsimu 0 1e-5 1e-5")) << err();
  EXPECT_NEAR(shown("k"), 2 * kEI / kL, 1e-6);
  EXPECT_NEAR(shown("k"), 1111.11, 0.005);
  EXPECT_EQ(std::floor(shown("k")), 1111);
}

TEST_F(NativeBlocks, SpringBeamTransientOscillatesAtTheLinearisedFrequency) {
  double measured[2] = {}, linearised[2] = {};
  const char* specs[2] = {"springbeam(2)", "springbeam(2,a)"};
  for (int r = 0; r < 2; ++r) {
    ASSERT_TRUE(run(std::string("syst ") + specs[r] +
                    "\nstore ey\nerror 1e-10\nsimu 0 1 0.0005"))
        << err();
    const interp::FrequencyEstimate f = frequency("ey");
    linearised[r] = shown("omega1");
    measured[r] = f.spectrum_omega;
    std::printf("  %-16s omega1 %.6g rad/s; transient %.6g (crossings), %.6g (spectrum)\n",
                specs[r], linearised[r], f.crossings_omega, f.spectrum_omega);
    EXPECT_NEAR(f.spectrum_omega, linearised[r], 0.005 * linearised[r]) << specs[r];
    EXPECT_NEAR(f.crossings_omega, linearised[r], 0.005 * linearised[r]) << specs[r];
  }
  // k differs by 3/2 between the rules and gravity's stiffness is small, so
  // the frequencies differ by sqrt(3/2).
  EXPECT_NEAR(linearised[0] / linearised[1], std::sqrt(1.5), 1e-3);
  EXPECT_NEAR(measured[0] / measured[1], std::sqrt(1.5), 1e-3);
}

TEST_F(NativeBlocks, SpringBeamFrequencyConvergesToTheCantilever) {
  // Section 5.3: omega_1 = (beta1 L)^2 / L^2 sqrt(EI/rho), beta1 L the first
  // root of cos(b) cosh(b) = -1 (1.87510, squared 3.5160; the thesis rounds
  // it to 3.515), found here by bisection rather than quoted.
  double lo = 1, hi = 2.5;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    if ((std::cos(lo) * std::cosh(lo) + 1) * (std::cos(mid) * std::cosh(mid) + 1) <= 0)
      hi = mid;
    else
      lo = mid;
  }
  EXPECT_NEAR(lo * lo, 3.5160, 5e-5);
  const double cantilever = lo * lo / (kL * kL) * std::sqrt(kEI / kRho);
  EXPECT_NEAR(cantilever, 142.77, 0.005);
  double previous = 0;
  for (int n : {1, 2, 3, 4, 8, 16, 32, 64}) {
    ASSERT_TRUE(run("syst springbeam(" + std::to_string(n) + ")\nstore ey\nsimu 0 1e-6 1e-6"))
        << err();
    const double omega1 = shown("omega1");
    std::printf("  n = %2d  omega1 = %8.4f rad/s  (%.2f%% below the cantilever)\n", n, omega1,
                100 * (cantilever - omega1) / cantilever);
    EXPECT_GT(omega1, previous) << n;
    EXPECT_LT(omega1, cantilever) << n;
    if (n == 64) {
      EXPECT_NEAR(omega1, cantilever, 0.01 * cantilever);
    }
    previous = omega1;
  }
}

TEST_F(NativeBlocks, SpringBeamMaterialDampingDecaysAtTheLinearisedRate) {
  // With eta, each spring's damper is eta k (Kelvin-Voigt). Linearised about
  // the straight pose, M q'' + eta Ks q' + (Ks + Kg) q = 0: the first mode's
  // eigenvalue -sigma +- i omega_d.
  const double eta = 1e-4;
  const blocks::StraightPose p = blocks::linearise(blocks::spring_beam_chain(
      2, 200e9, kEI / 200e9, kRho, kL, 9.8, blocks::SpringRule::Eq4_38, eta));
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a.topRightCorner(2, 2).setIdentity();
  a.bottomLeftCorner(2, 2) = -p.mass.inverse() * p.stiffness;
  a.bottomRightCorner(2, 2) = -p.mass.inverse() * p.damping;
  double sigma = 0, omega_d = 1e300;
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  for (const std::complex<double>& l : eigenvalues)
    if (l.imag() > 0 && l.imag() < omega_d) omega_d = l.imag(), sigma = -l.real();

  ASSERT_TRUE(run("syst springbeam(2)\npar eta: " + std::to_string(eta) +
                  "\nstore ey\nerror 1e-10\nsimu 0 2 0.0001"))
      << err();
  // Half the swing between each maximum of ey and the next minimum, after
  // the second mode (sigma_2 ~ 25/s) has died out; its logarithm falls
  // linearly at the rate sigma.
  const Trajectory tr = stored({"ey"});
  const std::vector<double>& y = tr.columns[0];
  std::vector<double> at, log_amplitude;
  double last_max = NAN, last_max_t = 0;
  for (size_t i = 1; i + 1 < y.size(); ++i) {
    if (tr.t[i] < 0.4) continue;
    if (y[i] > y[i - 1] && y[i] >= y[i + 1]) last_max = y[i], last_max_t = tr.t[i];
    if (y[i] < y[i - 1] && y[i] <= y[i + 1] && !std::isnan(last_max)) {
      at.push_back(0.5 * (last_max_t + tr.t[i]));
      log_amplitude.push_back(std::log(0.5 * (last_max - y[i])));
      last_max = NAN;
    }
  }
  ASSERT_GT(at.size(), 20u);
  const Eigen::Map<const Eigen::VectorXd> t(at.data(), static_cast<Eigen::Index>(at.size()));
  const Eigen::Map<const Eigen::VectorXd> l(log_amplitude.data(), t.size());
  const double slope = ((t.array() - t.mean()) * (l.array() - l.mean())).sum() /
                       (t.array() - t.mean()).square().sum();
  std::printf("  eta %g s: decay %.5g /s simulated, %.5g /s linearised (zeta_1 = %.3g)\n", eta,
              -slope, sigma, sigma / std::hypot(sigma, omega_d));
  EXPECT_NEAR(-slope, sigma, 0.002 * sigma);
  EXPECT_NEAR(sigma, eta * 116.137 * 116.137 / 2, 0.02 * sigma);  // zeta_1 = eta omega_1 / 2
  EXPECT_NEAR(frequency("ey").spectrum_omega, omega_d, 0.005 * omega_d);

  EXPECT_FALSE(run("par eta: -1e-4\nsimu 0 0.1 0.001"));
  EXPECT_NE(err().find("eta must be >= 0, not -0.0001"), std::string::npos) << err();
}

// ---- (e) section 5.4's frequencies --------------------------------------------

TEST_F(NativeBlocks, SpringBeamFrequenciesBesideTheThesis) {
  // The thesis reads the frequencies off its Figs. 5.3-5.6 (ACSL); Clyde's
  // are the spectral peaks of ey over 1 s, measured when this test was
  // written. Clyde's are 1.2-3.7 % higher, all below the cantilever's.
  struct Case {
    const char* spec;
    double thesis, clyde;
  };
  const Case cases[] = {
      {"springbeam(2)", 114.8, 116.137},
      {"springbeam(2,a)", 91.4, 94.826},
      {"springbeam(3)", 120.7, 123.421},
      {"springbeam(4)", 123.8, 127.560},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(run(std::string("syst ") + c.spec + "\nstore ey\nerror 1e-10\nsimu 0 1 0.0005"))
        << err();
    const double omega = frequency("ey").spectrum_omega;
    std::printf("  %-16s thesis %6.1f rad/s, Clyde %8.3f rad/s: %+.3f rad/s (%+.2f%%)\n", c.spec,
                c.thesis, omega, omega - c.thesis, 100 * (omega - c.thesis) / c.thesis);
    EXPECT_NEAR(omega, c.clyde, 1e-3) << c.spec;
  }
}

}  // namespace
}  // namespace clyde::test
