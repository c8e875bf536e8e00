// JSON for what learning produces: Gaussian mixtures, the timing models of a task (one 3-D
// mixture per observed pair, one 1-D duration mixture per action) and degree tables of Allen
// relations. Numbers are written in their shortest form that reads back exactly, so
// write -> read returns equal models. Reading checks every field and raises input_error
// "<source>: <JSON pointer>: <what is wrong>"; nothing here may repair a model or accept a
// member it does not know.
//
// Formats (version 1):
//
//   mixture (embedded, no header):
//     {"dimension": 3, "weights": [0.4, 0.6],
//      "means": [[1, 2, 0.5], [1.2, 2, 0.7]],
//      "covariances": [[[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.2]], [...]]}
//     one mean (D numbers) and one covariance (D rows of D numbers, symmetric positive
//     definite) per weight; the weights are non-negative and sum to 1.
//
//   {"format": "tempo.timing_models", "version": 1, "actions": 3,
//    "pairs": [{"first": 0, "second": 2, "mixture": <mixture, D = 3>}, ...],
//    "durations": [<mixture, D = 1>, ...]}
//     pairs: first < second < actions, each pair at most once; durations: one per action.
//
//   {"format": "tempo.degree_table", "version": 1, "variables": 3,
//    "relations": ["<", "m", "o", "fi", "di", "si", "=", "s", "d", "f", "oi", "mi", ">"],
//    "pairs": [{"first": 0, "second": 1, "degrees": [13 numbers in [0, 1]]}, ...]}
//     "relations" states the order of "degrees" and must be exactly the list above; every
//     pair first < second < variables is listed exactly once, in any order (a table with a
//     missing pair is an error, not a pair of zeros: a truncated file must not read as one).
//
// "format" and "version" are optional on reading; when present they must match.
#pragma once

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "tempo/allen/assignment_problem.hpp"
#include "tempo/allen/interval_algebra.hpp"
#include "tempo/allen/relation.hpp"
#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/io/json_support.hpp"
#include "tempo/stats/gaussian.hpp"
#include "tempo/stats/gaussian_mixture.hpp"
#include "tempo/task/timing_models.hpp"

namespace tempo {

inline constexpr std::string_view timing_models_format_name = "tempo.timing_models";
inline constexpr std::string_view degree_table_format_name = "tempo.degree_table";
inline constexpr int model_format_version = 1;

namespace detail {

/// Reads the fields of one model document, naming the source and pointer of every failure.
class model_json_reader : public json_reader {
public:
    using json_reader::json_reader;

    /// Like json_reader::check_header, with this format's own wording for a wrong name.
    void check_model_header(const nlohmann::json& document, std::string_view format) const {
        if (const auto name = document.find("format"); name != document.end()) {
            if (!name->is_string() || name->get<std::string>() != format) {
                fail("/format",
                     "expected \"" + std::string(format) + "\", got " + describe_json_value(*name));
            }
        }
        if (const auto version = document.find("version"); version != document.end()) {
            if (!version->is_number_integer()) {
                fail("/version", "expected an integer, got " + describe_json_value(*version));
            }
            if (version->get<long long>() != model_format_version) {
                fail("/version", "unsupported version " + version->dump() +
                                     " (this reader knows version " +
                                     std::to_string(model_format_version) + ")");
            }
        }
    }

    template <int D>
    gaussian_mixture<D> mixture(const nlohmann::json& value, const std::string& pointer) const {
        expect_object(value, pointer, {"dimension", "weights", "means", "covariances"});
        const std::size_t dimension =
            index(member(value, pointer, "dimension"), pointer + "/dimension");
        if (dimension != std::size_t(D)) {
            fail(pointer + "/dimension",
                 "expected " + std::to_string(D) + ", got " + std::to_string(dimension));
        }
        const nlohmann::json& weights_json =
            array(member(value, pointer, "weights"), pointer + "/weights");
        if (weights_json.empty()) {
            fail(pointer + "/weights", "a mixture needs at least one component");
        }
        const std::size_t components = weights_json.size();
        const nlohmann::json& means_json =
            array(member(value, pointer, "means"), pointer + "/means", components);
        const nlohmann::json& covariances_json =
            array(member(value, pointer, "covariances"), pointer + "/covariances", components);
        std::vector<double> weights;
        std::vector<gaussian<D>> gaussians;
        weights.reserve(components);
        gaussians.reserve(components);
        for (std::size_t k = 0; k < components; ++k) {
            const std::string index = "/" + std::to_string(k);
            weights.push_back(number(weights_json[k], pointer + "/weights" + index));
            const std::string mean_pointer = pointer + "/means" + index;
            const nlohmann::json& mean_json = array(means_json[k], mean_pointer, D);
            Eigen::Matrix<double, D, 1> mean;
            for (int i = 0; i < D; ++i) {
                mean(i) = number(mean_json[std::size_t(i)], mean_pointer + "/" + std::to_string(i));
            }
            const std::string covariance_pointer = pointer + "/covariances" + index;
            const nlohmann::json& rows = array(covariances_json[k], covariance_pointer, D);
            Eigen::Matrix<double, D, D> covariance;
            for (int i = 0; i < D; ++i) {
                const std::string row_pointer = covariance_pointer + "/" + std::to_string(i);
                const nlohmann::json& row = array(rows[std::size_t(i)], row_pointer, D);
                for (int j = 0; j < D; ++j) {
                    covariance(i, j) =
                        number(row[std::size_t(j)], row_pointer + "/" + std::to_string(j));
                }
            }
            try {
                gaussians.emplace_back(mean, covariance);
            } catch (const input_error& failure) {
                fail(covariance_pointer, failure.what());
            }
        }
        try {
            return gaussian_mixture<D>(std::move(weights), std::move(gaussians));
        } catch (const input_error& failure) {
            fail(pointer + "/weights", failure.what());
        }
    }

    /// "first" and "second" of a pair entry, checked first < second < variables.
    std::pair<std::size_t, std::size_t> pair_ends(const nlohmann::json& entry,
                                                  const std::string& pointer, std::size_t variables,
                                                  const char* what) const {
        const std::size_t first = index(member(entry, pointer, "first"), pointer + "/first");
        const std::size_t second = index(member(entry, pointer, "second"), pointer + "/second");
        if (!(first < second)) {
            fail(pointer, "first = " + std::to_string(first) +
                              " must be less than second = " + std::to_string(second));
        }
        if (second >= variables) {
            fail(pointer + "/second", std::to_string(second) + " is out of range (" +
                                          std::to_string(variables) + " " + what + ")");
        }
        return {first, second};
    }
};

} // namespace detail

/// The mixture in the format above.
template <int D>
[[nodiscard]] nlohmann::json to_json(const gaussian_mixture<D>& mixture) {
    nlohmann::json weights = nlohmann::json::array();
    nlohmann::json means = nlohmann::json::array();
    nlohmann::json covariances = nlohmann::json::array();
    for (std::size_t k = 0; k < mixture.size(); ++k) {
        const gaussian<D>& component = mixture.components()[k];
        weights.push_back(mixture.weights()[k]);
        nlohmann::json mean = nlohmann::json::array();
        nlohmann::json covariance = nlohmann::json::array();
        for (int i = 0; i < D; ++i) {
            mean.push_back(component.mean()(i));
            nlohmann::json row = nlohmann::json::array();
            for (int j = 0; j < D; ++j) {
                row.push_back(component.covariance()(i, j));
            }
            covariance.push_back(std::move(row));
        }
        means.push_back(std::move(mean));
        covariances.push_back(std::move(covariance));
    }
    nlohmann::json document = nlohmann::json::object();
    document["dimension"] = D;
    document["weights"] = std::move(weights);
    document["means"] = std::move(means);
    document["covariances"] = std::move(covariances);
    return document;
}

/// The mixture at `pointer` of a document from `source` (both only name errors).
template <int D>
[[nodiscard]] gaussian_mixture<D> mixture_from_json(const nlohmann::json& value,
                                                    std::string_view source = "",
                                                    const std::string& pointer = "") {
    return detail::model_json_reader(source).mixture<D>(value, pointer);
}

[[nodiscard]] inline nlohmann::json to_json(const timing_models& models) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const pair_timing_model& model : models.pairs()) {
        nlohmann::json entry = nlohmann::json::object();
        entry["first"] = model.first;
        entry["second"] = model.second;
        entry["mixture"] = to_json(model.mixture);
        pairs.push_back(std::move(entry));
    }
    nlohmann::json durations = nlohmann::json::array();
    for (const gaussian_mixture<1>& duration : models.durations()) {
        durations.push_back(to_json(duration));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = timing_models_format_name;
    document["version"] = model_format_version;
    document["actions"] = models.actions();
    document["pairs"] = std::move(pairs);
    document["durations"] = std::move(durations);
    return document;
}

[[nodiscard]] inline timing_models timing_models_from_json(const nlohmann::json& document,
                                                           std::string_view source = "") {
    const detail::model_json_reader reader(source);
    reader.expect_object(document, "", {"format", "version", "actions", "pairs", "durations"});
    reader.check_model_header(document, timing_models_format_name);
    const std::size_t actions = reader.index(reader.member(document, "", "actions"), "/actions");
    const nlohmann::json& durations_json =
        reader.array(reader.member(document, "", "durations"), "/durations", actions);
    const nlohmann::json& pairs_json = reader.array(reader.member(document, "", "pairs"), "/pairs");
    std::vector<pair_timing_model> pairs;
    pairs.reserve(pairs_json.size());
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> seen_at;
    for (std::size_t at = 0; at < pairs_json.size(); ++at) {
        const std::string pointer = "/pairs/" + std::to_string(at);
        reader.expect_object(pairs_json[at], pointer, {"first", "second", "mixture"});
        const auto [first, second] = reader.pair_ends(pairs_json[at], pointer, actions, "actions");
        const auto [seen, fresh] = seen_at.try_emplace({first, second}, at);
        if (!fresh) {
            reader.fail(pointer, "repeats the pair (" + std::to_string(first) + ", " +
                                     std::to_string(second) + ") of /pairs/" +
                                     std::to_string(seen->second));
        }
        pairs.push_back({first, second,
                         reader.mixture<3>(reader.member(pairs_json[at], pointer, "mixture"),
                                           pointer + "/mixture")});
    }
    std::vector<gaussian_mixture<1>> durations;
    durations.reserve(actions);
    for (std::size_t action = 0; action < actions; ++action) {
        durations.push_back(
            reader.mixture<1>(durations_json[action], "/durations/" + std::to_string(action)));
    }
    return timing_models(actions, std::move(pairs), std::move(durations));
}

[[nodiscard]] inline nlohmann::json to_json(const degree_table<interval_algebra>& table) {
    nlohmann::json relations = nlohmann::json::array();
    for (const allen::relation r : allen::all_relations) {
        relations.push_back(allen::short_name(r));
    }
    nlohmann::json pairs = nlohmann::json::array();
    for (std::size_t pair = 0; pair < table.pairs().size(); ++pair) {
        const auto [first, second] = table.pairs().endpoints(pair);
        nlohmann::json degrees = nlohmann::json::array();
        for (const allen::relation r : allen::all_relations) {
            degrees.push_back(table.of_pair(pair, r));
        }
        nlohmann::json entry = nlohmann::json::object();
        entry["first"] = first;
        entry["second"] = second;
        entry["degrees"] = std::move(degrees);
        pairs.push_back(std::move(entry));
    }
    nlohmann::json document = nlohmann::json::object();
    document["format"] = degree_table_format_name;
    document["version"] = model_format_version;
    document["variables"] = table.variables();
    document["relations"] = std::move(relations);
    document["pairs"] = std::move(pairs);
    return document;
}

[[nodiscard]] inline degree_table<interval_algebra> degree_table_from_json(
    const nlohmann::json& document, std::string_view source = "") {
    const detail::model_json_reader reader(source);
    reader.expect_object(document, "", {"format", "version", "variables", "relations", "pairs"});
    reader.check_model_header(document, degree_table_format_name);
    const std::size_t variables =
        reader.index(reader.member(document, "", "variables"), "/variables");
    const nlohmann::json& relations =
        reader.array(reader.member(document, "", "relations"), "/relations", allen::relation_count);
    for (const allen::relation r : allen::all_relations) {
        const nlohmann::json& name = relations[allen::index(r)];
        if (!name.is_string() || name.get<std::string>() != allen::short_name(r)) {
            reader.fail("/relations/" + std::to_string(allen::index(r)),
                        "expected \"" + std::string(allen::short_name(r)) + "\", got " +
                            detail::describe_json_value(name) +
                            " (relations are listed in the order of allen::relation)");
        }
    }
    const nlohmann::json& pairs = reader.array(reader.member(document, "", "pairs"), "/pairs");
    // Checked before the table is allocated, so that a wrong count cannot allocate n² slots.
    const bool complete = variables <= 2 * pairs.size() + 1 &&
                          variables * (variables - (variables > 0 ? 1 : 0)) / 2 == pairs.size();
    if (!complete) {
        reader.fail("/pairs", std::to_string(pairs.size()) + " pairs listed, but " +
                                  std::to_string(variables) +
                                  " variables need every pair first < second exactly once");
    }
    degree_table<interval_algebra> table(variables);
    std::vector<bool> seen(table.pairs().size(), false);
    for (std::size_t at = 0; at < pairs.size(); ++at) {
        const std::string pointer = "/pairs/" + std::to_string(at);
        reader.expect_object(pairs[at], pointer, {"first", "second", "degrees"});
        const auto [first, second] = reader.pair_ends(pairs[at], pointer, variables, "variables");
        const std::size_t pair = table.pairs()(first, second);
        if (seen[pair]) {
            reader.fail(pointer, "repeats the pair (" + std::to_string(first) + ", " +
                                     std::to_string(second) + ")");
        }
        seen[pair] = true;
        const nlohmann::json& degrees = reader.array(reader.member(pairs[at], pointer, "degrees"),
                                                     pointer + "/degrees", allen::relation_count);
        for (const allen::relation r : allen::all_relations) {
            const std::string degree_pointer =
                pointer + "/degrees/" + std::to_string(allen::index(r));
            const double degree = reader.number(degrees[allen::index(r)], degree_pointer);
            if (!(degree >= 0.0 && degree <= 1.0)) {
                reader.fail(degree_pointer, "the degree " + format_number(degree) + " of \"" +
                                                std::string(allen::short_name(r)) +
                                                "\" is not in [0, 1]");
            }
            table.set(first, second, r, degree);
        }
    }
    return table;
}

/// timing_models_from_json of JSON text; a syntax error names `source` and the byte.
[[nodiscard]] inline timing_models parse_timing_models(std::string_view text,
                                                       std::string_view source = "") {
    return timing_models_from_json(detail::parse_json_text(text, source), source);
}

/// degree_table_from_json of JSON text; a syntax error names `source` and the byte.
[[nodiscard]] inline degree_table<interval_algebra> parse_degree_table(
    std::string_view text, std::string_view source = "") {
    return degree_table_from_json(detail::parse_json_text(text, source), source);
}

} // namespace tempo
