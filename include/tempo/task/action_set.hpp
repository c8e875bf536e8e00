// Action identity across demonstrations (DESIGN.md §3): which action of one demonstration is
// "the same" action as which action of another. The identity is a policy: a key from hand,
// action and occurrence, or a key for every action from all demonstrations at once (a
// sequence identity, e.g. an alignment); action_set applies it to a task, keeps the actions that
// enough demonstrations contain, reports the ones it leaves out, and records when each kept action
// happened in each demonstration. It must never drop an action without reporting it, nor
// depend on anything but the demonstrations' order and content (no hashing, no addresses).
#pragma once

#include <algorithm>
#include <cmath>
#include <compare>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

/// An identity policy that keys one action at a time: `identity(performer, what, occurrence)`
/// is the key under which an action is matched across demonstrations. Keys are ordered (they
/// index a std::map), so the result never depends on hashing. The occurrence passed is counted
/// by action_set: the number of earlier actions of the same demonstration whose key at
/// occurrence 0 equals this action's key at occurrence 0, so a policy that ignores the hand
/// counts occurrences across both hands.
template <class Identity>
concept action_key_identity =
    std::copy_constructible<Identity> &&
    std::invocable<const Identity&, hand, const action&, std::size_t> &&
    std::totally_ordered<std::remove_cvref_t<
        std::invoke_result_t<const Identity&, hand, const action&, std::size_t>>> &&
    std::copyable<std::remove_cvref_t<
        std::invoke_result_t<const Identity&, hand, const action&, std::size_t>>>;

/// The key a sequence identity gives one action, and which appearance of its (hand, action)
/// that key stands for (what labels number, as " #2").
template <class Key>
struct keyed_action {
    Key key;
    std::size_t occurrence = 0;
};

/// The keys of one demonstration's actions, per hand in position order.
template <class Key>
struct demonstration_keys {
    std::vector<keyed_action<Key>> left;
    std::vector<keyed_action<Key>> right;

    [[nodiscard]] const std::vector<keyed_action<Key>>& of(hand h) const noexcept {
        return h == hand::left ? left : right;
    }
    [[nodiscard]] std::vector<keyed_action<Key>>& of(hand h) noexcept {
        return h == hand::left ? left : right;
    }
};

/// An identity policy that keys every action of a task at once, from all its demonstrations:
/// `identity.keys(task)` holds one demonstration_keys per demonstration, one key per action.
/// Such a policy can match "the same step" across demonstrations that insert or skip others
/// (task/correspondence.hpp aligns them); a per-action policy only sees occurrence counts.
template <class Identity>
concept sequence_identity =
    std::copy_constructible<Identity> && requires { typename Identity::key_type; } &&
    std::totally_ordered<typename Identity::key_type> &&
    std::copyable<typename Identity::key_type> &&
    requires(const Identity& identity, const task_demonstrations& task) {
        {
            identity.keys(task)
        } -> std::same_as<std::vector<demonstration_keys<typename Identity::key_type>>>;
    };

/// Either kind of identity policy; action_set applies both.
template <class Identity>
concept action_identity = action_key_identity<Identity> || sequence_identity<Identity>;

namespace detail {

template <class Identity>
struct identity_key;

template <sequence_identity Identity>
struct identity_key<Identity> {
    using type = typename Identity::key_type;
};

template <action_key_identity Identity>
    requires(!sequence_identity<Identity>)
struct identity_key<Identity> {
    using type = std::remove_cvref_t<
        std::invoke_result_t<const Identity&, hand, const action&, std::size_t>>;
};

} // namespace detail

/// The key an identity policy gives an action.
template <action_identity Identity>
using action_key_t = typename detail::identity_key<Identity>::type;

/// (hand, verb, object, occurrence): the default identity of DESIGN.md §3.
struct hand_action_key {
    hand performer = hand::left;
    std::string verb;
    std::string object;
    std::size_t occurrence = 0;

    friend auto operator<=>(const hand_action_key&, const hand_action_key&) = default;
};

/// The default policy: the same verb on the same object by the same hand, counted per hand.
struct per_hand_identity {
    static constexpr std::string_view name = "occurrence";

    [[nodiscard]] hand_action_key operator()(hand performer, const action& what,
                                             std::size_t occurrence) const {
        return {performer, what.verb, what.object, occurrence};
    }
};

/// (verb, object, occurrence): an action either hand may perform.
struct action_key {
    std::string verb;
    std::string object;
    std::size_t occurrence = 0;

    friend auto operator<=>(const action_key&, const action_key&) = default;
};

/// Ignores the hand: "the second cut of the banana" is one action whichever hand does it, and
/// occurrences count over both hands in time order.
struct either_hand_identity {
    [[nodiscard]] action_key operator()(hand, const action& what, std::size_t occurrence) const {
        return {what.verb, what.object, occurrence};
    }
};

/// Where one kept action is in one demonstration.
struct action_occurrence {
    hand performer = hand::left;
    /// Its index in the performer's sequence of that demonstration.
    std::size_t position = 0;
    interval time;
};

/// For each demonstration and each kept action, the action's occurrence, if the demonstration
/// contains it. Dense (demonstrations × actions): a task has tens of each, and every pair
/// statistic scans columns of it.
class occurrence_table {
public:
    occurrence_table() = default;
    occurrence_table(std::size_t demonstrations, std::size_t actions)
        : demonstrations_(demonstrations), actions_(actions), cells_(demonstrations * actions) {}

    [[nodiscard]] std::size_t demonstrations() const noexcept { return demonstrations_; }
    [[nodiscard]] std::size_t actions() const noexcept { return actions_; }

    /// Unchecked: demonstration < demonstrations(), action < actions().
    [[nodiscard]] const std::optional<action_occurrence>& operator()(
        std::size_t demonstration, std::size_t action) const noexcept {
        return cells_[demonstration * actions_ + action];
    }

    /// Like operator(), but raises input_error for indices out of range.
    [[nodiscard]] const std::optional<action_occurrence>& at(std::size_t demonstration,
                                                             std::size_t action) const {
        if (demonstration >= demonstrations_ || action >= actions_) {
            throw input_error("occurrence_table: (demonstration " + std::to_string(demonstration) +
                              ", action " + std::to_string(action) + ") is out of range (" +
                              std::to_string(demonstrations_) + " demonstrations, " +
                              std::to_string(actions_) + " actions)");
        }
        return (*this)(demonstration, action);
    }

    /// Records where `action` is in `demonstration` (unchecked, as operator()).
    void set(std::size_t demonstration, std::size_t action, const action_occurrence& where) {
        cells_[demonstration * actions_ + action] = where;
    }

private:
    std::size_t demonstrations_ = 0;
    std::size_t actions_ = 0;
    std::vector<std::optional<action_occurrence>> cells_;
};

/// The durations of `action` in the demonstrations of `among` that perform it, in the order
/// of `among` (unchecked, as occurrence_table::operator()): the one place that gathers what
/// the demonstrations show of an action's length.
[[nodiscard]] inline std::vector<double> durations_of(const occurrence_table& occurrences,
                                                      std::size_t action,
                                                      std::span<const std::size_t> among) {
    std::vector<double> durations;
    for (const std::size_t d : among) {
        if (const auto& seen = occurrences(d, action)) {
            durations.push_back(seen->time.length());
        }
    }
    return durations;
}

/// durations_of over every demonstration, in index order.
[[nodiscard]] inline std::vector<double> durations_of(const occurrence_table& occurrences,
                                                      std::size_t action) {
    std::vector<std::size_t> everyone(occurrences.demonstrations());
    std::iota(everyone.begin(), everyone.end(), std::size_t{0});
    return durations_of(occurrences, action, everyone);
}

/// One identified action: its key and how it first appeared.
template <class Key>
struct identified_action {
    Key key;
    /// The hand, action and occurrence of its first appearance; under a policy that ignores
    /// the hand (or the object) later appearances may differ.
    hand performer = hand::left;
    action what;
    std::size_t occurrence = 0;
    /// How many demonstrations contain it.
    std::size_t demonstrations = 0;
    /// True when every appearance is performed by `performer`.
    bool one_hand = true;
    /// For an action left out although enough demonstrations perform it: the index of the kept
    /// action that no demonstration performs together with it.
    std::optional<std::size_t> never_together_with;

    /// "left: grasp bowl", with " #2" for the third occurrence (occurrences count from 0).
    [[nodiscard]] std::string label() const {
        std::string text = std::string(to_string(performer)) + ": " + what.label();
        if (occurrence > 0) {
            text += " #" + std::to_string(occurrence);
        }
        return text;
    }
};

inline constexpr double default_kept_share = 0.5;

/// What action_set does with two frequent actions that no demonstration performs together
/// (alternatives, such as one step done by the left hand in some takes and by the right in
/// others): keep only the better supported one, so that a plan never schedules both, or keep
/// both (as a low kept share asks for when rare variants are wanted).
enum class alternatives : std::uint8_t { keep_better_supported, keep_all };

namespace detail {

/// How many of `demonstrations` a share asks for: at least one, compared with a relative slack
/// of 1e-9 so that a share of 0.1 of 30 demonstrations means 3.
inline std::size_t share_of(double share, std::size_t demonstrations) {
    const double needed = share * double(demonstrations) * (1.0 - 1e-9);
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(needed)));
}

inline void check_kept_share(double share, const std::string& name) {
    if (!(share > 0.0 && share <= 1.0)) {
        throw input_error(name + " = " + format_number(share) +
                          " is invalid: it must be in (0, 1] (the share of demonstrations an "
                          "action must appear in to be kept)");
    }
}

/// The actions of a demonstration in time order across both hands: by start, then left hand
/// first, then by position (within one hand starts strictly increase, so this is each hand's
/// own order).
struct timed_position {
    double start;
    hand performer;
    std::size_t position;
};

inline std::vector<timed_position> time_order(const demonstration& demo) {
    std::vector<timed_position> order;
    order.reserve(demo.size());
    for (const hand performer : both_hands) {
        const std::vector<timed_action>& actions = demo.of(performer);
        for (std::size_t position = 0; position < actions.size(); ++position) {
            order.push_back({actions[position].time.start, performer, position});
        }
    }
    std::stable_sort(
        order.begin(), order.end(), [](const timed_position& x, const timed_position& y) {
            return x.start < y.start || (x.start == y.start && x.performer < y.performer);
        });
    return order;
}

/// A sequence identity must key every action exactly once: one demonstration_keys per
/// demonstration, one key per action of each hand.
template <class Key>
void check_sequence_keys(const task_demonstrations& task,
                         const std::vector<demonstration_keys<Key>>& keys) {
    if (keys.size() != task.demonstrations.size()) {
        throw error("action_set: the identity policy keyed " + std::to_string(keys.size()) +
                    " demonstrations of " + std::to_string(task.demonstrations.size()));
    }
    for (std::size_t d = 0; d < keys.size(); ++d) {
        for (const hand h : both_hands) {
            const std::size_t actions = task.demonstrations[d].of(h).size();
            if (keys[d].of(h).size() != actions) {
                throw error("action_set: the identity policy keyed " +
                            std::to_string(keys[d].of(h).size()) + " actions of the " +
                            std::string(to_string(h)) + " hand of demonstration \"" +
                            task.demonstrations[d].name + "\", which has " +
                            std::to_string(actions));
            }
        }
    }
}

} // namespace detail

/// The key `identity` gives every action of `task`, per demonstration and hand in position
/// order: a sequence identity's keys (checked to key every action once), or for a per-action
/// identity its key of each action with the occurrence counted in time order, per key at
/// occurrence 0. The one place where either kind of policy becomes keys.
template <action_identity Identity>
[[nodiscard]] std::vector<demonstration_keys<action_key_t<Identity>>> identity_keys(
    const Identity& identity, const task_demonstrations& task) {
    using key_type = action_key_t<Identity>;
    if constexpr (sequence_identity<Identity>) {
        std::vector<demonstration_keys<key_type>> keys = identity.keys(task);
        detail::check_sequence_keys(task, keys);
        return keys;
    } else {
        std::vector<demonstration_keys<key_type>> keys(task.demonstrations.size());
        for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
            const demonstration& demo = task.demonstrations[d];
            std::map<key_type, std::size_t> seen_count;
            // time_order visits each hand's actions in position order, so appending keeps it.
            for (const detail::timed_position& at : detail::time_order(demo)) {
                const action& what = demo.of(at.performer)[at.position].what;
                std::size_t& occurrence = seen_count[identity(at.performer, what, 0)];
                keys[d]
                    .of(at.performer)
                    .push_back({identity(at.performer, what, occurrence), occurrence});
                ++occurrence;
            }
        }
        return keys;
    }
}

/// The actions of a task identified across its demonstrations by `Identity`, with the index
/// order every later stage uses: by first appearance (the first demonstration that contains
/// the action, then its start time, then left hand first). The order therefore follows the
/// task as demonstrated, and does not change when a policy renames keys.
///
/// An action is kept when at least kept_share of the demonstrations contain it (compared with
/// a relative slack of 1e-9 so that a share of 0.1 of 30 demonstrations means 3) and some
/// (unless `handling` is alternatives::keep_all) some demonstration performs it together with
/// every other kept action: of two alternatives that no demonstration performs together (the
/// cup lifted by the left hand in half of the takes and by the right in the other half), only
/// the better supported one is kept, so that a plan never holds both (ties by first
/// appearance). The others are listed in left_out(), in the
/// same order, with their counts and, for an alternative, the kept action it yields to.
template <action_identity Identity = per_hand_identity>
class action_set {
public:
    using key_type = action_key_t<Identity>;
    using entry = identified_action<key_type>;

    action_set() = default;

    /// Validates the task (tempo::validate) and kept_share ∈ (0, 1]; raises input_error when
    /// the policy gives two actions of one demonstration the same key (a policy must keep the
    /// occurrence in its key), naming the demonstration and both actions.
    explicit action_set(const task_demonstrations& task, double kept_share = default_kept_share,
                        Identity identity = {},
                        alternatives handling = alternatives::keep_better_supported)
        : kept_share_(kept_share), alternatives_(handling) {
        detail::check_kept_share(kept_share, "action_set: kept_share");
        validate(task);
        demonstrations_ = task.demonstrations.size();
        required_ = detail::share_of(kept_share, demonstrations_);
        identify(task, identity);
    }

    [[nodiscard]] std::size_t size() const noexcept { return kept_.size(); }
    [[nodiscard]] const std::vector<entry>& actions() const noexcept { return kept_; }
    /// Raises input_error for an index out of range.
    [[nodiscard]] const entry& operator[](std::size_t index) const {
        if (index >= kept_.size()) {
            throw input_error("action_set: action " + std::to_string(index) + " is out of range (" +
                              std::to_string(kept_.size()) + " kept actions)");
        }
        return kept_[index];
    }

    /// The actions seen in fewer than required_demonstrations() demonstrations.
    [[nodiscard]] const std::vector<entry>& left_out() const noexcept { return left_out_; }

    /// The index of the kept action with this key, if any.
    [[nodiscard]] std::optional<std::size_t> find(const key_type& key) const {
        const auto found = kept_index_.find(key);
        if (found == kept_index_.end()) {
            return std::nullopt;
        }
        return found->second;
    }

    [[nodiscard]] const occurrence_table& occurrences() const noexcept { return occurrences_; }
    [[nodiscard]] std::size_t demonstrations() const noexcept { return demonstrations_; }
    [[nodiscard]] double kept_share() const noexcept { return kept_share_; }
    /// The least number of demonstrations a kept action appears in.
    [[nodiscard]] std::size_t required_demonstrations() const noexcept { return required_; }

private:
    struct appearance {
        std::size_t demonstration;
        hand performer;
        std::size_t position;
    };

    void identify(const task_demonstrations& task, const Identity& identity) {
        // Every identified action in first-appearance order, with all its appearances.
        std::vector<entry> found;
        std::vector<std::vector<appearance>> appearances;
        std::map<key_type, std::size_t> index_of;
        const std::vector<demonstration_keys<key_type>> keys = identity_keys(identity, task);
        for (std::size_t d = 0; d < task.demonstrations.size(); ++d) {
            const demonstration& demo = task.demonstrations[d];
            std::map<key_type, std::pair<hand, std::size_t>> seen_here;
            for (const detail::timed_position& at : detail::time_order(demo)) {
                const action& what = demo.of(at.performer)[at.position].what;
                auto [key, occurrence] = keys[d].of(at.performer)[at.position];
                const auto [earlier, fresh] = seen_here.try_emplace(key, at.performer, at.position);
                if (!fresh) {
                    throw input_error(detail::action_location(demo, at.performer, at.position) +
                                      " (" + what.label() + ") has the same identity key as " +
                                      std::string(to_string(earlier->second.first)) +
                                      " hand, action " + std::to_string(earlier->second.second) +
                                      ": the identity policy must distinguish occurrences");
                }
                const auto [slot, added] = index_of.try_emplace(std::move(key), found.size());
                if (added) {
                    found.push_back(
                        {slot->first, at.performer, what, occurrence, 0, true, std::nullopt});
                    appearances.emplace_back();
                }
                entry& identified = found[slot->second];
                ++identified.demonstrations;
                identified.one_hand = identified.one_hand && identified.performer == at.performer;
                appearances[slot->second].push_back({d, at.performer, at.position});
            }
        }
        const std::vector<std::optional<std::size_t>> excluded_by =
            exclusions(found, appearances, task.demonstrations.size());
        std::vector<std::size_t> kept_from;
        std::vector<std::size_t> kept_position(found.size(), 0);
        for (std::size_t index = 0; index < found.size(); ++index) {
            if (found[index].demonstrations >= required_ && !excluded_by[index]) {
                kept_position[index] = kept_.size();
                kept_index_.emplace(found[index].key, kept_.size());
                kept_from.push_back(index);
                kept_.push_back(std::move(found[index]));
            }
        }
        for (std::size_t index = 0; index < found.size(); ++index) {
            if (found[index].demonstrations < required_ || excluded_by[index]) {
                if (excluded_by[index]) {
                    found[index].never_together_with = kept_position[*excluded_by[index]];
                }
                left_out_.push_back(std::move(found[index]));
            }
        }
        occurrences_ = occurrence_table(demonstrations_, kept_.size());
        for (std::size_t kept = 0; kept < kept_from.size(); ++kept) {
            for (const appearance& seen : appearances[kept_from[kept]]) {
                const demonstration& demo = task.demonstrations[seen.demonstration];
                occurrences_.set(
                    seen.demonstration, kept,
                    {seen.performer, seen.position, demo.of(seen.performer)[seen.position].time});
            }
        }
    }

    /// Per found action, the action that keeps it out although enough demonstrations perform
    /// it: the best-supported action accepted before it (by support, then first appearance)
    /// that no demonstration performs together with it.
    std::vector<std::optional<std::size_t>> exclusions(
        const std::vector<entry>& found, const std::vector<std::vector<appearance>>& appearances,
        std::size_t demonstrations) const {
        std::vector<std::size_t> by_support;
        for (std::size_t index = 0; index < found.size(); ++index) {
            if (found[index].demonstrations >= required_) {
                by_support.push_back(index);
            }
        }
        std::stable_sort(by_support.begin(), by_support.end(), [&](std::size_t a, std::size_t b) {
            return found[a].demonstrations > found[b].demonstrations;
        });
        std::vector<std::vector<bool>> performed_in;
        std::vector<std::size_t> accepted;
        std::vector<std::optional<std::size_t>> excluded_by(found.size());
        if (alternatives_ == alternatives::keep_all) {
            return excluded_by;
        }
        for (const std::size_t candidate : by_support) {
            std::vector<bool> in(demonstrations, false);
            for (const appearance& seen : appearances[candidate]) {
                in[seen.demonstration] = true;
            }
            for (std::size_t at = 0; at < accepted.size() && !excluded_by[candidate]; ++at) {
                bool together = false;
                for (std::size_t d = 0; d < demonstrations && !together; ++d) {
                    together = in[d] && performed_in[at][d];
                }
                if (!together) {
                    excluded_by[candidate] = accepted[at];
                }
            }
            if (!excluded_by[candidate]) {
                accepted.push_back(candidate);
                performed_in.push_back(std::move(in));
            }
        }
        return excluded_by;
    }

    std::vector<entry> kept_;
    std::vector<entry> left_out_;
    std::map<key_type, std::size_t> kept_index_;
    occurrence_table occurrences_;
    std::size_t demonstrations_ = 0;
    std::size_t required_ = 1;
    double kept_share_ = default_kept_share;
    alternatives alternatives_ = alternatives::keep_better_supported;
};

} // namespace tempo
