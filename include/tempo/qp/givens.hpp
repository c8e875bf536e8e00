// Givens rotations for the QP solvers' factorisation updates: making one, and applying a
// chain of them to neighbouring column pairs of a matrix. A chain is applied a few rows at a
// time with the column being passed along held in registers, so each column is read and
// written once per chain instead of once per rotation, which halves the memory traffic of
// the solver's dominant operation. Nothing here allocates.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <limits>

namespace tempo {

/// The plane rotation (x, y) -> (c x + s y, c y - s x) with c^2 + s^2 = 1.
template <std::floating_point Scalar>
struct givens_rotation {
    Scalar c = 1;
    Scalar s = 0;

    /// The rotation taking (a, b) to (r, 0) with r = sqrt(a^2 + b^2) >= 0; the identity when
    /// a = b = 0. std::hypot's care is needed only where a^2 + b^2 overflows or its larger
    /// term is subnormal; elsewhere the plain square root is as accurate and much cheaper.
    [[nodiscard]] static givens_rotation zeroing(Scalar a, Scalar b, Scalar& r) noexcept {
        constexpr Scalar lowest_safe =
            std::numeric_limits<Scalar>::min() / std::numeric_limits<Scalar>::epsilon();
        const Scalar square = a * a + b * b;
        if (square >= lowest_safe && square <= std::numeric_limits<Scalar>::max()) {
            r = std::sqrt(square);
        } else if (a == 0 && b == 0) {
            r = 0;
            return {};
        } else {
            r = std::hypot(a, b);
        }
        const Scalar inverse = Scalar(1) / r;
        return {a * inverse, b * inverse};
    }

    void apply(Scalar& x, Scalar& y) const noexcept {
        const Scalar rotated = c * x + s * y;
        y = c * y - s * x;
        x = rotated;
    }
};

namespace detail {

template <int Rows, class Scalar>
void chain_upward_rows(Scalar* top, Eigen::Index stride, Eigen::Index first, Eigen::Index last,
                       const Scalar* cosines, const Scalar* sines) {
    using block = Eigen::Array<Scalar, Rows, 1>;
    using column = Eigen::Map<block>;
    block carried = column(top + last * stride);
    for (Eigen::Index at = last; at > first; --at) {
        const block previous = column(top + (at - 1) * stride);
        const Scalar c = cosines[at];
        const Scalar s = sines[at];
        column(top + at * stride) = c * carried - s * previous;
        carried = c * previous + s * carried;
    }
    column(top + first * stride) = carried;
}

template <int Rows, class Scalar>
void chain_downward_rows(Scalar* top, Eigen::Index stride, Eigen::Index first, Eigen::Index last,
                         const Scalar* cosines, const Scalar* sines) {
    using block = Eigen::Array<Scalar, Rows, 1>;
    using column = Eigen::Map<block>;
    block carried = column(top + first * stride);
    for (Eigen::Index at = first; at < last; ++at) {
        const block next = column(top + (at + 1) * stride);
        const Scalar c = cosines[at];
        const Scalar s = sines[at];
        column(top + at * stride) = c * carried + s * next;
        carried = c * next - s * carried;
    }
    column(top + last * stride) = carried;
}

/// Runs `rows_kernel` over all rows of a column-major matrix, eight at a time and then the
/// remainder, so that the kernels work on fixed-size blocks Eigen vectorises.
template <class Scalar, class Kernel8, class Kernel4, class Kernel2, class Kernel1>
void for_row_blocks(Scalar* data, Eigen::Index rows, Kernel8 eight, Kernel4 four, Kernel2 two,
                    Kernel1 one) {
    Eigen::Index row = 0;
    for (; row + 8 <= rows; row += 8) {
        eight(data + row);
    }
    if (row + 4 <= rows) {
        four(data + row);
        row += 4;
    }
    if (row + 2 <= rows) {
        two(data + row);
        row += 2;
    }
    if (row < rows) {
        one(data + row);
    }
}

} // namespace detail

/// For at = last, last - 1, ..., first + 1 in this order, applies the rotation (cosines[at],
/// sines[at]) to the column pair (at - 1, at) of the column-major matrix at `data` (`rows`
/// rows, columns `stride` apart): column at-1 plays x, column at plays y.
template <std::floating_point Scalar>
void rotate_columns_upward(Scalar* data, Eigen::Index rows, Eigen::Index stride, Eigen::Index first,
                           Eigen::Index last, const Scalar* cosines, const Scalar* sines) {
    if (last <= first) {
        return;
    }
    detail::for_row_blocks(
        data, rows,
        [&](Scalar* top) {
            detail::chain_upward_rows<8>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_upward_rows<4>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_upward_rows<2>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_upward_rows<1>(top, stride, first, last, cosines, sines);
        });
}

/// For at = first, first + 1, ..., last - 1 in this order, applies the rotation (cosines[at],
/// sines[at]) to the column pair (at, at + 1) of the column-major matrix at `data`: column at
/// plays x, column at+1 plays y.
template <std::floating_point Scalar>
void rotate_columns_downward(Scalar* data, Eigen::Index rows, Eigen::Index stride,
                             Eigen::Index first, Eigen::Index last, const Scalar* cosines,
                             const Scalar* sines) {
    if (last <= first) {
        return;
    }
    detail::for_row_blocks(
        data, rows,
        [&](Scalar* top) {
            detail::chain_downward_rows<8>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_downward_rows<4>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_downward_rows<2>(top, stride, first, last, cosines, sines);
        },
        [&](Scalar* top) {
            detail::chain_downward_rows<1>(top, stride, first, last, cosines, sines);
        });
}

} // namespace tempo
