// Ranked enumeration: complete assignments one at a time, in exact descending score order
// (ties by the smaller relation sequence in pair order), computed lazily: the best k by branch
// and bound with the triangle bound (best_assignments), k doubled whenever the assignments
// returned so far use them all up. The best 2k extend the best k (the order is total), so
// nothing returned is ever revised. Asking for the m-th assignment costs one best-k search
// for the first power-of-two batch of at least m, plus the smaller ones before it: the
// triangle bound's pruning makes that far cheaper than a best-first frontier ordered by the
// per-pair bound, which explodes on ten actions, and memory is the batch, O(k · pairs). For
// every assignment at once, rank_all_assignments is faster.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "tempo/allen/algebra_concepts.hpp"
#include "tempo/allen/assignment_problem.hpp"
#include "tempo/search/assignment.hpp"
#include "tempo/search/assignment_search.hpp"
#include "tempo/search/search_concepts.hpp"
#include "tempo/search/search_options.hpp"

namespace tempo {

struct ranked_options {
    /// Each batch's budget (a batch that stops early ends the enumeration: what it found
    /// would not be exact).
    search_options search;
    /// The size of the first batch.
    std::size_t first_batch = 16;
    /// Assignments held at most: when the next batch would be larger, the enumeration stops
    /// with search_stop::memory_limit (every assignment returned before is exact).
    std::size_t max_batch = 1'000'000;
};

template <qualitative_algebra Algebra, relation_scorer<Algebra> Scorer,
          propagation_policy<Algebra> Propagation = propagation::forward_checking>
class ranked_assignments {
public:
    ranked_assignments(const assignment_problem<Algebra>& problem, const Scorer& scorer,
                       ranked_options options = {})
        : problem_(&problem), scorer_(&scorer), options_(std::move(options)) {}

    /// The next assignment in rank order, or nothing when there are no more (or the
    /// enumeration stopped: see report()).
    std::optional<scored_assignment<Algebra>> next() {
        while (returned_ == batch_.size()) {
            if (finished_) {
                return std::nullopt;
            }
            search_next_batch();
        }
        ++report_.solutions;
        return batch_[returned_++];
    }

    /// What the enumeration has done so far: nodes and conflicts summed over its batches;
    /// stop is `completed` once next() ran dry, else why it stopped.
    [[nodiscard]] const search_report& report() const noexcept { return report_; }

private:
    void search_next_batch() {
        const std::size_t size = batch_size_ == 0 ? options_.first_batch : 2 * batch_size_;
        if (size == 0 || size > options_.max_batch) {
            finish(search_stop::memory_limit);
            return;
        }
        best_assignments_result<Algebra> best =
            best_assignments<Propagation>(*problem_, *scorer_, size, options_.search);
        report_.nodes += best.report.nodes;
        report_.conflicts += best.report.conflicts;
        if (!best.report.complete()) {
            finish(best.report.stop);
            return;
        }
        batch_size_ = size;
        if (best.assignments.size() < size) {
            finish(search_stop::completed); // this batch holds every assignment there is
        }
        batch_ = std::move(best.assignments);
    }

    void finish(search_stop why) {
        finished_ = true;
        report_.stop = why;
    }

    const assignment_problem<Algebra>* problem_;
    const Scorer* scorer_;
    ranked_options options_;
    std::vector<scored_assignment<Algebra>> batch_; ///< the best batch_size_, best first
    std::size_t batch_size_ = 0;
    std::size_t returned_ = 0;
    bool finished_ = false;
    search_report report_;
};

} // namespace tempo
