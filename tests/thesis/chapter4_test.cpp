// Thesis chapter 4 end to end: the scripts of scripts/thesis/ch4_*.t and
// ch5_fig5_1.t run through the clyde binary, and what they print is checked
// against roots found here by bisection (the pinned-free, clamped-free and
// real-zero frequency equations) and against the claims
// docs/reproduction.md makes (which peaks coincide, how far). Then two
// identities of section 4 of issue 10 on the session itself: the Ritz
// model's linearisation against its own small-amplitude simulation, and the
// three-link arm's linearisation against the gravity stiffness of
// Newton-Euler (RNEA) differentiated by differences.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/session/linear_analysis.hpp"
#include "interpreter/session/session.hpp"
#include "tests/thesis/thesis_script.hpp"
#include "tests/support/three_link.hpp"

namespace clyde::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// One line of `poles`/`zeros`: "re", or "re ± im j" (the upper of the pair).
std::complex<double> complex_of(const std::string& line) {
  char* end = nullptr;
  const double re = std::strtod(line.c_str(), &end);
  const size_t pm = line.find("\xC2\xB1");  // ±
  if (pm == std::string::npos) return {re, 0};
  return {re, std::strtod(line.c_str() + pm + 2, nullptr)};
}

// The `count` lines after each line that starts with `header`, as values
// (a complex pair is one line: `poles 6` prints 0, 0 and two pairs).
std::vector<std::vector<std::complex<double>>> blocks_after(const std::vector<std::string>& lines,
                                                            const std::string& header, size_t count) {
  std::vector<std::vector<std::complex<double>>> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(header, 0) != 0) continue;
    std::vector<std::complex<double>> v;
    // Skipping what an analysis prints first ("linearize: ...").
    for (size_t k = i + 1; v.size() < count && k < lines.size(); ++k)
      if (!lines[k].empty() && (std::isdigit(static_cast<unsigned char>(lines[k][0])) || lines[k][0] == '-'))
        v.push_back(complex_of(lines[k]));
    out.push_back(v);
  }
  return out;
}

// The imaginary parts of the values above the real axis, ascending as printed.
std::vector<double> frequencies(const std::vector<std::complex<double>>& v) {
  std::vector<double> out;
  for (const auto& z : v)
    if (z.imag() > 0) out.push_back(z.imag());
  return out;
}

// The n-th root (from 1) of f on (0, inf), bracketed on a grid of 1e-3.
double nth_root(const std::function<double(double)>& f, int n) {
  double a = 0.5, fa = f(a);
  for (int found = 0;; a += 1e-3) {
    const double b = a + 1e-3, fb = f(b);
    if ((fa < 0) != (fb < 0) && ++found == n) {
      double lo = a, hi = b;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((f(mid) < 0) == (f(lo) < 0) ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    fa = fb;
  }
}

double pinned_free(int n) {  // tan x = tanh x, written without poles
  return nth_root([](double x) { return std::sin(x) * std::cosh(x) - std::cos(x) * std::sinh(x); }, n);
}
double clamped_free(int n) {  // cos x cosh x + 1 = 0 (eq. 4-30)
  return nth_root([](double x) { return std::cos(x) * std::cosh(x) + 1; }, n);
}
double real_zero(int n) {  // tan k = -tanh k: G's zeros +-sigma
  return nth_root([](double k) { return std::sin(k) * std::cosh(k) + std::cos(k) * std::sinh(k); }, n);
}

double round2(double x) { return std::round(x * 100) / 100; }

TEST(Chapter4, TheTableOf422) {
  fs::path work;
  const std::vector<std::string> lines = lines_of(run_script("ch4_table_4_2_2", work));
  const auto G_poles = blocks_after(lines, "poles of G", 4);
  const auto G_zeros = blocks_after(lines, "zeros of G", 4);  // also "zeros of G1"
  const auto G1_poles = blocks_after(lines, "poles of G1", 4);
  const auto G1_zeros = blocks_after(lines, "zeros of G1", 2);
  ASSERT_EQ(G_poles.size(), 8u);  // "poles of G" also starts "poles of G1"
  ASSERT_EQ(G1_zeros.size(), 4u);
  const double EI[] = {50, 100, 200, 300};
  // Clyde's values to the thesis's digits (docs/reproduction.md): the
  // thesis prints 355.30, 854.90 and 193.80 where these say 353.30, 854.92
  // and 193.76.
  const double poles[4][2] = {{109.02, 353.30}, {154.18, 499.65}, {218.05, 706.61}, {267.05, 865.42}};
  const double zeros[4][2] = {{79.10, 427.46}, {111.87, 604.52}, {158.20, 854.92}, {193.76, 1047.05}};
  for (int e = 0; e < 4; ++e) {
    const auto& gp = G_poles[2 * e];  // G's, then G1's
    const auto& gz = G_zeros[2 * e];
    ASSERT_EQ(gp.size(), 4u);
    // The rigid body's double pole at 0, then +-j omega.
    EXPECT_EQ(gp[0], std::complex<double>(0, 0));
    EXPECT_EQ(gp[1], std::complex<double>(0, 0));
    const std::vector<double> w = frequencies(gp);
    ASSERT_EQ(w.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(round2(w[k]), poles[e][k]) << "EI " << EI[e];
      // Pinned-free: omega = x^2 sqrt(EI/rho)/L^2.
      const double x = pinned_free(k + 1);
      // Printed to 8 digits: 1e-7 relative.
      EXPECT_NEAR(w[k], x * x * std::sqrt(EI[e]), 1e-7 * w[k]) << "EI " << EI[e];
      // G's zeros are real pairs +-sigma, sigma = 2 k^2 sqrt(EI/rho)/L^2.
      const double sigma = 2 * std::pow(real_zero(k + 1), 2) * std::sqrt(EI[e]);
      EXPECT_NEAR(gz[2 * k].real(), sigma, 1e-7 * sigma);
      EXPECT_EQ(gz[2 * k].imag(), 0);
      EXPECT_EQ(gz[2 * k + 1].real(), -gz[2 * k].real());
      EXPECT_EQ(round2(gz[2 * k].real()), zeros[e][k]) << "EI " << EI[e];
      // G1's zeros: the clamped (cantilever) frequencies, on the imaginary axis.
      const double c = clamped_free(k + 1);
      const std::vector<double> z1 = frequencies(G1_zeros[e]);
      ASSERT_EQ(z1.size(), 2u);
      EXPECT_NEAR(z1[k], c * c * std::sqrt(EI[e]), 1e-7 * z1[k]);
      EXPECT_EQ(G1_zeros[e][k].real(), 0);
    }
    // G1 has G's poles.
    EXPECT_EQ(G1_poles[e], gp);
  }
  // Eq. 4-18 as the thesis evaluates it, and the roots the script types.
  const std::string text = [&] {
    std::string t;
    for (const auto& l : lines) t += l + "\n";
    return t;
  }();
  EXPECT_NE(text.find("(nL)^2 = 15.4, 50.0: 108.8944443 353.5533906"), std::string::npos) << text;
  EXPECT_NE(text.find("(nL)^2 = 15.4, 50.0: 266.7358244 866.0254038"), std::string::npos) << text;
  EXPECT_NEAR(pinned_free(1), 3.9266023120, 1e-10);
  EXPECT_NEAR(pinned_free(2), 7.0685827456, 1e-10);
  fs::remove_all(work);
}

// Relative differences of the flexible poles printed after "approximation"
// against those printed before it, after "exact", one vector per pair.
std::vector<std::vector<double>> relative_errors(const std::vector<std::string>& lines) {
  const auto exact = blocks_after(lines, "exact, EI", 10);  // poles 18: 0, 0, 8 pairs
  const auto approx = blocks_after(lines, "approximation, EI", 10);
  EXPECT_EQ(exact.size(), approx.size());
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < exact.size() && i < approx.size(); ++i) {
    const std::vector<double> we = frequencies(exact[i]), wa = frequencies(approx[i]);
    std::vector<double> r;
    for (size_t k = 0; k < we.size() && k < wa.size(); ++k) r.push_back(wa[k] / we[k] - 1);
    out.push_back(r);
  }
  return out;
}

TEST(Chapter4, EightCantileverModesHaveTheFirstSevenPeaks) {
  fs::path work;
  const auto err = relative_errors(lines_of(run_script("ch4_modal", work)));
  ASSERT_EQ(err.size(), 2u);  // EI = 50, 200
  for (const auto& r : err) {
    ASSERT_EQ(r.size(), 8u);
    // A Rayleigh-Ritz model: every frequency from above; the first seven
    // within 0.7 %, the first three within 5e-5, the eighth 69 % high.
    for (int k = 0; k < 7; ++k) EXPECT_GT(r[static_cast<size_t>(k)], -1e-9) << k;
    for (int k = 0; k < 7; ++k) EXPECT_LT(r[static_cast<size_t>(k)], 7e-3) << k;
    for (int k = 0; k < 3; ++k) EXPECT_LT(r[static_cast<size_t>(k)], 5e-5) << k;
    EXPECT_GT(r[7], 0.6);
  }
  for (const char* f : {"fig4_15.svg", "fig4_16.svg", "fig4_17.svg", "fig4_18.svg"})
    EXPECT_TRUE(fs::exists(work / "out/thesis" / f)) << f;
  fs::remove_all(work);
}

TEST(Chapter4, SpringsPeaksCoincideWithEq438aNotWith438) {
  fs::path work;
  const auto err = relative_errors(lines_of(run_script("ch4_springs", work)));
  ASSERT_EQ(err.size(), 4u);  // EI = 50: 4-38, 4-38a; EI = 200: 4-38, 4-38a
  for (int e = 0; e < 2; ++e) {
    const auto& r438 = err[static_cast<size_t>(2 * e)];
    const auto& r438a = err[static_cast<size_t>(2 * e + 1)];
    ASSERT_GE(r438.size(), 4u);
    ASSERT_GE(r438a.size(), 4u);
    // Eq. 4-38: every spring (n+1)/n too stiff, each of the first four
    // peaks 5 to 7 % high.
    for (int k = 0; k < 4; ++k) {
      EXPECT_GT(r438[static_cast<size_t>(k)], 0.045) << k;
      EXPECT_LT(r438[static_cast<size_t>(k)], 0.07) << k;
    }
    // Eq. 4-38a: the first four within 1.2 %, the first within 1e-4.
    for (int k = 0; k < 4; ++k) EXPECT_LT(std::fabs(r438a[static_cast<size_t>(k)]), 0.012) << k;
    EXPECT_LT(std::fabs(r438a[0]), 1e-4);
  }
  fs::remove_all(work);
}

double value_after(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key << " in\n" << text;
  return at == std::string::npos ? NAN : std::strtod(text.c_str() + at + key.size(), nullptr);
}

TEST(Chapter4, RitzStepFollowsTheExactModel) {
  fs::path work;
  const std::string text = run_script("ch4_ritz", work);
  // 0.3 s of a unit torque: the rigid body turns 1.5 t^2 = 0.135 rad; the
  // two tip angles differ by at most 3e-4 rad (the Ritz model's higher
  // modes, which are too stiff).
  EXPECT_NEAR(value_after(text, "thetatip[ritz] = "), 0.1344, 5e-4);
  EXPECT_NEAR(value_after(text, "thetatip[exact] = "), 0.1344, 5e-4);
  EXPECT_LT(value_after(text, "worst = "), 3e-4);
  EXPECT_TRUE(fs::exists(work / "out/thesis/fig4_19.svg"));
  fs::remove_all(work);
}

TEST(Chapter4, TheForcedBeamTendsToTheTorquedOne) {
  fs::path work;
  const std::vector<std::string> lines = lines_of(run_script("ch4_experiment", work));
  // poles 8: 0, 0 and three pairs; zeros 6: three real pairs (a = 0.2:
  // two, then the first of the zeros on the imaginary axis).
  const auto torqued = blocks_after(lines, "torqued: poles, zeros", 10);
  const auto forced = blocks_after(lines, "forced at a =", 10);
  ASSERT_EQ(torqued.size(), 3u);
  ASSERT_EQ(forced.size(), 3u);  // a = 0.005, 0.05, 0.2
  // The same poles (the force does not change the beam), zeros moving away
  // from the torqued beam's as a grows.
  double last = 0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 5; ++k) EXPECT_EQ(forced[i][k], torqued[i][k]);
    const double moved = std::abs(forced[i][5] - torqued[i][5]) / std::abs(torqued[i][5]);
    EXPECT_GT(moved, last);
    last = moved;
  }
  // Section 4.6's beam, hinged: omega_1 = 3.9266^2 sqrt(EI/rho)/L^2.
  const double x = pinned_free(1);
  EXPECT_NEAR(torqued[0][2].imag(), x * x * std::sqrt(842.285 / 2.45) / (0.727 * 0.727), 1e-6);
  fs::remove_all(work);
}

TEST(Chapter4, TheCantileversModeShapes) {
  fs::path work;
  const std::string text = run_script("ch5_fig5_1", work);
  for (const char* n : {"n1 = ", "n2 = ", "n3 = "}) EXPECT_NEAR(value_after(text, n), 1, 1e-9) << n;
  const std::vector<std::string> lines = lines_of(text);
  const auto z = blocks_after(lines, "zeros of G1", 3);
  ASSERT_EQ(z.size(), 1u);
  const double written[] = {value_after(text, "EI = 50: "), 0, 0};
  for (int k = 0; k < 3; ++k) {
    const double c = clamped_free(k + 1);
    EXPECT_NEAR(z[0][static_cast<size_t>(k)].imag(), c * c * std::sqrt(50.0), 1e-7 * c * c * std::sqrt(50.0));
  }
  EXPECT_NEAR(written[0], z[0][0].imag(), 1e-6);
  EXPECT_NEAR(1.8751040687, clamped_free(1), 1e-10);
  EXPECT_NEAR(4.6940911330, clamped_free(2), 1e-10);
  EXPECT_NEAR(7.8547574382, clamped_free(3), 1e-10);
  EXPECT_TRUE(fs::exists(work / "out/thesis/fig5_1.svg"));
  fs::remove_all(work);
}

TEST(Chapter4, ThePoleZeroMaps) {
  // scripts/thesis/ch4_pzmaps.t keeps each map as a run (pzmap: re, then the
  // imaginary part in `pole` or `zero`, NaN in the other) and exports it.
  fs::path work;
  run_script("ch4_pzmaps", work);
  const double EI[] = {50, 100, 200, 300};
  for (int fig = 3; fig <= 10; ++fig) {
    const fs::path csv = work / "out/thesis" / ("fig4_" + std::to_string(fig) + ".csv");
    EXPECT_TRUE(fs::exists(work / "out/thesis" / ("fig4_" + std::to_string(fig) + ".svg"))) << fig;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "re,pole,zero");
    std::vector<double> pole_im, zero_re, zero_im;
    while (std::getline(in, line)) {
      std::stringstream s(line);
      std::string re, pole, zero;
      std::getline(s, re, ',');
      std::getline(s, pole, ',');
      std::getline(s, zero, ',');
      ASSERT_NE(pole == "nan", zero == "nan") << line;  // a row is a pole or a zero
      if (zero == "nan") {
        EXPECT_EQ(std::stod(re), 0) << line;
        if (std::stod(pole) > 0) pole_im.push_back(std::stod(pole));
      } else {
        if (std::stod(re) > 0) zero_re.push_back(std::stod(re));
        if (std::stod(zero) > 0) zero_im.push_back(std::stod(zero));
      }
    }
    std::sort(zero_re.begin(), zero_re.end());
    std::sort(zero_im.begin(), zero_im.end());
    std::sort(pole_im.begin(), pole_im.end());
    const double e = EI[(fig - 3) % 4];
    ASSERT_GE(pole_im.size(), 4u) << fig;
    for (int k = 0; k < 4; ++k) {
      const double x = pinned_free(k + 1);
      EXPECT_NEAR(pole_im[static_cast<size_t>(k)], x * x * std::sqrt(e), 1e-7 * x * x * std::sqrt(e));
    }
    if (fig <= 6) {  // G: real zeros
      ASSERT_GE(zero_re.size(), 4u) << fig;
      EXPECT_TRUE(zero_im.empty());
      for (int k = 0; k < 4; ++k) {
        const double sigma = 2 * std::pow(real_zero(k + 1), 2) * std::sqrt(e);
        EXPECT_NEAR(zero_re[static_cast<size_t>(k)], sigma, 1e-7 * sigma);
      }
    } else {  // G1: the clamped frequencies, interlaced with the poles
      ASSERT_GE(zero_im.size(), 4u) << fig;
      EXPECT_TRUE(zero_re.empty());
      for (int k = 0; k < 4; ++k) {
        const double c = clamped_free(k + 1);
        EXPECT_NEAR(zero_im[static_cast<size_t>(k)], c * c * std::sqrt(e), 1e-7 * c * c * std::sqrt(e));
        EXPECT_LT(zero_im[static_cast<size_t>(k)], pole_im[static_cast<size_t>(k)]);
        if (k > 0) {
          EXPECT_GT(zero_im[static_cast<size_t>(k)], pole_im[static_cast<size_t>(k - 1)]);
        }
      }
    }
  }
  fs::remove_all(work);
}

TEST(ThesisScripts, AllWritesEveryFigureTheReproductionPageShows) {
  // all.t runs every script of chapters 3 to 5; each figure that
  // docs/reproduction.md shows is in docs/figures and was written by the run.
  fs::path work;
  run_script("all", work);
  std::ifstream page(CLYDE_SOURCE_DIR "/docs/reproduction.md");
  std::stringstream text;
  text << page.rdbuf();
  const std::string s = text.str();
  int shown = 0;
  for (size_t at = s.find("(figures/"); at != std::string::npos; at = s.find("(figures/", at + 1)) {
    const size_t end = s.find(')', at);
    const std::string file = s.substr(at + 9, end - at - 9);
    EXPECT_TRUE(fs::exists(fs::path(CLYDE_SOURCE_DIR) / "docs/figures" / file)) << file;
    EXPECT_TRUE(fs::exists(work / "out/thesis" / file)) << file;
    ++shown;
  }
  EXPECT_GT(shown, 40);
  fs::remove_all(work);
}

TEST(Chapter4, RitzLinearisationMatchesItsSmallAmplitudeSimulation) {
  // beam_ritz(6) on a hub of 0.1 kg m^2, linearised at rest; then released
  // from a tiny bend (q2 = 1e-6 m): the tip's frequency is the first
  // flexible pole.
  fs::path work;
  const std::string text =
      run_clyde("ritzlin", {"-e", "syst beam_ritz(6)", "-e", "par I0: 0.1", "-e", "linearize -> ytip",
                            "-e", "poles 4", "-e", "init q2: 1e-6", "-e", "store ytip", "-e",
                            "error 1e-10", "-e", "simu 0 4 0.0002", "-e", "freq ytip"},
                work);
  const std::vector<std::string> lines = lines_of(text);
  std::vector<std::complex<double>> poles;
  for (const std::string& l : lines)
    if (l.find(" j") != std::string::npos || l == "0") poles.push_back(complex_of(l));
  const std::vector<double> w = frequencies(poles);
  ASSERT_GE(w.size(), 1u) << text;
  const double peak = value_after(text, "spectral peak ");
  const double crossings = value_after(text, "freq ytip: ");
  EXPECT_NEAR(peak, w[0], 2e-4 * w[0]) << text;
  EXPECT_NEAR(crossings, w[0], 2e-3 * w[0]) << text;
  fs::remove_all(work);
}

TEST(Chapter4, TheArmsLinearisationHasNewtonEulersGravityStiffness) {
  // The arm block at a pose, held there by the torques gravity needs
  // (tau = Q(q, 0)), so that q'' = M^-1 (tau - Q) is zero and its
  // derivative by q is -M^-1 dQ/dq alone: A = [[0, I], [-M^-1 dQ/dq, ...]].
  blocks::register_all();
  std::ostringstream out, err;
  interp::Session s(out, err);
  const ThreeLinkParams p = thesis_figures();
  const Vec3 q(0.3, -0.7, 0.4);
  const Vec3 hold = newton_euler_Q(p, q, Vec3::Zero());
  std::vector<std::string> commands = {"syst arm", "par gz: -9.8", "par m3: 0.5"};
  for (int i = 0; i < 3; ++i) {
    commands.push_back("init q" + std::to_string(i + 1) + ": " + std::to_string(q(i)));
    std::ostringstream t;
    t.precision(17);
    t << "par tau" << i + 1 << ": " << hold(i);
    commands.push_back(t.str());
  }
  commands.push_back("linearize");
  int line = 0;
  for (const std::string& c : commands) ASSERT_TRUE(s.run_line(c, "test", ++line)) << c << "\n" << err.str();
  ASSERT_TRUE(s.linear());
  const interp::LinearModel& lm = s.linear()->linear;
  ASSERT_EQ(lm.ss.A.rows(), 6) << out.str();
  // States q1 q2 q3 then qd1 qd2 qd3?
  auto index = [&](const std::string& name) {
    for (size_t i = 0; i < lm.states.size(); ++i)
      if (lm.states[i] == name) return static_cast<Eigen::Index>(i);
    ADD_FAILURE() << "no state " << name;
    return Eigen::Index{0};
  };
  Mat3 A21;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      A21(i, j) = lm.ss.A(index("qd" + std::to_string(i + 1)), index("q" + std::to_string(j + 1)));
  const Mat3 dQ = gravity_stiffness(p, q);
  const Mat3 stiffness = -newton_euler_M(p, q) * A21;
  EXPECT_LT((stiffness - dQ).cwiseAbs().maxCoeff(), 1e-8 * dQ.cwiseAbs().maxCoeff())
      << stiffness << "\n\n" << dQ;
  EXPECT_GT(dQ.cwiseAbs().maxCoeff(), 1.0) << "gravity stiffness is not negligible";
  // The upper half: dq/dt = qd.
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(lm.ss.A(index("q" + std::to_string(i + 1)), index("qd" + std::to_string(i + 1))), 1);
}

}  // namespace
}  // namespace clyde::test
