// Budgets, progress and the report every search returns. A search stops at a node limit, a
// time limit or a stop request, and then says so: its results are partial, never silently
// truncated. Progress is reported at a bounded rate so a command line can draw a bar.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <ostream>
#include <stop_token>
#include <string_view>

namespace tempo {

/// Why a search ended.
enum class search_stop {
    completed,    ///< the whole space was explored: the results are exact and complete
    node_limit,   ///< search_options::node_limit was reached
    time_limit,   ///< search_options::time_limit was reached
    stop_request, ///< the stop token was triggered
    memory_limit, ///< ranked enumeration reached its largest batch (see ranked_options)
};

[[nodiscard]] constexpr std::string_view to_string(search_stop stop) noexcept {
    switch (stop) {
    case search_stop::completed: return "completed";
    case search_stop::node_limit: return "node limit";
    case search_stop::time_limit: return "time limit";
    case search_stop::stop_request: return "stop request";
    case search_stop::memory_limit: return "memory limit";
    }
    return "?";
}
inline std::ostream& operator<<(std::ostream& out, search_stop stop) {
    return out << to_string(stop);
}

/// A snapshot of a running search.
struct search_progress {
    std::size_t nodes = 0;
    std::size_t solutions = 0;
    /// The best score found so far (-inf before the first solution, or when not scoring).
    double best_score = -std::numeric_limits<double>::infinity();
    /// Open decisions: the depth of the search, or the frontier of ranked enumeration.
    std::size_t open_frontier = 0;
    double elapsed_seconds = 0.0;
};

struct search_options {
    /// Decisions at most; 0 for no limit.
    std::size_t node_limit = 0;
    /// Wall-clock time at most; zero for no limit.
    std::chrono::duration<double> time_limit{0.0};
    std::stop_token stop;
    /// Called with a snapshot at most once per progress_interval (and not at all when empty).
    std::function<void(const search_progress&)> progress;
    std::chrono::duration<double> progress_interval{0.1};
};

/// What a search did.
struct search_report {
    search_stop stop = search_stop::completed;
    std::size_t nodes = 0;
    std::size_t solutions = 0;
    std::size_t conflicts = 0;

    /// True when the search explored everything: its results are exact and complete.
    [[nodiscard]] bool complete() const noexcept { return stop == search_stop::completed; }
};

namespace detail {

/// Checks budgets cheaply: the clock and the stop token are read once per stride of nodes,
/// and the stride adapts so that the checks come about once a millisecond whether a node
/// costs nanoseconds (counting) or milliseconds (best k with the triangle bound).
class search_budget {
public:
    explicit search_budget(const search_options& options)
        : options_(&options), start_(std::chrono::steady_clock::now()), last_report_(start_) {}

    /// Counts a node; returns the reason to stop, if any. `snapshot()` makes the progress
    /// report; it is called only on the rare nodes that check the clock, because building
    /// a report on every node would cost more than the node itself.
    template <class Snapshot>
    [[nodiscard]] bool exhausted(search_stop& why, const Snapshot& snapshot) {
        ++nodes_;
        if (options_->node_limit != 0 && nodes_ > options_->node_limit) {
            why = search_stop::node_limit;
            return true;
        }
        if (--countdown_ != 0) {
            return false;
        }
        return check_slow(snapshot(), why);
    }

    [[nodiscard]] std::size_t nodes() const noexcept { return nodes_; }

    [[nodiscard]] double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    [[nodiscard]] bool check_slow(search_progress snapshot, search_stop& why) {
        if (options_->stop.stop_requested()) {
            why = search_stop::stop_request;
            return true;
        }
        const auto now = std::chrono::steady_clock::now();
        const auto since_check = now - last_check_;
        last_check_ = now;
        if (since_check < std::chrono::microseconds(500) && stride_ < max_stride) {
            stride_ *= 2;
        } else if (since_check > std::chrono::milliseconds(2) && stride_ > 1) {
            stride_ /= 2;
        }
        countdown_ = stride_;
        if (options_->time_limit.count() > 0.0 && now - start_ >= options_->time_limit) {
            why = search_stop::time_limit;
            return true;
        }
        if (options_->progress && now - last_report_ >= options_->progress_interval) {
            last_report_ = now;
            snapshot.nodes = nodes_;
            snapshot.elapsed_seconds = std::chrono::duration<double>(now - start_).count();
            options_->progress(snapshot);
        }
        return false;
    }

    const search_options* options_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_report_;
    std::chrono::steady_clock::time_point last_check_ = start_;
    static constexpr std::size_t max_stride = 4096;
    std::size_t stride_ = 1;
    std::size_t countdown_ = 1;
    std::size_t nodes_ = 0;
};

} // namespace detail

} // namespace tempo
