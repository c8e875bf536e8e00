// Turns a 13x13 (or any N x N) composition table of basic relations into constant-time
// composition of relation *sets*. A set is cut into a few chunks of at most five bits; for
// every pair of chunks a table holds the union of the cells of all members of both chunk
// values. Composing two sets is then chunk_count^2 table reads and ORs (9 for Allen, 1 for
// the point algebra), with no loop over members; composing a basic relation with a set is
// chunk_count reads. Tables are built at compile time; this header must never allocate.
#pragma once

#include <array>
#include <cstddef>

namespace tempo::detail {

/// Splits `Count` bits into chunks of at most five bits, as evenly as possible (13 -> 5,4,4).
template <std::size_t Count>
struct chunk_layout {
    static constexpr std::size_t max_width = 5;
    static constexpr std::size_t count = (Count + max_width - 1) / max_width;

    static constexpr std::array<std::size_t, count> widths = [] {
        std::array<std::size_t, count> result{};
        for (std::size_t chunk = 0; chunk < count; ++chunk) {
            result[chunk] = Count / count + (chunk < Count % count ? 1 : 0);
        }
        return result;
    }();

    static constexpr std::array<std::size_t, count> offsets = [] {
        std::array<std::size_t, count> result{};
        for (std::size_t chunk = 1; chunk < count; ++chunk) {
            result[chunk] = result[chunk - 1] + widths[chunk - 1];
        }
        return result;
    }();

    /// Sum over chunks of 2^width: the number of values all chunks can take together.
    static constexpr std::size_t total_values = [] {
        std::size_t total = 0;
        for (const std::size_t width : widths) {
            total += std::size_t{1} << width;
        }
        return total;
    }();

    /// Where chunk k's values start in a table indexed by (chunk, value).
    static constexpr std::array<std::size_t, count> value_offsets = [] {
        std::array<std::size_t, count> result{};
        for (std::size_t chunk = 1; chunk < count; ++chunk) {
            result[chunk] = result[chunk - 1] + (std::size_t{1} << widths[chunk - 1]);
        }
        return result;
    }();

    template <class Bits>
    [[nodiscard]] static constexpr std::size_t value(Bits bits, std::size_t chunk) noexcept {
        return (static_cast<std::size_t>(bits) >> offsets[chunk]) &
               ((std::size_t{1} << widths[chunk]) - 1);
    }
};

/// Composition of sets built from the table of basic relations, where `basic[r * Count + s]`
/// holds the bits of compose(r, s).
template <std::size_t Count, class Bits>
class set_composition {
public:
    using layout = chunk_layout<Count>;

    // Every table entry is built from the entry with its lowest member removed, so building
    // costs one OR per entry; compilers' constexpr step limits allow nothing much slower.
    constexpr explicit set_composition(const std::array<Bits, Count * Count>& basic) noexcept
        : basic_(basic) {
        for (std::size_t relation = 0; relation < Count; ++relation) {
            for (std::size_t chunk = 0; chunk < layout::count; ++chunk) {
                const std::size_t base =
                    relation * layout::total_values + layout::value_offsets[chunk];
                for (std::size_t value = 1; value < (std::size_t{1} << layout::widths[chunk]);
                     ++value) {
                    const std::size_t lowest = layout::offsets[chunk] + lowest_member(value);
                    row_[base + value] = static_cast<Bits>(row_[base + without_lowest(value)] |
                                                           basic_[relation * Count + lowest]);
                    column_[base + value] = static_cast<Bits>(
                        column_[base + without_lowest(value)] | basic_[lowest * Count + relation]);
                }
            }
        }
        for (std::size_t left = 0; left < layout::count; ++left) {
            for (std::size_t right = 0; right < layout::count; ++right) {
                for (std::size_t left_value = 1;
                     left_value < (std::size_t{1} << layout::widths[left]); ++left_value) {
                    const std::size_t lowest = layout::offsets[left] + lowest_member(left_value);
                    for (std::size_t right_value = 0;
                         right_value < (std::size_t{1} << layout::widths[right]); ++right_value) {
                        pair_[pair_index(left, right, left_value, right_value)] = static_cast<Bits>(
                            pair_[pair_index(left, right, without_lowest(left_value),
                                             right_value)] |
                            row_[lowest * layout::total_values + layout::value_offsets[right] +
                                 right_value]);
                    }
                }
            }
        }
    }

    [[nodiscard]] constexpr Bits basic(std::size_t left, std::size_t right) const noexcept {
        return basic_[left * Count + right];
    }

    [[nodiscard]] constexpr Bits relation_with_set(std::size_t relation, Bits set) const noexcept {
        Bits result = 0;
        for (std::size_t chunk = 0; chunk < layout::count; ++chunk) {
            result = static_cast<Bits>(
                result | row_[relation * layout::total_values + layout::value_offsets[chunk] +
                              layout::value(set, chunk)]);
        }
        return result;
    }

    [[nodiscard]] constexpr Bits set_with_relation(Bits set, std::size_t relation) const noexcept {
        Bits result = 0;
        for (std::size_t chunk = 0; chunk < layout::count; ++chunk) {
            result = static_cast<Bits>(
                result | column_[relation * layout::total_values + layout::value_offsets[chunk] +
                                 layout::value(set, chunk)]);
        }
        return result;
    }

    [[nodiscard]] constexpr Bits sets(Bits left, Bits right) const noexcept {
        Bits result = 0;
        for (std::size_t left_chunk = 0; left_chunk < layout::count; ++left_chunk) {
            const std::size_t left_value = layout::value(left, left_chunk);
            for (std::size_t right_chunk = 0; right_chunk < layout::count; ++right_chunk) {
                result = static_cast<Bits>(result |
                                           pair_[pair_index(left_chunk, right_chunk, left_value,
                                                            layout::value(right, right_chunk))]);
            }
        }
        return result;
    }

private:
    static constexpr std::size_t pair_count = layout::total_values * layout::total_values;

    // Pair tables are laid out chunk pair by chunk pair; within one, by (left, right) value.
    static constexpr std::array<std::size_t, layout::count * layout::count> block_offsets = [] {
        std::array<std::size_t, layout::count * layout::count> result{};
        std::size_t next = 0;
        for (std::size_t left = 0; left < layout::count; ++left) {
            for (std::size_t right = 0; right < layout::count; ++right) {
                result[left * layout::count + right] = next;
                next += (std::size_t{1} << layout::widths[left]) << layout::widths[right];
            }
        }
        return result;
    }();

    [[nodiscard]] static constexpr std::size_t pair_index(std::size_t left_chunk,
                                                          std::size_t right_chunk,
                                                          std::size_t left_value,
                                                          std::size_t right_value) noexcept {
        return block_offsets[left_chunk * layout::count + right_chunk] +
               (left_value << layout::widths[right_chunk]) + right_value;
    }

    [[nodiscard]] static constexpr std::size_t lowest_member(std::size_t members) noexcept {
        std::size_t position = 0;
        while (((members >> position) & 1U) == 0) {
            ++position;
        }
        return position;
    }
    [[nodiscard]] static constexpr std::size_t without_lowest(std::size_t members) noexcept {
        return members & (members - 1);
    }

    std::array<Bits, Count * Count> basic_{};
    std::array<Bits, Count * layout::total_values> row_{};
    std::array<Bits, Count * layout::total_values> column_{};
    std::array<Bits, pair_count> pair_{};
};

} // namespace tempo::detail
