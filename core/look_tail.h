// The look model's tails (docs/planner.md, "One look per view, and repeated
// looks"): a view's classifier vector x ~ Dirichlet(a p), so the mass x puts
// on any set of outcomes is Beta(a m, a (1 - m)) with m the row's mass on
// the set. Used by the loop table check (evaluate/) and the confusable-pose
// fit (tables/confusable.h); standard library only.
#pragma once

namespace actsee::core {

// P(X > t) for X ~ Beta(alpha, beta), t in [0, 1]: the regularised
// incomplete beta function by its continued fraction (modified Lentz),
// deterministic and within 1e-12 of the exact value for the parameters the
// look model gives. A degenerate Beta: alpha = 0 (all mass at 0) gives 0,
// beta = 0 (all mass at 1) gives 1 for t < 1.
// @throws InputError for a negative or non-finite parameter, or t outside [0, 1].
double BetaTail(double alpha, double beta, double t);

// The look model's P(x[u] > t) at one view of a row with outcome
// probability p_u and concentration a: x[u] ~ Beta(a p_u, a (1 - p_u)), the
// marginal of Dirichlet(a p). With a = 0 (a table without concentrations)
// the Dirichlet degenerates to its vertices: x is one-hot, x[u] = 1 with
// probability p_u, so the share is p_u.
double LookModelFarShare(double a, double p_u, double t);

}  // namespace actsee::core
