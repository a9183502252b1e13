#pragma once
// The coefficient of restitution of our normal law (Hertz plus the damping of normal_damping.hpp,
// total force clamped at zero; docs/MODEL.md), and its inverse: the damping c that gives a wanted e.
// In units of the Hertz time and overlap scales the law has no parameter left but c, so e(c) is one
// function, the same at every impact speed, size, mass and modulus.

namespace sandpile::restitution {

// e of a head-on impact with damping coefficient c >= 0, from an RK4 integration of the
// dimensionless law X'' = -max(X^(3/2) + c sqrt(9/2) X^(1/4) X', 0), X(0) = 0, X'(0) = 1.
double of_damping(double damping);

// The c >= 0 with of_damping(c) = e, by bisection; e in (0, 1] (e = 1 gives c = 0). Values of e
// below smallest_reachable() need a c beyond the bracket and throw std::invalid_argument.
double damping_for(double restitution);

// The smallest e that damping_for() resolves (that of the largest c it brackets).
double smallest_reachable();

}  // namespace sandpile::restitution
