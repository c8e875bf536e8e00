// Seeded synthetic demonstrations of a synthetic_task: each picks a task mode by weight and
// realises every relation of that mode exactly, with action lengths that follow their
// distributions as closely as the relations allow. The same model, count, seed and options
// always give the same demonstrations; no standard-library distribution is used, so they do
// not depend on the standard library (only on the last bits of log and cos). This header
// must never return a demonstration that breaks its mode's relations.
//
// How a demonstration is made. A mode's atomic network fixes the order of all 2n endpoints
// (endpoint_order: equal endpoints share a rank, ranks are strictly ordered). The unknowns are
// the m - 1 gaps between consecutive ranks; every gap is at least a margin (the slack
// minimum), so ranks are strictly increasing, and endpoints of one rank are one number, so
// equal endpoints are bit-identical: relation_of(a, b, tolerance) returns the mode's relation
// for every tolerance below the margin, 0 included. Within that polyhedron the gaps are the
// solution of a small strictly convex QP (the library's dual active-set solver):
//     minimise  sum_i (length_i - L_i)^2 / s_i^2  +  kappa w sum_k (gap_k - G_k)^2
//     subject to gap_k >= margin, length_i >= the minimum of action i's duration,
// where length_i is the sum of the gaps action i spans, L_i a length drawn from the action's
// truncated normal (s_i its deviation, at least 0.01 s), G_k a gap drawn from the slack
// distribution, w the smallest length weight min_i 1 / s_i^2 and kappa = 1e-3. Gaps no action
// spans (idle time) take their drawn value. Gaps inside actions are split by the kappa term,
// which is there to make the QP strictly convex: it moves a length by at most about kappa
// times its distance from the drawn gap, so an action whose length the relations leave free
// keeps its drawn length up to that. Where relations tie lengths together (=, s, d, ...) or a
// draw cannot be realised (a "during" action drawn longer than its container), the precision
// weights 1 / s_i^2 decide which action yields. The demonstration is then shifted so that its
// first event is at a drawn start offset.
//
// A mode may perform some actions only sometimes (task_mode::performed): the relations among
// the performed ones hold as stated. Noise (generation_options) comes last and is outside the
// mode: a skipped action, a repeated one appended after its hand's last action, the hands
// swapped; labelled_demonstrations says which demonstration carries which.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/core/random.hpp"
#include "tempo/qp/dual_active_set.hpp"
#include "tempo/qp/problem.hpp"
#include "tempo/qp/qp_concepts.hpp"
#include "tempo/synth/task_model.hpp"
#include "tempo/task/demonstration.hpp"

namespace tempo {

struct generation_options {
    /// When set, every time is a whole number of frames (k / frames_per_second), as in
    /// recorded data. The margin between distinct event times is then raised to at least 2.5
    /// frames, so the mode's relations still hold exactly, and also with a tolerance of one
    /// frame; lengths may then differ from the QP's by up to one frame.
    std::optional<double> frames_per_second;
    /// Noise, each in [0, 1]: the share of demonstrations that skip one action (any of the
    /// performed ones, if there are two or more), that repeat one (a copy of one of a hand's
    /// actions other than its last, appended after that hand's last action), and that are
    /// recorded with the hands swapped. With a share of 0 nothing is drawn for it, so the
    /// demonstrations without noise are those of earlier versions.
    double missing_share = 0.0;
    double extra_share = 0.0;
    double mirrored_share = 0.0;
};

/// The noise of one generated demonstration: an action skipped, an action repeated, the hands
/// swapped.
struct demonstration_noise {
    bool missing = false;
    bool extra = false;
    bool mirrored = false;
};

/// Demonstrations with the index (into model.modes()) of the mode each one realises, and the
/// noise each one carries.
struct labelled_demonstrations {
    task_demonstrations demonstrations;
    std::vector<std::size_t> modes;
    std::vector<demonstration_noise> noise;
};

namespace detail {

/// Rejection keeps the shape of the normal above the minimum; the model guarantees
/// minimum <= mean, so each draw is accepted with probability at least one half.
[[nodiscard]] inline double sample(const truncated_normal& distribution, random_engine& engine) {
    for (;;) {
        const double value =
            distribution.mean + distribution.standard_deviation * standard_normal(engine);
        if (value >= distribution.minimum) {
            return value;
        }
    }
}

[[nodiscard]] inline std::size_t pick_mode(const synthetic_task& model, random_engine& engine) {
    double total = 0.0;
    for (const task_mode& mode : model.modes()) {
        total += mode.weight;
    }
    double remaining = uniform_unit(engine) * total;
    for (std::size_t mode = 0; mode + 1 < model.modes().size(); ++mode) {
        remaining -= model.modes()[mode].weight;
        if (remaining < 0.0) {
            return mode;
        }
    }
    return model.modes().size() - 1;
}

/// Per mode: which gaps each action spans (row i, column k is 1 when action i covers the gap
/// between ranks k and k + 1).
[[nodiscard]] inline Eigen::MatrixXd span_matrix(const endpoint_order& order) {
    const Eigen::Index actions = static_cast<Eigen::Index>(order.start_rank.size());
    const Eigen::Index gaps = static_cast<Eigen::Index>(order.distinct_times) - 1;
    Eigen::MatrixXd spans = Eigen::MatrixXd::Zero(actions, gaps);
    for (Eigen::Index i = 0; i < actions; ++i) {
        const std::size_t at = static_cast<std::size_t>(i);
        for (std::size_t k = order.start_rank[at]; k < order.end_rank[at]; ++k) {
            spans(i, static_cast<Eigen::Index>(k)) = 1.0;
        }
    }
    return spans;
}

template <qp_solver Solver>
class demonstration_builder {
public:
    demonstration_builder(const synthetic_task& model, const generation_options& options)
        : model_(model), options_(options), frames_per_second_(options.frames_per_second) {
        margin_ = model.timing().slack.minimum;
        if (frames_per_second_) {
            margin_ = std::max(margin_, 2.5 / *frames_per_second_);
        }
        for (std::size_t mode = 0; mode < model.modes().size(); ++mode) {
            spans_.push_back(span_matrix(model.order(mode)));
        }
        double smallest_weight = std::numeric_limits<double>::infinity();
        for (const synthetic_action& act : model.actions()) {
            smallest_weight = std::min(smallest_weight, length_weight(act.duration));
        }
        gap_weight_ = kappa * smallest_weight;
    }

    struct built {
        demonstration demo;
        std::size_t mode = 0;
        demonstration_noise noise;
    };

    /// Demonstration `index` of the sequence that `seed` starts, the mode it realises and its
    /// noise.
    [[nodiscard]] built build(std::uint64_t seed, std::size_t index) {
        random_engine engine(item_seed(seed, index));
        const std::size_t mode = pick_mode(model_, engine);
        const std::vector<double> rank_times = sample_rank_times(mode, engine);
        const endpoint_order& order = model_.order(mode);
        const task_mode& chosen = model_.modes()[mode];
        std::vector<bool> performed(model_.actions().size(), true);
        for (std::size_t i = 0; i < performed.size(); ++i) {
            const double probability = chosen.performs(i);
            if (probability < 1.0) {
                performed[i] = probability > 0.0 && uniform_unit(engine) < probability;
            }
        }

        demonstration demo;
        demo.name = model_.name() + "/synthetic_" + std::to_string(index);
        std::vector<std::size_t> by_start(model_.actions().size());
        for (std::size_t i = 0; i < by_start.size(); ++i) {
            by_start[i] = i;
        }
        std::sort(by_start.begin(), by_start.end(), [&](std::size_t a, std::size_t b) {
            return order.start_rank[a] < order.start_rank[b];
        });
        for (const std::size_t i : by_start) {
            if (!performed[i]) {
                continue;
            }
            const synthetic_action& act = model_.actions()[i];
            demo.of(act.performer)
                .push_back(
                    {act.what, {rank_times[order.start_rank[i]], rank_times[order.end_rank[i]]}});
        }
        const demonstration_noise noise = add_noise(demo, engine);
        return {std::move(demo), mode, noise};
    }

private:
    /// Draws each kind of noise whose share is positive, in the order of generation_options.
    [[nodiscard]] demonstration_noise add_noise(demonstration& demo, random_engine& engine) const {
        demonstration_noise noise;
        if (options_.missing_share > 0.0 && uniform_unit(engine) < options_.missing_share &&
            demo.size() >= 2) {
            std::size_t skipped = static_cast<std::size_t>(uniform_below(engine, demo.size()));
            std::vector<timed_action>& left = demo.left;
            std::vector<timed_action>& actions = skipped < left.size() ? left : demo.right;
            skipped = skipped < left.size() ? skipped : skipped - left.size();
            actions.erase(actions.begin() + static_cast<std::ptrdiff_t>(skipped));
            noise.missing = true;
        }
        if (options_.extra_share > 0.0 && uniform_unit(engine) < options_.extra_share) {
            const hand chosen = uniform_below(engine, 2) == 0 ? hand::left : hand::right;
            std::vector<timed_action>& actions = demo.of(chosen);
            if (!actions.empty()) {
                const std::size_t copied =
                    actions.size() == 1
                        ? 0
                        : static_cast<std::size_t>(uniform_below(engine, actions.size() - 1));
                const timed_action copy = actions[copied];
                double start = actions.back().time.end + margin_;
                double end = start + (copy.time.end - copy.time.start);
                if (frames_per_second_) {
                    start = std::round(start * *frames_per_second_) / *frames_per_second_;
                    end = std::round(end * *frames_per_second_) / *frames_per_second_;
                }
                actions.push_back({copy.what, {start, end}});
                noise.extra = true;
            }
        }
        if (options_.mirrored_share > 0.0 && uniform_unit(engine) < options_.mirrored_share) {
            std::swap(demo.left, demo.right);
            noise.mirrored = true;
        }
        return noise;
    }

    static constexpr double kappa = 1e-3;
    static constexpr double smallest_deviation = 0.01;

    [[nodiscard]] static double length_weight(const truncated_normal& duration) {
        const double deviation = std::max(duration.standard_deviation, smallest_deviation);
        return 1.0 / (deviation * deviation);
    }

    [[nodiscard]] std::vector<double> sample_rank_times(std::size_t mode, random_engine& engine) {
        const std::vector<synthetic_action>& actions = model_.actions();
        const Eigen::MatrixXd& spans = spans_[mode];
        const Eigen::Index action_count = spans.rows();
        const Eigen::Index gap_count = spans.cols();

        Eigen::VectorXd target_lengths(action_count);
        Eigen::VectorXd length_weights(action_count);
        for (Eigen::Index i = 0; i < action_count; ++i) {
            const truncated_normal& duration = actions[static_cast<std::size_t>(i)].duration;
            target_lengths(i) = sample(duration, engine);
            length_weights(i) = length_weight(duration);
        }
        const truncated_normal& slack = model_.timing().slack;
        Eigen::VectorXd target_gaps(gap_count);
        for (Eigen::Index k = 0; k < gap_count; ++k) {
            target_gaps(k) = sample(slack, engine);
        }
        const double start = sample(model_.timing().start_offset, engine);

        qp_problem<double> problem;
        problem.hessian = spans.transpose() * length_weights.asDiagonal() * spans;
        problem.hessian.diagonal().array() += gap_weight_;
        problem.gradient = -(spans.transpose() * length_weights.cwiseProduct(target_lengths) +
                             gap_weight_ * target_gaps);
        problem.inequality_matrix.resize(gap_count + action_count, gap_count);
        problem.inequality_matrix.topRows(gap_count) =
            -Eigen::MatrixXd::Identity(gap_count, gap_count);
        problem.inequality_matrix.bottomRows(action_count) = -spans;
        problem.inequality_rhs.resize(gap_count + action_count);
        problem.inequality_rhs.head(gap_count).setConstant(-margin_);
        for (Eigen::Index i = 0; i < action_count; ++i) {
            problem.inequality_rhs(gap_count + i) =
                -actions[static_cast<std::size_t>(i)].duration.minimum;
        }
        const qp_result<double> result = solver_.solve(problem);
        if (!result.optimal()) {
            throw error("generate_demonstrations: synthetic task \"" + model_.name() +
                        "\", mode \"" + model_.modes()[mode].name + "\": the timing QP ended " +
                        std::string(to_string(result.status)));
        }

        std::vector<double> times(static_cast<std::size_t>(gap_count) + 1);
        times[0] = start;
        for (Eigen::Index k = 0; k < gap_count; ++k) {
            // The solver meets the margin up to its feasibility tolerance; exactness needs it
            // met to the last bit.
            const std::size_t at = static_cast<std::size_t>(k);
            times[at + 1] = times[at] + std::max(result.x(k), margin_);
        }
        if (frames_per_second_) {
            for (double& time : times) {
                time = std::round(time * *frames_per_second_) / *frames_per_second_;
            }
        }
        return times;
    }

    const synthetic_task& model_;
    generation_options options_;
    std::optional<double> frames_per_second_;
    double margin_ = 0.0;
    double gap_weight_ = 0.0;
    std::vector<Eigen::MatrixXd> spans_;
    Solver solver_;
};

inline void check_generation(std::size_t count, const generation_options& options) {
    if (count == 0) {
        throw input_error("generate_demonstrations: count = 0; ask for at least one "
                          "demonstration");
    }
    if (options.frames_per_second &&
        !(std::isfinite(*options.frames_per_second) && *options.frames_per_second > 0.0)) {
        throw input_error("generate_demonstrations: frames_per_second = " +
                          format_number(*options.frames_per_second) +
                          " must be positive and finite");
    }
    const auto check_share = [](double share, const char* name) {
        if (!(share >= 0.0 && share <= 1.0)) {
            throw input_error(std::string("generate_demonstrations: ") + name + " = " +
                              format_number(share) + " is not a share in [0, 1]");
        }
    };
    check_share(options.missing_share, "missing_share");
    check_share(options.extra_share, "extra_share");
    check_share(options.mirrored_share, "mirrored_share");
}

} // namespace detail

/// `count` demonstrations of `model` and the mode each realises. Demonstration d depends only
/// on (model, seed, d, options), so a longer run extends a shorter one. Raises input_error for
/// count 0 or a frame rate that is not positive and finite. `Solver` solves the gap QPs.
template <qp_solver Solver = dual_active_set_solver<double>>
[[nodiscard]] labelled_demonstrations generate_labelled_demonstrations(
    const synthetic_task& model, std::size_t count, std::uint64_t seed,
    const generation_options& options = {}) {
    detail::check_generation(count, options);
    detail::demonstration_builder<Solver> builder(model, options);
    labelled_demonstrations generated;
    generated.demonstrations.name = model.name();
    for (std::size_t index = 0; index < count; ++index) {
        auto made = builder.build(seed, index);
        generated.demonstrations.demonstrations.push_back(std::move(made.demo));
        generated.modes.push_back(made.mode);
        generated.noise.push_back(made.noise);
    }
    return generated;
}

/// generate_labelled_demonstrations without the modes.
template <qp_solver Solver = dual_active_set_solver<double>>
[[nodiscard]] task_demonstrations generate_demonstrations(const synthetic_task& model,
                                                          std::size_t count, std::uint64_t seed,
                                                          const generation_options& options = {}) {
    return generate_labelled_demonstrations<Solver>(model, count, seed, options).demonstrations;
}

} // namespace tempo
