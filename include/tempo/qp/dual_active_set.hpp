// The dual active-set method of Goldfarb and Idnani (1983, "A numerically stable dual method
// for solving strictly convex quadratic programs", Math. Programming 27) for dense strictly
// convex QPs. It starts from the unconstrained minimiser -G^-1 g, which is dual feasible,
// and adds violated constraints one at a time, dropping active ones whose multiplier would
// turn negative, so every iterate is optimal for the constraints it holds active and the
// dual objective never decreases. It must never report optimal for a point that violates a
// constraint beyond its tolerance, and never allocates inside its iteration loop: the
// workspace is sized once per solve and kept between solves.
//
// State, with L the Cholesky factor of G = L L' and N the matrix whose q columns are the
// normals of the active constraints (written n'x >= b0, so an inequality a'x <= b has
// normal -a):
//   J = L^-T Q and the upper-triangular q x q R with  J' N = [R; 0],
// i.e. Q R is a QR factorisation of L^-1 N. The first q columns J1 of J span the active
// normals in the metric of G^-1, the others J2 the directions that keep them satisfied.
// Adding or dropping a constraint updates J and R by Givens rotations on column pairs of J,
// never by refactorising, which is what makes the method stable (the paper's section 4).
//
// Degeneracy needs no special rule: at a vertex where many constraints meet, partial steps of
// length zero drop constraints whose multipliers are zero, but every full step strictly
// increases the dual objective, so no active set comes back and the method cannot cycle.
// What rounding could still do, re-add a constraint that is active only up to rounding, the
// feasibility tolerance prevents. Linear dependence is measured, not assumed: a new
// constraint that depends on the active ones (a duplicate, a sum of others, an equality
// implied by the others) either frees an active constraint by a step of the multipliers
// alone, or proves the constraints inconsistent when there is none to free (the paper's
// infeasibility test); a dependent equality that already holds is skipped.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/qp/givens.hpp"
#include "tempo/qp/problem.hpp"

namespace tempo {

template <std::floating_point Scalar = double>
struct dual_active_set_options {
    /// Active-set changes (a constraint added or dropped) before giving up with
    /// iteration_limit; 0 means 10 (n + m_e + m_i) + 10, far more than any run needs.
    std::size_t max_iterations = 0;
    /// Largest accepted violation of a constraint row a'x <= b (or = b), measured like
    /// kkt_report::primal: (a'x - b) / (||a||_2 (1 + ||x||_inf) + |b|). It must sit above the
    /// rounding noise of a'x - b, or a constraint that is active up to rounding could be
    /// taken for violated again and again; sqrt(eps) / 100 is 1.5e-10 for double.
    Scalar feasibility_tolerance = Scalar(0.01) * std::sqrt(std::numeric_limits<Scalar>::epsilon());
    /// A new constraint's normal n counts as linearly dependent on the active normals when
    /// its component outside their span is at most this fraction of it, both measured in the
    /// metric of G^-1 (||J2' n|| <= tolerance ||J' n||). Rounding leaves components of the
    /// order of eps sqrt(cond G) where there should be none; sqrt(eps) leaves room for that
    /// up to cond G of about 1e10 and only treats normals closer than 1e-8 (relative) to the
    /// span as dependent.
    Scalar dependence_tolerance = std::sqrt(std::numeric_limits<Scalar>::epsilon());
};

/// A qp_solver. One object solves any number of problems in turn and keeps its workspace
/// between them, so one object must not be used by two threads at once.
template <std::floating_point Scalar = double>
class dual_active_set_solver {
public:
    using options = dual_active_set_options<Scalar>;
    using problem_type = qp_problem<Scalar>;
    using result_type = qp_result<Scalar>;
    using matrix = typename problem_type::matrix;
    using vector = typename problem_type::vector;

    dual_active_set_solver() = default;

    /// Throws input_error for a tolerance that is not a finite number in its range.
    explicit dual_active_set_solver(options settings) : options_(checked(settings)) {}

    [[nodiscard]] const options& settings() const noexcept { return options_; }

    /// Throws input_error for a malformed problem (see validate); every numerical outcome is
    /// a status. G is read through its lower triangle.
    [[nodiscard]] result_type solve(const problem_type& problem) {
        validate(problem);
        prepare(problem);
        result_type result;
        result.x = vector::Zero(n_);
        result.equality_multipliers = vector::Zero(equalities_);
        result.inequality_multipliers = vector::Zero(inequalities_);
        if (!factorize(problem.hessian)) {
            result.status = qp_status::not_convex;
            return result;
        }
        start(problem.gradient);
        result.status = run(problem);
        write_result(problem, result);
        if (result.status == qp_status::optimal && !kkt_holds(problem, result)) {
            result.status = qp_status::numerical_failure;
        }
        return result;
    }

private:
    enum class outcome { added, skipped, infeasible, iteration_limit, numerical_failure };

    /// Active constraints are identified by id: equality i is i, inequality j is m_e + j.
    [[nodiscard]] bool is_equality(Eigen::Index id) const noexcept { return id < equalities_; }

    static options checked(const options& settings) {
        if (!(std::isfinite(settings.feasibility_tolerance) &&
              settings.feasibility_tolerance > 0)) {
            throw input_error(
                "dual_active_set_solver: feasibility_tolerance must be a positive finite "
                "number, got " +
                format_number(static_cast<double>(settings.feasibility_tolerance)));
        }
        if (!(settings.dependence_tolerance >= 0 && settings.dependence_tolerance < 1)) {
            throw input_error(
                "dual_active_set_solver: dependence_tolerance must be in [0, 1), got " +
                format_number(static_cast<double>(settings.dependence_tolerance)));
        }
        return settings;
    }

    // Resizing to the size already held is free in Eigen and std::vector, so a solver that
    // sees problems of one size allocates only on its first solve.
    void prepare(const problem_type& problem) {
        n_ = problem.variables();
        equalities_ = problem.equality_rhs.rows();
        inequalities_ = problem.inequality_rhs.rows();
        factor_.resize(n_, n_);
        basis_.resize(n_, n_);
        triangle_.resize(n_, n_);
        x_.resize(n_);
        normal_.resize(n_);
        projected_.resize(n_);
        scratch_.resize(n_);
        dual_step_.resize(n_);
        multipliers_.resize(n_ + 1);
        slack_.resize(inequalities_);
        equality_norms_.resize(equalities_);
        inequality_norms_.resize(inequalities_);
        if (equalities_ > 0) {
            equality_norms_.noalias() = problem.equality_matrix.rowwise().norm();
        }
        if (inequalities_ > 0) {
            inequality_norms_.noalias() = problem.inequality_matrix.rowwise().norm();
        }
        active_.resize(static_cast<std::size_t>(n_) + 1);
        cosines_.resize(n_);
        sines_.resize(n_);
        inequality_active_.assign(static_cast<std::size_t>(inequalities_), 0);
        equality_sign_.assign(static_cast<std::size_t>(equalities_), Scalar(1));
        active_count_ = 0;
        iterations_ = 0;
        iteration_limit_ =
            options_.max_iterations != 0
                ? options_.max_iterations
                : 10 * static_cast<std::size_t>(n_ + equalities_ + inequalities_) + 10;
    }

    /// Diagonal blocks up to this size are factorised and inverted by plain loops; larger
    /// ones are split in halves so that most of the work is in Eigen's blocked products.
    static constexpr Eigen::Index direct_block = 16;

    /// Cholesky G = L L' in the lower triangle of factor_. A pivot that falls to a tiny
    /// fraction of its diagonal entry means G is singular or indefinite up to rounding: the
    /// smallest eigenvalue of G is at most the smallest pivot, and the test is invariant under
    /// diagonal scaling of G. The fraction, 100 n eps, is a few times the cancellation error
    /// of a pivot of a singular G.
    ///
    /// This is not core/cholesky.hpp's factorisation, which is built for small matrices: G can
    /// be large, so beyond direct_block the work goes by halves into Eigen's blocked products,
    /// and the direct blocks scale a column by the reciprocal of its root (one division per
    /// column, not one per entry) and test a pivot of a Schur complement against G's own
    /// diagonal. Sharing the loops would change the solver's roundings or its speed.
    [[nodiscard]] bool factorize(const matrix& hessian) {
        factor_ = hessian;
        const Scalar threshold =
            Scalar(100) * static_cast<Scalar>(n_) * std::numeric_limits<Scalar>::epsilon();
        return factorize_block(hessian, 0, n_, threshold);
    }

    /// Factorises the diagonal block [first, first + size), whose entries already hold the
    /// Schur complement of the blocks before it: [L11 0; L21 L22] with L21 = G21 L11^-T and
    /// L22 the factor of G22 - L21 L21'.
    [[nodiscard]] bool factorize_block(const matrix& hessian, Eigen::Index first, Eigen::Index size,
                                       Scalar threshold) {
        if (size <= direct_block) {
            const Eigen::Index end = first + size;
            for (Eigen::Index k = first; k < end; ++k) {
                for (Eigen::Index j = first; j < k; ++j) {
                    const Scalar weight = factor_(k, j);
                    for (Eigen::Index i = k; i < end; ++i) {
                        factor_(i, k) -= factor_(i, j) * weight;
                    }
                }
                const Scalar pivot = factor_(k, k);
                if (!(pivot > 0 && pivot > threshold * hessian(k, k))) {
                    return false;
                }
                const Scalar root = std::sqrt(pivot);
                const Scalar inverse = Scalar(1) / root;
                factor_(k, k) = root;
                for (Eigen::Index i = k + 1; i < end; ++i) {
                    factor_(i, k) *= inverse;
                }
            }
            return true;
        }
        const Eigen::Index head = size / 2;
        const Eigen::Index tail = size - head;
        if (!factorize_block(hessian, first, head, threshold)) {
            return false;
        }
        factor_.block(first, first, head, head)
            .template triangularView<Eigen::Lower>()
            .transpose()
            .template solveInPlace<Eigen::OnTheRight>(
                factor_.block(first + head, first, tail, head));
        factor_.block(first + head, first + head, tail, tail)
            .template selfadjointView<Eigen::Lower>()
            .rankUpdate(factor_.block(first + head, first, tail, head), Scalar(-1));
        return factorize_block(hessian, first + head, tail, threshold);
    }

    /// J = L^-T, the basis for the empty active set, and x = -G^-1 g: the unconstrained
    /// minimiser, optimal for it.
    void start(const vector& gradient) {
        invert_block(0, n_);
        basis_.template triangularView<Eigen::StrictlyLower>().setZero();
        scratch_.noalias() = basis_.transpose() * gradient;
        x_.noalias() = -(basis_ * scratch_);
    }

    /// The diagonal block [first, first + size) of J = L^-T, an upper-triangular inverse, by
    /// halves: [J11 J12; 0 J22] with J12 = -J11 L21' J22, so that the bulk of the n^3/3
    /// operations are two triangular matrix products rather than n triangular solves. R's
    /// storage holds L21' J22 meanwhile: it is free before the first constraint is added.
    void invert_block(Eigen::Index first, Eigen::Index size) {
        if (size <= direct_block) {
            // Column i of J solves L' J = I: J_i = (e_i - sum over k < i of L_ik J_k) / L_ii.
            // Once column k is final it is subtracted from every later column, each an
            // independent update along contiguous columns, which keeps the pipeline full.
            const Eigen::Index end = first + size;
            for (Eigen::Index column = first; column < end; ++column) {
                basis_.col(column).segment(first, size).setZero();
                basis_(column, column) = Scalar(1);
            }
            for (Eigen::Index k = first; k < end; ++k) {
                const Scalar inverse = Scalar(1) / factor_(k, k);
                for (Eigen::Index row = first; row <= k; ++row) {
                    basis_(row, k) *= inverse;
                }
                for (Eigen::Index column = k + 1; column < end; ++column) {
                    const Scalar weight = factor_(column, k);
                    for (Eigen::Index row = first; row <= k; ++row) {
                        basis_(row, column) -= weight * basis_(row, k);
                    }
                }
            }
            return;
        }
        const Eigen::Index head = size / 2;
        const Eigen::Index tail = size - head;
        invert_block(first, head);
        invert_block(first + head, tail);
        triangle_.topLeftCorner(head, tail).noalias() =
            factor_.block(first + head, first, tail, head).transpose() *
            basis_.block(first + head, first + head, tail, tail)
                .template triangularView<Eigen::Upper>();
        basis_.block(first, first + head, head, tail).setZero();
        basis_.block(first, first + head, head, tail).noalias() -=
            basis_.block(first, first, head, head).template triangularView<Eigen::Upper>() *
            triangle_.topLeftCorner(head, tail);
    }

    qp_status run(const problem_type& problem) {
        // Equalities first: they are added once and never dropped, so they stay at the front
        // of the active set.
        for (Eigen::Index id = 0; id < equalities_; ++id) {
            const outcome added = add(problem, id);
            if (added != outcome::added && added != outcome::skipped) {
                return status_of(added);
            }
        }
        // Every pass adds a constraint, refines once or ends, and each addition counts against
        // the iteration budget, so this loop is bounded.
        std::size_t refinements = 0;
        while (true) {
            Eigen::Index id = most_violated(problem);
            if (id < 0) {
                // Check every constraint, active ones included, before calling x optimal.
                id = final_check(problem);
                if (id == all_satisfied) {
                    return qp_status::optimal;
                }
                if (id == breakdown) {
                    // An active constraint is missed by more than the tolerance: the long way
                    // from the unconstrained minimiser lost digits. Put x back on the active
                    // constraints and look again; what refinement cannot mend is not known
                    // to be infeasible either.
                    if (refinements < max_refinements && refine(problem)) {
                        ++refinements;
                        continue;
                    }
                    return qp_status::numerical_failure;
                }
            }
            const outcome added = add(problem, id);
            if (added != outcome::added && added != outcome::skipped) {
                return status_of(added);
            }
        }
    }

    [[nodiscard]] static qp_status status_of(outcome failed) noexcept {
        switch (failed) {
        case outcome::infeasible: return qp_status::infeasible;
        case outcome::iteration_limit: return qp_status::iteration_limit;
        default: return qp_status::numerical_failure;
        }
    }

    /// Rounds of refinement before giving up: each gains the digits one solve loses, so a
    /// second one that does not suffice means the problem is beyond the scalar's precision.
    static constexpr std::size_t max_refinements = 2;

    /// Constraint `id` as n'x >= b0, its normal into `normal` and b0 returned: an inequality
    /// a'x <= b as -a'x >= -b, an equality in the orientation equality_sign_ holds for it.
    Scalar oriented_constraint(const problem_type& problem, Eigen::Index id, vector& normal) const {
        // Without variables a row has no entries, and Eigen would find it by offsetting the
        // matrix's null data pointer: undefined behaviour (clang's UBSan reports it).
        const bool has_variables = normal.size() > 0;
        if (!is_equality(id)) {
            const Eigen::Index row = id - equalities_;
            if (has_variables) {
                normal.noalias() = -problem.inequality_matrix.row(row).transpose();
            }
            return -problem.inequality_rhs(row);
        }
        const Scalar sign = equality_sign_[static_cast<std::size_t>(id)];
        if (has_variables) {
            normal.noalias() = -sign * problem.equality_matrix.row(id).transpose();
        }
        return -sign * problem.equality_rhs(id);
    }

    /// Active constraint `position` as oriented_constraint gives it.
    Scalar active_constraint(const problem_type& problem, Eigen::Index position,
                             vector& normal) const {
        return oriented_constraint(problem, active_[static_cast<std::size_t>(position)], normal);
    }

    /// One step of iterative refinement on the active set: the least change of x in the
    /// metric of G that meets every active constraint exactly, delta = J1 R^-T r for the
    /// residuals r = b0 - N'x (N = J^-T [R; 0] gives N' delta = r), with the multipliers moved
    /// by R^-1 R^-T r so that G x + g = N u still holds. False when it cannot help: nothing
    /// active, or a correction that is not finite.
    bool refine(const problem_type& problem) {
        const Eigen::Index q = active_count_;
        if (q == 0 || n_ == 0) {
            return false;
        }
        Eigen::Ref<vector> residuals = dual_step_.head(q);
        for (Eigen::Index position = 0; position < q; ++position) {
            const Scalar rhs = active_constraint(problem, position, normal_);
            residuals(position) = rhs - normal_.dot(x_);
        }
        const auto upper = triangle_.topLeftCorner(q, q).template triangularView<Eigen::Upper>();
        upper.transpose().solveInPlace(residuals);
        scratch_.noalias() = basis_.leftCols(q) * residuals;
        upper.solveInPlace(residuals);
        if (!scratch_.allFinite() || !residuals.allFinite()) {
            return false;
        }
        x_ += scratch_;
        multipliers_.head(q) += residuals;
        return true;
    }

    /// The scale a constraint's residual is divided by (see options::feasibility_tolerance).
    [[nodiscard]] static Scalar residual_scale(Scalar row_norm, Scalar x_scale, Scalar rhs) {
        return row_norm * x_scale + std::abs(rhs);
    }

    [[nodiscard]] Scalar x_scale() const {
        return Scalar(1) + (n_ == 0 ? Scalar(0) : x_.cwiseAbs().maxCoeff());
    }

    /// Violations are compared as fractions residual / denominator by cross-multiplying: a
    /// division per new maximum would put its latency on the search's critical path.
    struct worst_violation {
        Scalar residual;
        Scalar denominator = 1;
        Eigen::Index id = -1;

        void consider(Scalar candidate_residual, Scalar candidate_denominator,
                      Eigen::Index candidate) {
            if (candidate_residual * denominator > residual * candidate_denominator) {
                residual = candidate_residual;
                denominator = candidate_denominator;
                id = candidate;
            }
        }
    };

    /// The inactive inequality with the largest relative violation above the tolerance, or -1.
    Eigen::Index most_violated(const problem_type& problem) {
        if (inequalities_ == 0) {
            return -1;
        }
        const Scalar scale = x_scale();
        worst_violation worst{options_.feasibility_tolerance};
        slack_.noalias() = problem.inequality_matrix * x_;
        slack_ -= problem.inequality_rhs;
        for (Eigen::Index row = 0; row < inequalities_; ++row) {
            if (!inequality_active_[static_cast<std::size_t>(row)]) {
                worst.consider(
                    slack_(row),
                    residual_scale(inequality_norms_(row), scale, problem.inequality_rhs(row)),
                    equalities_ + row);
            }
        }
        return worst.id;
    }

    static constexpr Eigen::Index all_satisfied = -1;
    static constexpr Eigen::Index breakdown = -2;

    /// The last line of defence before reporting optimal: every constraint, active or not
    /// (equalities skipped as dependent included), is checked at x, in a way that a NaN
    /// anywhere fails. It runs right after most_violated found nothing at this same x and
    /// reads the slacks most_violated left in slack_. Returns the inactive constraint violated
    /// most, to be added after all; all_satisfied; or breakdown when an active constraint is
    /// violated or x or a multiplier is not finite.
    Eigen::Index final_check(const problem_type& problem) {
        if (!x_.allFinite() || !multipliers_.head(active_count_).allFinite()) {
            return breakdown;
        }
        const Scalar scale = x_scale();
        const Scalar tolerance = options_.feasibility_tolerance;
        worst_violation worst{tolerance};
        bool failed = false;
        const auto check = [&](Scalar residual, Scalar denominator, Eigen::Index id, bool active) {
            // An overflowed residual or scale would pass as inf <= tolerance * inf.
            if (!std::isfinite(residual) || !std::isfinite(denominator)) {
                failed = true;
                return;
            }
            if (residual <= tolerance * denominator) {
                return;
            }
            if (active || !std::isfinite(residual)) {
                failed = true;
                return;
            }
            worst.consider(residual, denominator, id);
        };
        for (Eigen::Index row = 0; row < equalities_; ++row) {
            check(std::abs(problem.equality_matrix.row(row).dot(x_) - problem.equality_rhs(row)),
                  residual_scale(equality_norms_(row), scale, problem.equality_rhs(row)), row,
                  equality_active(row));
        }
        for (Eigen::Index row = 0; row < inequalities_; ++row) {
            // An active inequality must hold with equality, as its multiplier says: one left
            // slack by rounding is not where the optimum is (complementarity fails there).
            const bool active = inequality_active_[static_cast<std::size_t>(row)] != 0;
            check(active ? std::abs(slack_(row)) : slack_(row),
                  residual_scale(inequality_norms_(row), scale, problem.inequality_rhs(row)),
                  equalities_ + row, active);
        }
        if (failed) {
            return breakdown;
        }
        return worst.id < 0 ? all_satisfied : worst.id;
    }

    [[nodiscard]] bool equality_active(Eigen::Index id) const {
        for (Eigen::Index position = 0; position < active_count_; ++position) {
            if (active_[static_cast<std::size_t>(position)] == id) {
                return true;
            }
        }
        return false;
    }

    /// Loads constraint `id` as n'x >= b0 into normal_ and returns b0. An equality's sign is
    /// its own to choose; it is set so that the constraint starts violated or satisfied as an
    /// inequality would be, which lets one step rule serve both kinds.
    Scalar load(const problem_type& problem, Eigen::Index id) {
        if (!is_equality(id)) {
            return oriented_constraint(problem, id, normal_);
        }
        Scalar& sign = equality_sign_[static_cast<std::size_t>(id)];
        sign = Scalar(1);
        Scalar rhs = oriented_constraint(problem, id, normal_);
        if (normal_.dot(x_) - rhs > 0) {
            normal_ = -normal_;
            rhs = -rhs;
            sign = Scalar(-1);
        }
        return rhs;
    }

    /// Goldfarb-Idnani step 2 for one constraint: move the primal iterate along the
    /// direction that keeps the active constraints satisfied and the multipliers along the
    /// dual direction, until the new constraint holds (full step: it joins the active set)
    /// or an active multiplier reaches zero first (partial step: that constraint is dropped
    /// and the step is taken again from there).
    outcome add(const problem_type& problem, Eigen::Index id) {
        const Scalar rhs = load(problem, id);
        const Scalar row_norm =
            is_equality(id) ? equality_norms_(id) : inequality_norms_(id - equalities_);
        const Scalar original_rhs =
            is_equality(id) ? problem.equality_rhs(id) : problem.inequality_rhs(id - equalities_);
        const Scalar epsilon = std::numeric_limits<Scalar>::epsilon();
        multipliers_(active_count_) = 0;
        // projected_ = J'n is kept up to date through every rotation of J below rather than
        // recomputed; entries past `reach` are exactly zero.
        projected_.noalias() = basis_.transpose() * normal_;
        Eigen::Index reach = n_ - 1;
        while (true) {
            const Eigen::Index q = active_count_;
            const Scalar free_norm =
                reach < q ? Scalar(0) : projected_.segment(q, reach + 1 - q).norm();
            const bool dependent =
                free_norm <= options_.dependence_tolerance * projected_.head(reach + 1).norm();
            Eigen::Ref<vector> dual = dual_step_.head(q);
            dual = projected_.head(q);
            triangle_.topLeftCorner(q, q).template triangularView<Eigen::Upper>().solveInPlace(
                dual);

            // Partial step length: the first active inequality multiplier to reach zero.
            // Components of the dual direction within rounding of zero are zero; a constraint
            // the new one does not depend on must not block it.
            const Scalar negligible = static_cast<Scalar>(q) * epsilon *
                                      (q == 0 ? Scalar(0) : dual.cwiseAbs().maxCoeff());
            Scalar partial = std::numeric_limits<Scalar>::infinity();
            Eigen::Index blocking = -1;
            for (Eigen::Index position = 0; position < q; ++position) {
                if (is_equality(active_[static_cast<std::size_t>(position)]) ||
                    !(dual(position) > negligible)) {
                    continue;
                }
                const Scalar ratio = std::max(multipliers_(position), Scalar(0)) / dual(position);
                if (ratio < partial) {
                    partial = ratio;
                    blocking = position;
                }
            }

            const Scalar violation = normal_.dot(x_) - rhs;
            if (dependent) {
                if (is_equality(id) &&
                    -violation <= options_.feasibility_tolerance *
                                      residual_scale(row_norm, x_scale(), original_rhs)) {
                    return outcome::skipped;
                }
                // No primal direction can satisfy it; only a dual step that frees an active
                // constraint it depends on can. None: the constraints are inconsistent, if
                // the Farkas combination this implies checks out on the data itself.
                if (blocking < 0) {
                    return certified_infeasible(problem, rhs, dual) ? outcome::infeasible
                                                                    : outcome::numerical_failure;
                }
                if (iterations_ >= iteration_limit_) {
                    return outcome::iteration_limit;
                }
                multipliers_.head(q).noalias() -= partial * dual;
                multipliers_(q) += partial;
                drop(blocking);
                continue;
            }
            if (iterations_ >= iteration_limit_) {
                return outcome::iteration_limit;
            }
            // Rotating J2 so that its first column carries all of J2'n leaves the step
            // direction z = J2 J2'n as that column times one number: no product with J2.
            eliminate_below(q, reach);
            reach = q;
            const Scalar component = projected_(q);
            const Scalar full = -violation / (component * component);
            // A step that overflowed or vanished into NaN (G or the rows beyond the scalar's
            // range) would move x to inf or, as NaN compares false, drop no constraint at all.
            if (!std::isfinite(full) || !std::isfinite(component * component) ||
                !std::isfinite(violation)) {
                return outcome::numerical_failure;
            }
            const Scalar length = std::min(full, partial);
            x_ += (length * component) * basis_.col(q);
            multipliers_.head(q).noalias() -= length * dual;
            multipliers_(q) += length;
            if (full <= partial) {
                append(id);
                return outcome::added;
            }
            drop(blocking);
        }
    }

    /// Whether the constraints are inconsistent by the certificate the dependent case implies:
    /// the new normal n = N d with d = `dual` (its coefficients on the active normals), no
    /// active inequality with d > 0, so y = (1, -d) combines the constraints n'x >= b0 into
    /// 0 = y'(normals) x >= y'b = b0 - d'b_active. That is a contradiction when b0 - d'b_active
    /// is positive beyond rounding, checked on the problem's own rows and right-hand sides,
    /// and with the combination of normals vanishing to rounding. (normal_ holds n.)
    bool certified_infeasible(const problem_type& problem, Scalar rhs,
                              const Eigen::Ref<const vector>& dual) {
        const Scalar epsilon = std::numeric_limits<Scalar>::epsilon();
        scratch_ = normal_;
        Scalar gap = rhs;
        Scalar gap_scale = std::abs(rhs);
        Scalar normal_scale = normal_.norm();
        for (Eigen::Index position = 0; position < active_count_; ++position) {
            const Scalar active_rhs = active_constraint(problem, position, projected_);
            scratch_ -= dual(position) * projected_;
            gap -= dual(position) * active_rhs;
            gap_scale += std::abs(dual(position) * active_rhs);
            normal_scale += std::abs(dual(position)) * projected_.norm();
        }
        // projected_ is overwritten: the constraint is not added, so J'n is not needed again.
        const Scalar combination = scratch_.norm();
        return std::isfinite(gap) && std::isfinite(normal_scale) &&
               combination <= Scalar(1000) * epsilon * normal_scale &&
               gap > options_.feasibility_tolerance * gap_scale + combination * x_scale();
    }

    /// Rotates columns q..reach of J, from the bottom up, so that J'n is zero below q. The
    /// rotation at row k takes (d_k-1, ||d_k..reach||) to (||d_k-1..reach||, 0), so all the
    /// norms come from one running sum of squares (scaled by the largest entry, which keeps it
    /// from overflowing) and their square roots and reciprocals do not wait on one another,
    /// as they would when each rotation is made from the previous one's result.
    void eliminate_below(Eigen::Index q, Eigen::Index reach) {
        if (reach <= q) {
            return;
        }
        const Scalar largest = projected_.segment(q, reach + 1 - q).cwiseAbs().maxCoeff();
        const Scalar inverse_largest = Scalar(1) / largest;
        // Trailing entries that are zero (or vanish when squared) need no rotation, and
        // leaving them out keeps every running norm below positive.
        while (reach > q) {
            const Scalar scaled = projected_(reach) * inverse_largest;
            if (scaled * scaled != 0) {
                break;
            }
            projected_(reach) = 0;
            --reach;
        }
        const Eigen::Index count = reach - q;
        if (count == 0) {
            return;
        }
        Scalar running = 0;
        for (Eigen::Index row = reach; row >= q; --row) {
            const Scalar scaled = projected_(row) * inverse_largest;
            running += scaled * scaled;
            scratch_(row) = running;
        }
        scratch_.segment(q, count + 1) = scratch_.segment(q, count + 1).cwiseSqrt();
        // The rotation at row k: c = d_k-1 / norm_k-1, s = norm_k / norm_k-1, where the
        // norm at the bottom row is the signed entry itself.
        sines_.segment(q + 1, count) = scratch_.segment(q, count).cwiseInverse();
        cosines_.segment(q + 1, count) = (projected_.segment(q, count) * inverse_largest)
                                             .cwiseProduct(sines_.segment(q + 1, count));
        projected_(q) = largest * scratch_(q);
        scratch_(reach) = projected_(reach) * inverse_largest;
        sines_.segment(q + 1, count) =
            scratch_.segment(q + 1, count).cwiseProduct(sines_.segment(q + 1, count));
        projected_.segment(q + 1, count).setZero();
        rotate_columns_upward(basis_.data(), n_, n_, q, reach, cosines_.data(), sines_.data());
    }

    /// The new constraint's column of R is what remains of J'n once it is zero below q.
    void append(Eigen::Index id) {
        const Eigen::Index q = active_count_;
        triangle_.col(q).head(q + 1) = projected_.head(q + 1);
        active_[static_cast<std::size_t>(q)] = id;
        if (!is_equality(id)) {
            inequality_active_[static_cast<std::size_t>(id - equalities_)] = 1;
        }
        ++active_count_;
        ++iterations_;
    }

    /// Removes the active constraint at `position`: its column leaves R, which leaves R upper
    /// Hessenberg from there on; rotations of row pairs restore it, and the same rotations of
    /// J's column pairs keep J'N = [R; 0] (and J'n of the constraint being added, a column
    /// beside R). The multiplier of that constraint sits just past the active ones and moves
    /// down with them.
    void drop(Eigen::Index position) {
        const Eigen::Index q = active_count_;
        const Eigen::Index id = active_[static_cast<std::size_t>(position)];
        if (!is_equality(id)) {
            inequality_active_[static_cast<std::size_t>(id - equalities_)] = 0;
        }
        for (Eigen::Index column = position; column + 1 < q; ++column) {
            triangle_.col(column).head(column + 2) = triangle_.col(column + 1).head(column + 2);
        }
        for (Eigen::Index column = position; column + 1 < q; ++column) {
            Scalar& diagonal = triangle_(column, column);
            const givens_rotation<Scalar> rotation =
                givens_rotation<Scalar>::zeroing(diagonal, triangle_(column + 1, column), diagonal);
            triangle_(column + 1, column) = 0;
            for (Eigen::Index right = column + 1; right + 1 < q; ++right) {
                rotation.apply(triangle_(column, right), triangle_(column + 1, right));
            }
            rotation.apply(projected_(column), projected_(column + 1));
            cosines_(column) = rotation.c;
            sines_(column) = rotation.s;
        }
        rotate_columns_downward(basis_.data(), n_, n_, position, q - 1, cosines_.data(),
                                sines_.data());
        for (Eigen::Index at = position; at + 1 < q; ++at) {
            active_[static_cast<std::size_t>(at)] = active_[static_cast<std::size_t>(at) + 1];
        }
        for (Eigen::Index at = position; at < q; ++at) {
            multipliers_(at) = multipliers_(at + 1);
        }
        --active_count_;
        ++iterations_;
    }

    /// The last check of an optimal answer, on what is reported: dual feasibility (no
    /// inequality multiplier below 0 by more than sqrt(eps) of |G x| + |g|, per unit of its
    /// row), stationarity, r = G x + g + A_e' u_e + A_i' u_i = 0 with u_i clamped to >= 0, up
    /// to sqrt(eps) of |G x| + |g|, and a bound on the distance to the optimum up to sqrt(eps)
    /// of the objective's size. Rounding can leave an iterate feasible while its multipliers no
    /// longer describe it, or give nearly parallel rows multipliers of 1e13 that turn a
    /// rounding-level slack into a real gap; that x is not known to be the minimiser.
    ///
    /// The bound is weak duality: with u_i >= 0 (the reported ones, clamped), the dual
    /// function min_y L(y, u) = L(x, u) - r' G^-1 r / 2 is at most the optimum, so
    ///     f(x) - f* <= sum_i u_i |slack_i| + sum_e |u_e| |A_e x - b_e| + |L^-1 r|^2 / 2,
    /// L the Cholesky factor of G. A small residual r alone does not suffice: where G has a
    /// small eigenvalue, r' G^-1 r can be large. Reads the slacks final_check read.
    bool kkt_holds(const problem_type& problem, const result_type& result) {
        if (n_ == 0) {
            return true;
        }
        const Scalar tolerance = std::sqrt(std::numeric_limits<Scalar>::epsilon());
        scratch_.noalias() = problem.hessian.template selfadjointView<Eigen::Lower>() * result.x;
        const Scalar size = scratch_.template lpNorm<Eigen::Infinity>() +
                            problem.gradient.template lpNorm<Eigen::Infinity>();
        normal_ = scratch_ + problem.gradient;
        Scalar gap = 0;
        if (equalities_ > 0) {
            normal_.noalias() += problem.equality_matrix.transpose() * result.equality_multipliers;
            for (Eigen::Index row = 0; row < equalities_; ++row) {
                gap += std::abs(result.equality_multipliers(row)) *
                       std::abs(problem.equality_matrix.row(row).dot(result.x) -
                                problem.equality_rhs(row));
            }
        }
        Scalar most_negative = 0;
        for (Eigen::Index row = 0; row < inequalities_; ++row) {
            const Scalar multiplier = result.inequality_multipliers(row);
            if (multiplier > 0) {
                normal_.noalias() += multiplier * problem.inequality_matrix.row(row).transpose();
                gap += multiplier * std::abs(slack_(row));
            }
            most_negative = std::max(most_negative, -multiplier * inequality_norms_(row));
        }
        const Scalar residual = normal_.template lpNorm<Eigen::Infinity>();
        factor_.template triangularView<Eigen::Lower>().solveInPlace(normal_);
        gap += Scalar(0.5) * normal_.squaredNorm();
        const Scalar objective_size =
            Scalar(1) + std::abs(result.objective) + std::abs(problem.gradient.dot(result.x));
        return std::isfinite(residual) && std::isfinite(gap) && residual <= tolerance * size &&
               most_negative <= tolerance * size && gap <= tolerance * objective_size;
    }

    void write_result(const problem_type& problem, result_type& result) {
        result.x = x_;
        result.active_set.reserve(static_cast<std::size_t>(active_count_));
        for (Eigen::Index position = 0; position < active_count_; ++position) {
            const Eigen::Index id = active_[static_cast<std::size_t>(position)];
            if (is_equality(id)) {
                // n = -sign a, so G x + g = n u reads G x + g + a (sign u) = 0.
                result.equality_multipliers(id) =
                    equality_sign_[static_cast<std::size_t>(id)] * multipliers_(position);
            } else {
                // As computed, not clamped: the ratio test keeps them >= 0 up to the rounding
                // of the updates, and kkt_holds and kkt_residuals must see when it did not.
                result.inequality_multipliers(id - equalities_) = multipliers_(position);
                result.active_set.push_back(id - equalities_);
            }
        }
        std::sort(result.active_set.begin(), result.active_set.end());
        // x'Gx from the lower triangle: the diagonal once, the strict lower part twice.
        scratch_.noalias() = problem.hessian.template triangularView<Eigen::StrictlyLower>() * x_;
        const Scalar curvature = Scalar(2) * x_.dot(scratch_) +
                                 (problem.hessian.diagonal().array() * x_.array().square()).sum();
        result.objective = Scalar(0.5) * curvature + problem.gradient.dot(x_);
        result.iterations = iterations_;
    }

    options options_{};
    Eigen::Index n_ = 0;
    Eigen::Index equalities_ = 0;
    Eigen::Index inequalities_ = 0;
    Eigen::Index active_count_ = 0;
    std::size_t iterations_ = 0;
    std::size_t iteration_limit_ = 0;

    matrix factor_;   // L, lower triangle
    matrix basis_;    // J
    matrix triangle_; // R, upper triangle of its top-left q x q block
    vector x_;
    vector normal_;           // n of the constraint being added
    vector projected_;        // J'n
    vector scratch_;          // J'g (start), running norms (eliminate_below), G x (objective)
    vector dual_step_;        // R^-1 J1'n: how the active multipliers change per unit step
    vector multipliers_;      // u of the active constraints, then that of the one being added
    vector cosines_;          // Givens rotations applied to J: rotation k acts on a column pair
    vector sines_;            // next to column k
    vector slack_;            // A_i x - b_i
    vector equality_norms_;   // ||row||_2 of A_e
    vector inequality_norms_; // ||row||_2 of A_i
    std::vector<Eigen::Index> active_;
    std::vector<unsigned char> inequality_active_;
    std::vector<Scalar> equality_sign_;
};

} // namespace tempo
