// The concept code that consumes timing densities is written against: a model of points in a
// fixed dimension D that evaluates its log-density. gaussian and gaussian_mixture model it.
// Nothing here may depend on how a model is fitted or stored.
#pragma once

#include <concepts>

#include <Eigen/Core>

namespace tempo {

/// A density over D-dimensional points with coordinates of type `Scalar`: it states its
/// dimension (`Model::dimension`) and evaluates `log_density` at a point. The dimension is a
/// compile-time constant so that a 3-D model cannot be passed where a 1-D one is expected.
template <class Model, int D, class Scalar = double>
concept timing_model =
    requires {
        { Model::dimension } -> std::convertible_to<int>;
    } && (Model::dimension == D) &&
    requires(const Model& model, const Eigen::Matrix<Scalar, D, 1>& point) {
        { model.log_density(point) } -> std::convertible_to<Scalar>;
    };

} // namespace tempo
