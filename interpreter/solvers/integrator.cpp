// The method names of `algor` and Integrator::create, which picks the SUNDIALS
// solver for a method (CVODE for the multistep ones, ARKODE ERKStep for the
// Runge-Kutta ones).
#include "interpreter/solvers/integrator.hpp"

#include <array>
#include <cctype>
#include <stdexcept>

#include "interpreter/solvers/arkode_integrator.hpp"
#include "interpreter/solvers/cvode_integrator.hpp"

namespace clyde::interp {

namespace {

struct MethodInfo {
  Method method;
  std::string_view name;
  bool fixed_step;
};

constexpr std::array<MethodInfo, 6> kMethods{{
    {Method::Dopri45, "dopri45", false},
    {Method::Rkf45, "rkf45", false},
    {Method::Adams, "adams", false},
    {Method::Bdf, "bdf", false},
    {Method::Rk4, "rk4", true},
    {Method::Euler, "euler", true},
}};

const MethodInfo& info(Method m) {
  for (const MethodInfo& i : kMethods)
    if (i.method == m) return i;
  throw std::invalid_argument("unknown integration method");
}

bool same_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::optional<Method> method_from_name(std::string_view name) {
  for (const MethodInfo& i : kMethods)
    if (same_ignoring_case(name, i.name)) return i.method;
  return std::nullopt;
}

std::string_view method_name(Method m) { return info(m).name; }

bool is_fixed_step(Method m) { return info(m).fixed_step; }

std::vector<std::string_view> method_names() {
  std::vector<std::string_view> names;
  for (const MethodInfo& i : kMethods) names.push_back(i.name);
  return names;
}

std::unique_ptr<Integrator> Integrator::create(const SolverSettings& settings,
                                               OdeProblem& problem,
                                               int n_states, int n_roots) {
  if (n_states < 1) throw std::invalid_argument("an integrator needs n_states >= 1");
  if (n_roots < 0) throw std::invalid_argument("an integrator needs n_roots >= 0");
  switch (settings.method) {
    case Method::Adams:
    case Method::Bdf:
      return make_cvode_integrator(settings, problem, n_states, n_roots);
    case Method::Dopri45:
    case Method::Rkf45:
    case Method::Rk4:
    case Method::Euler:
      return make_arkode_integrator(settings, problem, n_states, n_roots);
  }
  throw std::invalid_argument("unknown integration method");
}

}  // namespace clyde::interp
