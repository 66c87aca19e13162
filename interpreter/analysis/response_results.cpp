#include "interpreter/analysis/response_results.hpp"

#include <algorithm>
#include <cmath>

#include "interpreter/analysis/bode.hpp"

namespace clyde::interp {

std::string channel_name(const LinearModel& lm, int output, int input) {
  if (lm.input_count() == 1 && lm.output_count() == 1) return lm.outputs[static_cast<size_t>(output)];
  return lm.outputs[static_cast<size_t>(output)] + "_" + lm.inputs[static_cast<size_t>(input)];
}

Results bode_results(const LinearModel& lm, const std::vector<double>& omega,
                     const std::vector<Eigen::MatrixXcd>& response) {
  Results r;
  r.time_name = "omega";
  r.log_x = true;
  r.time = omega;
  const bool single = lm.input_count() == 1 && lm.output_count() == 1;
  static const char* const kinds[] = {"magnitude", "dB", "phase", "real", "imaginary"};
  const size_t columns = static_cast<size_t>(lm.input_count() * lm.output_count()) * 5;
  r.data.assign(omega.size() * columns, 0.0);
  size_t c = 0;
  for (int i = 0; i < lm.output_count(); ++i)
    for (int j = 0; j < lm.input_count(); ++j, c += 5) {
      for (const char* kind : kinds)
        r.names.push_back(single ? std::string(kind) : std::string(kind) + "_" + channel_name(lm, i, j));
      std::vector<std::complex<double>> g;
      for (const Eigen::MatrixXcd& G : response) g.push_back(G(i, j));
      const std::vector<double> phase = unwrapped_phase_degrees(g);
      for (size_t k = 0; k < g.size(); ++k) {
        double* row = &r.data[k * columns + c];
        row[0] = std::abs(g[k]);
        row[1] = 20 * std::log10(row[0]);
        row[2] = phase[k];
        row[3] = g[k].real();
        row[4] = g[k].imag();
      }
    }
  r.variables.assign(r.names.size(), -1);
  r.t_start = omega.empty() ? 0 : omega.front();
  r.t_end = r.t_reached = omega.empty() ? 0 : omega.back();
  return r;
}

Results pole_zero_results(const std::vector<std::complex<double>>& poles,
                          const std::vector<std::complex<double>>& zeros) {
  struct Row {
    double re, pole, zero;
  };
  const double gap = std::nan("");
  std::vector<Row> rows;
  const auto plain = [](double v) { return v == 0 ? 0.0 : v; };  // -0 written as 0
  for (const auto& p : poles) rows.push_back({plain(p.real()), plain(p.imag()), gap});
  for (const auto& z : zeros) rows.push_back({plain(z.real()), gap, plain(z.imag())});
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.re < b.re; });
  Results r;
  r.time_name = "re";
  r.points = true;
  r.names = {"pole", "zero"};
  for (const Row& row : rows) {
    r.time.push_back(row.re);
    r.data.push_back(row.pole);
    r.data.push_back(row.zero);
  }
  r.variables.assign(r.names.size(), -1);
  r.t_start = rows.empty() ? 0 : rows.front().re;
  r.t_end = r.t_reached = rows.empty() ? 0 : rows.back().re;
  return r;
}

Results time_results(const LinearModel& lm, const TimeResponse& response) {
  Results r;
  r.time = response.t;
  for (int i = 0; i < lm.output_count(); ++i)
    for (int j = 0; j < lm.input_count(); ++j) r.names.push_back(channel_name(lm, i, j));
  r.data.reserve(response.t.size() * r.names.size());
  for (const Eigen::MatrixXd& Y : response.y)
    for (int i = 0; i < lm.output_count(); ++i)
      for (int j = 0; j < lm.input_count(); ++j) r.data.push_back(Y(i, j));
  r.variables.assign(r.names.size(), -1);
  r.t_start = response.t.empty() ? 0 : response.t.front();
  r.t_end = r.t_reached = response.t.empty() ? 0 : response.t.back();
  return r;
}

}  // namespace clyde::interp
