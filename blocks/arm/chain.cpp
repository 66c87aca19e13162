// Validation of a chain: the physical sense of each link's numbers, checked
// once when a chain is built or read, never inside the algorithms.
#include "blocks/arm/chain.hpp"

#include "interpreter/text/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace clyde::blocks::arm {

namespace {

std::string number(double x) { return interp::format_number(x, 6); }

std::optional<LinkProblem> problem(LinkField field, std::string message) {
  return LinkProblem{field, std::move(message)};
}

std::optional<LinkProblem> check_inertia(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite())
    return problem(LinkField::Inertia, "the inertia has an entry that is not a finite number");
  const double scale = inertia.cwiseAbs().maxCoeff();
  const double tol = 1e-9 * scale;
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > tol)
    return problem(LinkField::Inertia, "the inertia is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d m = eig.eigenvalues();  // ascending
  const std::string moments = number(m[0]) + ", " + number(m[1]) + ", " + number(m[2]);
  if (m[0] < -tol)
    return problem(LinkField::Inertia, "the inertia is not positive semi-definite (its principal "
                                       "moments are " + moments + ")");
  // Principal moments of any mass distribution: I1 + I2 >= I3.
  if (m[0] + m[1] < m[2] - tol)
    return problem(LinkField::Inertia,
                   "the inertia's principal moments " + moments +
                       " break the triangle inequality (the two smaller must add up to at "
                       "least the largest); no rigid body has them");
  return std::nullopt;
}

std::optional<LinkProblem> check_not_negative(LinkField field, const char* name, double x) {
  if (!std::isfinite(x)) return problem(field, std::string("the ") + name + " is not a finite number");
  if (x < 0)
    return problem(field, std::string("the ") + name + " is " + number(x) + "; it cannot be negative");
  return std::nullopt;
}

}  // namespace

std::optional<LinkProblem> check_link(const Link& link) {
  if (!std::isfinite(link.a) || !std::isfinite(link.alpha) || !std::isfinite(link.d) ||
      !std::isfinite(link.theta))
    return problem(LinkField::Geometry, "a Denavit-Hartenberg parameter is not a finite number");
  if (auto p = check_not_negative(LinkField::Mass, "mass", link.mass)) return p;
  if (!link.com.allFinite())
    return problem(LinkField::Com, "the centre of mass is not a finite vector");
  if (auto p = check_inertia(link.inertia)) return p;
  if (auto p = check_not_negative(LinkField::Friction, "friction", link.friction)) return p;
  if (auto p = check_not_negative(LinkField::Spring, "spring", link.spring)) return p;
  if (!std::isfinite(link.rest))
    return problem(LinkField::Rest, "the spring's rest position is not a finite number");
  if (auto p = check_not_negative(LinkField::Damper, "damper", link.damper)) return p;
  return std::nullopt;
}

std::string check(const Chain& chain) {
  if (chain.links.empty()) return "the chain has no links.";
  for (std::size_t i = 0; i < chain.links.size(); ++i)
    if (auto p = check_link(chain.links[i]))
      return "link " + std::to_string(i + 1) + ": " + p->message + ".";
  if (!chain.gravity.allFinite()) return "the gravity is not a finite vector.";
  if (!std::isfinite(chain.end_mass)) return "the end mass is not a finite number.";
  if (chain.end_mass < 0)
    return "the end mass is " + number(chain.end_mass) + "; it cannot be negative.";
  if (!chain.end_point.allFinite()) return "the end point is not a finite vector.";
  return "";
}

}  // namespace clyde::blocks::arm
