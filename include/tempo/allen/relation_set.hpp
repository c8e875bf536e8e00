// A set of basic relations of a qualitative algebra, stored as a bitset: bit i holds the
// relation with index i. Everything is constexpr and branch-light because relation sets are
// the currency of the search's inner loop; this header must never allocate.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <ostream>
#include <type_traits>

namespace tempo {

namespace detail {

template <std::size_t Count>
using relation_bits_t = std::conditional_t<
    (Count <= 8), std::uint8_t,
    std::conditional_t<(Count <= 16), std::uint16_t,
                       std::conditional_t<(Count <= 32), std::uint32_t, std::uint64_t>>>;

/// std::popcount, but without a library call on targets built without the POPCNT
/// instruction (x86-64's baseline): the search counts domain sizes at every node.
template <class Bits>
[[nodiscard]] constexpr std::size_t count_bits(Bits bits) noexcept {
#if defined(__POPCNT__) || !(defined(__x86_64__) || defined(__i386__))
    return static_cast<std::size_t>(std::popcount(bits));
#else
    std::uint64_t value = bits;
    value = value - ((value >> 1) & 0x5555555555555555ULL);
    value = (value & 0x3333333333333333ULL) + ((value >> 2) & 0x3333333333333333ULL);
    value = (value + (value >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    return static_cast<std::size_t>((value * 0x0101010101010101ULL) >> 56);
#endif
}

/// Reverses the lowest `Count` bits of `bits`. Both algebras tempo ships number their
/// relations so that the converse of index i is Count - 1 - i, which makes the converse of a
/// set a bit reversal.
template <std::size_t Count, class Bits>
[[nodiscard]] constexpr Bits reverse_low_bits(Bits bits) noexcept {
    std::uint64_t value = bits;
    value = ((value >> 1) & 0x5555555555555555ULL) | ((value & 0x5555555555555555ULL) << 1);
    value = ((value >> 2) & 0x3333333333333333ULL) | ((value & 0x3333333333333333ULL) << 2);
    value = ((value >> 4) & 0x0F0F0F0F0F0F0F0FULL) | ((value & 0x0F0F0F0F0F0F0F0FULL) << 4);
    value = ((value >> 8) & 0x00FF00FF00FF00FFULL) | ((value & 0x00FF00FF00FF00FFULL) << 8);
    value = ((value >> 16) & 0x0000FFFF0000FFFFULL) | ((value & 0x0000FFFF0000FFFFULL) << 16);
    value = (value >> 32) | (value << 32);
    return static_cast<Bits>(value >> (64 - Count));
}

} // namespace detail

/// A subset of the `Count` basic relations of type `Relation` (an enum numbered 0..Count-1).
template <class Relation, std::size_t Count>
    requires std::is_enum_v<Relation> && (Count >= 1 && Count <= 64)
class basic_relation_set {
public:
    using relation_type = Relation;
    using bits_type = detail::relation_bits_t<Count>;

    static constexpr std::size_t capacity = Count;
    static constexpr bits_type all_bits =
        Count == 64 ? static_cast<bits_type>(~std::uint64_t{0})
                    : static_cast<bits_type>((std::uint64_t{1} << Count) - 1);

    /// Iterates over the members in increasing index order.
    class iterator {
    public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Relation;
        using difference_type = std::ptrdiff_t;
        using reference = Relation;
        using pointer = void;

        constexpr iterator() noexcept = default;
        constexpr explicit iterator(bits_type remaining) noexcept : remaining_(remaining) {}

        [[nodiscard]] constexpr Relation operator*() const noexcept {
            return static_cast<Relation>(std::countr_zero(remaining_));
        }
        constexpr iterator& operator++() noexcept {
            remaining_ = static_cast<bits_type>(remaining_ & (remaining_ - 1));
            return *this;
        }
        constexpr iterator operator++(int) noexcept {
            iterator before = *this;
            ++*this;
            return before;
        }
        friend constexpr bool operator==(iterator, iterator) noexcept = default;

    private:
        bits_type remaining_{};
    };

    constexpr basic_relation_set() noexcept = default;

    constexpr basic_relation_set(std::initializer_list<Relation> members) noexcept {
        for (const Relation member : members) {
            insert(member);
        }
    }

    /// The set whose members are the set bits of `bits`; bits beyond `Count` are ignored.
    [[nodiscard]] static constexpr basic_relation_set from_bits(bits_type bits) noexcept {
        basic_relation_set set;
        set.bits_ = static_cast<bits_type>(bits & all_bits);
        return set;
    }
    [[nodiscard]] static constexpr basic_relation_set universe() noexcept {
        return from_bits(all_bits);
    }
    [[nodiscard]] static constexpr basic_relation_set empty_set() noexcept { return {}; }

    [[nodiscard]] constexpr bits_type bits() const noexcept { return bits_; }
    [[nodiscard]] constexpr bool contains(Relation member) const noexcept {
        return (bits_ >> index_of(member)) & 1U;
    }
    [[nodiscard]] constexpr bool empty() const noexcept { return bits_ == 0; }
    [[nodiscard]] constexpr bool is_universe() const noexcept { return bits_ == all_bits; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return detail::count_bits(bits_); }
    [[nodiscard]] constexpr bool is_singleton() const noexcept {
        return std::has_single_bit(bits_);
    }
    /// The member with the smallest index; the set must not be empty.
    [[nodiscard]] constexpr Relation front() const noexcept {
        return static_cast<Relation>(std::countr_zero(bits_));
    }
    [[nodiscard]] constexpr bool is_subset_of(basic_relation_set other) const noexcept {
        return (bits_ & ~other.bits_) == 0;
    }

    constexpr basic_relation_set& insert(Relation member) noexcept {
        bits_ = static_cast<bits_type>(bits_ | bit_of(member));
        return *this;
    }
    constexpr basic_relation_set& erase(Relation member) noexcept {
        bits_ = static_cast<bits_type>(bits_ & ~bit_of(member));
        return *this;
    }

    [[nodiscard]] constexpr iterator begin() const noexcept { return iterator(bits_); }
    [[nodiscard]] constexpr iterator end() const noexcept { return iterator(0); }

    constexpr basic_relation_set& operator|=(basic_relation_set other) noexcept {
        bits_ = static_cast<bits_type>(bits_ | other.bits_);
        return *this;
    }
    constexpr basic_relation_set& operator&=(basic_relation_set other) noexcept {
        bits_ = static_cast<bits_type>(bits_ & other.bits_);
        return *this;
    }
    constexpr basic_relation_set& operator^=(basic_relation_set other) noexcept {
        bits_ = static_cast<bits_type>(bits_ ^ other.bits_);
        return *this;
    }
    constexpr basic_relation_set& operator-=(basic_relation_set other) noexcept {
        bits_ = static_cast<bits_type>(bits_ & ~other.bits_);
        return *this;
    }

    [[nodiscard]] friend constexpr basic_relation_set operator|(basic_relation_set lhs,
                                                                basic_relation_set rhs) noexcept {
        return lhs |= rhs;
    }
    [[nodiscard]] friend constexpr basic_relation_set operator&(basic_relation_set lhs,
                                                                basic_relation_set rhs) noexcept {
        return lhs &= rhs;
    }
    [[nodiscard]] friend constexpr basic_relation_set operator^(basic_relation_set lhs,
                                                                basic_relation_set rhs) noexcept {
        return lhs ^= rhs;
    }
    [[nodiscard]] friend constexpr basic_relation_set operator-(basic_relation_set lhs,
                                                                basic_relation_set rhs) noexcept {
        return lhs -= rhs;
    }
    /// The complement within the universe of `Count` relations.
    [[nodiscard]] friend constexpr basic_relation_set operator~(basic_relation_set set) noexcept {
        return from_bits(static_cast<bits_type>(~set.bits_));
    }
    friend constexpr bool operator==(basic_relation_set, basic_relation_set) noexcept = default;

    /// Streams as "{<, m, o}" using the short names found for Relation by argument-dependent
    /// lookup of `short_name`.
    friend std::ostream& operator<<(std::ostream& out, basic_relation_set set) {
        out << '{';
        const char* separator = "";
        for (const Relation member : set) {
            out << separator << short_name(member);
            separator = ", ";
        }
        return out << '}';
    }

private:
    [[nodiscard]] static constexpr unsigned index_of(Relation member) noexcept {
        return static_cast<unsigned>(member);
    }
    [[nodiscard]] static constexpr bits_type bit_of(Relation member) noexcept {
        return static_cast<bits_type>(bits_type{1} << index_of(member));
    }

    bits_type bits_{};
};

} // namespace tempo
