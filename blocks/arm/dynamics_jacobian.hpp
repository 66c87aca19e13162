// Exact Jacobians of the chain's forward dynamics and end point, for the
// blocks' Block::jacobian (the Newton iterations of bdf and adams, and
// linearize). Newton-Euler is written once over a scalar type and run over
// dual numbers (interpreter/ops/dual.hpp); forward dynamics is then
// differentiated through it: ID(q, qd, qdd(q, qd, tau)) = tau gives
//   dqdd/dq = -M^-1 dID/dq,  dqdd/dqd = -M^-1 dID/dqd,  dqdd/dtau = M^-1
// with the partial derivatives at qdd held (Carpentier and Mansard's
// route to the derivatives of the articulated-body algorithm).
#pragma once

#include <Eigen/Dense>

#include "blocks/arm/chain.hpp"
#include "blocks/arm/dynamics.hpp"

namespace clyde::blocks::arm {

// jac = d qdd / d(q, qd, tau), n x 3n (columns q, then qd, then tau), at
// the qdd that forward dynamics gives for (q, qd, tau) (passed in, as the
// caller has it). Throws std::domain_error if M is not positive definite.
void forward_dynamics_jacobian(const Chain& chain, Workspace& ws, VectorIn q, VectorIn qd,
                               VectorIn qdd, MatrixOut jac);

// d end_position / dq, 3 x n.
void end_position_jacobian(const Chain& chain, VectorIn q, MatrixOut jac);

}  // namespace clyde::blocks::arm
