// Tests of io/svg.hpp: every picture is parsed back as XML (Boost.PropertyTree) and its
// elements are checked against the input: one bar per action in the lane of its hand, bar
// positions against the axis' own tick positions, demonstration bars, legends, escaping of
// hostile text, 1–2–5 ticks against their defining properties, determinism, standalone
// documents, and every bad-input message naming its location.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "tempo/io/svg.hpp"
#include "tempo/plan/plan.hpp"

#include "support/errors.hpp"

namespace tempo_tests::svg {

TEST_SUITE_BEGIN("svg");

namespace {

namespace pt = boost::property_tree;
using tempo::testing::input_error_message;

pt::ptree parse_svg(const std::string& text) {
    std::istringstream in(text);
    pt::ptree tree;
    pt::read_xml(in, tree);
    return tree;
}

std::string attribute(const pt::ptree& node, const std::string& name) {
    return node.get<std::string>("<xmlattr>." + name, "");
}

double number_attribute(const pt::ptree& node, const std::string& name) {
    return std::stod(attribute(node, name));
}

bool has_class(const pt::ptree& node, const std::string& wanted) {
    std::istringstream classes(attribute(node, "class"));
    std::string one;
    while (classes >> one) {
        if (one == wanted) {
            return true;
        }
    }
    return false;
}

/// Every element below `node` with the tag (any when empty) and the class (any when empty).
void collect(const pt::ptree& node, const std::string& tag, const std::string& css_class,
             std::vector<const pt::ptree*>& found) {
    for (const auto& [key, child] : node) {
        if (key == "<xmlattr>" || key == "<xmlcomment>") {
            continue;
        }
        if ((tag.empty() || key == tag) && (css_class.empty() || has_class(child, css_class))) {
            found.push_back(&child);
        }
        collect(child, tag, css_class, found);
    }
}

std::vector<const pt::ptree*> find_all(const pt::ptree& node, const std::string& tag,
                                       const std::string& css_class) {
    std::vector<const pt::ptree*> found;
    collect(node, tag, css_class, found);
    return found;
}

struct cereal_row {
    tempo::hand performer;
    const char* verb;
    const char* object;
    std::size_t subtask;
    double start, end;
};

/// The cereal task's plan, by hand: two subtasks, short and long actions on both hands.
tempo::plan cereal_plan() {
    using tempo::hand;
    const cereal_row rows[] = {
        {hand::left, "approach", "bowl", 0, 0.0, 0.6},
        {hand::left, "hold", "bowl", 0, 0.6, 8.0},
        {hand::left, "approach", "banana", 1, 9.0, 9.8},
        {hand::left, "hold", "banana", 1, 9.8, 14.0},
        {hand::right, "lift", "cereals", 0, 0.3, 1.5},
        {hand::right, "pour", "cereals", 0, 1.5, 3.5},
        {hand::right, "place", "cereals", 0, 3.5, 4.3},
        {hand::right, "lift", "milk", 0, 5.3, 6.1},
        {hand::right, "pour", "milk", 0, 6.1, 7.7},
        {hand::right, "place", "milk", 0, 7.7, 8.7},
        {hand::right, "lift", "knife", 1, 9.4, 10.2},
        {hand::right, "cut", "banana", 1, 10.2, 13.0},
    };
    tempo::plan shown;
    for (const cereal_row& row : rows) {
        tempo::planned_action planned;
        planned.action = shown.actions.size();
        planned.what = {row.verb, row.object};
        planned.performer = row.performer;
        planned.label = std::string(tempo::to_string(row.performer)) + ": " + planned.what.label();
        planned.subtask = row.subtask;
        planned.time = {row.start, row.end};
        shown.actions.push_back(planned);
    }
    return shown;
}

/// Demonstrations jittered around the plan (seeded); `missing` (demonstration, action) pairs
/// are left out.
std::vector<std::vector<std::optional<tempo::interval>>> jittered_demonstrations(
    const tempo::plan& shown, std::size_t count,
    const std::set<std::pair<std::size_t, std::size_t>>& missing) {
    std::mt19937_64 generator(42);
    std::normal_distribution<double> jitter(0.0, 0.2);
    std::vector<std::vector<std::optional<tempo::interval>>> demonstrations(count);
    for (std::size_t demo = 0; demo < count; ++demo) {
        for (const tempo::planned_action& planned : shown.actions) {
            const double start = planned.time.start + jitter(generator);
            const double end = std::max(start + 0.1, planned.time.end + jitter(generator));
            if (missing.count({demo, planned.action}) != 0) {
                demonstrations[demo].emplace_back(std::nullopt);
            } else {
                demonstrations[demo].emplace_back(tempo::interval{start, end});
            }
        }
    }
    return demonstrations;
}

/// The axis' ticks as (value, x) pairs, in document order.
std::vector<std::pair<double, double>> axis_ticks(const pt::ptree& tree, const std::string& cls) {
    std::vector<std::pair<double, double>> ticks;
    for (const pt::ptree* tick : find_all(tree, "g", cls)) {
        const pt::ptree& line = tick->get_child("line");
        ticks.emplace_back(number_attribute(*tick, "data-value"), number_attribute(line, "x1"));
    }
    return ticks;
}

void check_standalone(const std::string& text) {
    const pt::ptree tree = parse_svg(text);
    const pt::ptree& root = tree.get_child("svg");
    CHECK(attribute(root, "xmlns") == "http://www.w3.org/2000/svg");
    CHECK(attribute(root, "viewBox") ==
          "0 0 " + attribute(root, "width") + " " + attribute(root, "height"));
    CHECK(number_attribute(root, "width") > 0);
    CHECK(number_attribute(root, "height") > 0);
    for (const char* external :
         {"href", "<script", "url(", "<image", "@import", "<foreignObject"}) {
        CHECK_MESSAGE(text.find(external) == std::string::npos, external);
    }
}

} // namespace

TEST_CASE("svg: escape_xml turns markup into entities and keeps unicode") {
    CHECK(tempo::escape_xml("a & b < c > d \"e\" 'f'") ==
          "a &amp; b &lt; c &gt; d &quot;e&quot; &apos;f&apos;");
    const std::string unicode = "M\xC3\xBCsli \xE6\x97\xA5\xE6\x9C\xAC \xF0\x9F\x8D\x8C";
    CHECK(tempo::escape_xml(unicode) == unicode);
    CHECK(tempo::escape_xml("tab\there\nline\rreturn") == "tab\there\nline\rreturn");

    const std::string replacement = "\xEF\xBF\xBD";
    CHECK(tempo::escape_xml("a\x01z") == "a" + replacement + "z");
    CHECK(tempo::escape_xml("\xFF") == replacement);
    CHECK(tempo::escape_xml("cut \xC3") == "cut " + replacement);      // truncated sequence
    CHECK(tempo::escape_xml("\xC0\xAF") == replacement + replacement); // overlong '/'
    CHECK(tempo::escape_xml("\xED\xA0\x80") ==
          replacement + replacement + replacement); // surrogate
    CHECK(tempo::escape_xml("\xEF\xBF\xBE") == replacement + replacement + replacement); // U+FFFE

    // Whatever goes in, the XML parser reads back the text (valid UTF-8 unchanged).
    for (const std::string& text :
         {std::string("<b>&amp;</b> \"'"), unicode, std::string("]]> <!-- --> <?pi?>")}) {
        const pt::ptree tree = parse_svg("<t a=\"" + tempo::escape_xml(text) + "\">" +
                                         tempo::escape_xml(text) + "</t>");
        CHECK(tree.get_child("t").data() == text);
        CHECK(attribute(tree.get_child("t"), "a") == text);
    }
}

TEST_CASE("svg: nice_ticks are equally spaced 1-2-5 steps covering the range") {
    std::mt19937_64 generator(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-4, 6);
    std::uniform_int_distribution<std::size_t> target(1, 12);
    for (int trial = 0; trial < 2000; ++trial) {
        const double scale = std::pow(10.0, exponent(generator));
        double low = unit(generator) * scale;
        double high = unit(generator) * scale;
        if (low > high) {
            std::swap(low, high);
        }
        if (trial % 10 == 0) {
            high = low; // a single value
        }
        const std::size_t count = target(generator);
        const std::vector<double> ticks = tempo::nice_ticks(low, high, count);
        REQUIRE(ticks.size() >= 2);
        const double step = ticks[1] - ticks[0];
        const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
        const double mantissa = step / magnitude;
        CHECK((std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
               std::abs(mantissa - 5) < 1e-6));
        for (std::size_t index = 1; index < ticks.size(); ++index) {
            CHECK(ticks[index] - ticks[index - 1] == doctest::Approx(step).epsilon(1e-9));
            CHECK(std::abs(std::remainder(ticks[index], step)) <= 1e-6 * step); // multiples
        }
        CHECK(ticks.front() <= low + 1e-9 * step);
        CHECK(ticks.back() >= high - 1e-9 * step);
        if (high > low) {
            // About `count` intervals: no other nice step (brute force over six decades)
            // gives a number of intervals closer to it.
            const double intervals = static_cast<double>(ticks.size() - 1);
            const double miss = std::abs(intervals - static_cast<double>(count));
            for (int power = -3; power <= 2; ++power) {
                for (const double other : {1.0, 2.0, 5.0}) {
                    const double candidate = other * magnitude * std::pow(10.0, power);
                    const double other_intervals =
                        std::ceil(high / candidate - 1e-9) - std::floor(low / candidate + 1e-9);
                    CHECK(miss <= std::abs(other_intervals - static_cast<double>(count)) + 1e-9);
                }
            }
            CHECK(ticks.size() <= 2 * count + 2);
        }
    }
    CHECK(tempo::nice_ticks(0, 14, 8) == std::vector<double>{0, 2, 4, 6, 8, 10, 12, 14});
    CHECK(tempo::nice_ticks(0, 11, 5) == std::vector<double>{0, 2, 4, 6, 8, 10, 12});
    CHECK(tempo::nice_ticks(0.6, 0.6000000000000001, 1).size() >= 2);
}

TEST_CASE("svg: nice_ticks rejects a range that is not finite or reversed") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(input_error_message([&] { (void)tempo::nice_ticks(nan, 1, 5); }) ==
          "nice_ticks: the range [nan, 1] must be finite");
    CHECK(input_error_message([&] { (void)tempo::nice_ticks(0, inf, 5); }) ==
          "nice_ticks: the range [0, inf] must be finite");
    CHECK(input_error_message([&] { (void)tempo::nice_ticks(-1.7e308, 1.7e308, 5); }) ==
          "nice_ticks: the range [-1.7e+308, 1.7e+308] must be finite");
    CHECK(input_error_message([&] { (void)tempo::nice_ticks(2, 1, 5); }) ==
          "nice_ticks: the range [2, 1] is reversed");
}

TEST_CASE("svg: gantt chart has one bar per action in the lane of its hand") {
    const tempo::plan shown = cereal_plan();
    tempo::gantt_options options;
    options.title = "prepare cereals";
    const std::string text = tempo::gantt_svg(shown, options);
    check_standalone(text);
    const pt::ptree tree = parse_svg(text);

    const std::vector<const pt::ptree*> lanes = find_all(tree, "g", "lane");
    REQUIRE(lanes.size() == 2);
    CHECK(attribute(*lanes[0], "data-hand") == "left");
    CHECK(attribute(*lanes[1], "data-hand") == "right");
    CHECK(find_all(*lanes[0], "text", "lane-label").front()->data() == "left hand");
    CHECK(find_all(*lanes[1], "text", "lane-label").front()->data() == "right hand");
    std::map<std::string, std::pair<double, double>> lane_span;
    for (const pt::ptree* lane : lanes) {
        const pt::ptree& background = *find_all(*lane, "rect", "lane-background").front();
        const double top = number_attribute(background, "y");
        lane_span[attribute(*lane, "data-hand")] = {top,
                                                    top + number_attribute(background, "height")};
    }
    CHECK(lane_span["left"].second <= lane_span["right"].first); // left above right

    const std::vector<const pt::ptree*> groups = find_all(tree, "g", "action");
    REQUIRE(groups.size() == shown.actions.size());
    CHECK(find_all(tree, "rect", "bar").size() == shown.actions.size());
    const std::vector<std::pair<double, double>> ticks = axis_ticks(tree, "tick");
    REQUIRE(ticks.size() >= 2);
    const double pixels_per_second =
        (ticks.back().second - ticks.front().second) / (ticks.back().first - ticks.front().first);
    const auto x_of = [&](double time) {
        return ticks.front().second + (time - ticks.front().first) * pixels_per_second;
    };

    std::set<std::size_t> seen;
    std::map<std::size_t, std::set<std::string>> fills_by_subtask;
    for (const pt::ptree* group : groups) {
        const std::size_t index = std::stoul(attribute(*group, "data-action"));
        REQUIRE(index < shown.actions.size());
        seen.insert(index);
        const tempo::planned_action& planned = shown.actions[index];
        CHECK(attribute(*group, "data-hand") == tempo::to_string(planned.performer));
        const std::vector<const pt::ptree*> bars = find_all(*group, "rect", "bar");
        REQUIRE(bars.size() == 1);
        const pt::ptree& bar = *bars.front();
        const double x = number_attribute(bar, "x");
        const double width = number_attribute(bar, "width");
        const double y = number_attribute(bar, "y");
        CHECK(std::abs(x - x_of(planned.time.start)) <= 0.02);
        CHECK(std::abs(x + width - x_of(planned.time.end)) <= 0.02);
        const std::pair<double, double> lane =
            lane_span[std::string(tempo::to_string(planned.performer))];
        CHECK(y >= lane.first);
        CHECK(y + number_attribute(bar, "height") <= lane.second);
        fills_by_subtask[planned.subtask].insert(attribute(bar, "fill"));

        const std::string tooltip = group->get_child("title").data();
        CHECK(tooltip.find(planned.label) != std::string::npos);
        CHECK(tooltip.find(tempo::detail::svg::fixed(planned.time.start, 2) + "\xE2\x80\x93" +
                           tempo::detail::svg::fixed(planned.time.end, 2) + " s") !=
              std::string::npos);
    }
    CHECK(seen.size() == shown.actions.size());
    REQUIRE(fills_by_subtask.size() == 2);
    CHECK(fills_by_subtask[0].size() == 1); // one colour per subtask ...
    CHECK(fills_by_subtask[1].size() == 1);
    CHECK(*fills_by_subtask[0].begin() != *fills_by_subtask[1].begin()); // ... and they differ

    const std::vector<const pt::ptree*> legend = find_all(tree, "g", "legend-item");
    REQUIRE(legend.size() == 2);
    CHECK(find_all(*legend[0], "text", "").front()->data() == "subtask 1");
    CHECK(find_all(*legend[1], "text", "").front()->data() == "subtask 2");
    CHECK(find_all(tree, "text", "title").front()->data() == "prepare cereals");
}

TEST_CASE("svg: with the paper's subtasks, bars take their home's colour and spanning ones a "
          "dashed outline") {
    tempo::plan shown = cereal_plan();
    // Bowl and cereals, milk, banana and knife; the bowl's hold spans the first two.
    const std::vector<std::size_t> home = {0, 0, 2, 2, 0, 0, 0, 1, 1, 1, 2, 2};
    tempo::chain_membership chains{3, home, {}};
    for (const std::size_t h : home) {
        chains.spans.push_back({h});
    }
    chains.spans[1] = {0, 1};
    shown.chains = chains;
    const pt::ptree tree = parse_svg(tempo::gantt_svg(shown));
    const std::vector<const pt::ptree*> spanning = find_all(tree, "rect", "spanning");
    REQUIRE(spanning.size() == 1);
    CHECK(attribute(*spanning.front(), "stroke-dasharray") == "4 3");
    std::map<std::size_t, std::set<std::string>> fills_by_home;
    for (const pt::ptree* group : find_all(tree, "g", "action")) {
        const std::size_t index = std::stoul(attribute(*group, "data-action"));
        const pt::ptree& bar = *find_all(*group, "rect", "bar").front();
        fills_by_home[home[index]].insert(attribute(bar, "fill"));
        const std::string tooltip = group->get_child("title").data();
        if (index == 1) {
            CHECK(has_class(bar, "spanning"));
            CHECK(tooltip.ends_with("spans subtask 1, subtask 2"));
        } else {
            CHECK_FALSE(has_class(bar, "spanning"));
            CHECK(tooltip.ends_with("subtask " + std::to_string(home[index] + 1)));
        }
    }
    REQUIRE(fills_by_home.size() == 3);
    std::set<std::string> colours;
    for (const auto& [subtask, fills] : fills_by_home) {
        CHECK(fills.size() == 1);
        colours.insert(*fills.begin());
    }
    CHECK(colours.size() == 3);
    CHECK(find_all(tree, "g", "legend-item").size() == 3);

    shown.chains->home.pop_back();
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown); }) ==
          "gantt_svg: plan.chains has 11 homes and 12 spans for 12 actions");
}

TEST_CASE("svg: gantt time axis has monotone ticks spanning the plan") {
    const tempo::plan shown = cereal_plan();
    for (const double width : {320.0, 560.0, 960.0, 2400.0}) {
        tempo::gantt_options options;
        options.width = width;
        const pt::ptree tree = parse_svg(tempo::gantt_svg(shown, options));
        const std::vector<std::pair<double, double>> ticks = axis_ticks(tree, "tick");
        REQUIRE(ticks.size() >= 2);
        const double step = ticks[1].first - ticks[0].first;
        for (std::size_t index = 1; index < ticks.size(); ++index) {
            CHECK(ticks[index].first - ticks[index - 1].first == doctest::Approx(step));
            CHECK(ticks[index].second > ticks[index - 1].second);
        }
        // Ticks lie on the axis, and the axis spans every bar; no gap wider than a step at
        // either end is left without a tick.
        const pt::ptree& axis = *find_all(tree, "g", "axis").front();
        const pt::ptree& axis_line = axis.get_child("line");
        const double axis_left = number_attribute(axis_line, "x1");
        const double axis_right = number_attribute(axis_line, "x2");
        for (const pt::ptree* bar : find_all(tree, "rect", "bar")) {
            CHECK(number_attribute(*bar, "x") >= axis_left - 0.01);
            CHECK(number_attribute(*bar, "x") + number_attribute(*bar, "width") <=
                  axis_right + 0.01);
        }
        CHECK(ticks.front().second >= axis_left - 0.01);
        CHECK(ticks.back().second <= axis_right + 0.01);
        CHECK(ticks.front().first <= shown.start() + step);
        CHECK(ticks.back().first >= shown.end() - step);
        CHECK(ticks.front().first <= shown.start());
    }
}

TEST_CASE("svg: gantt labels fit their bars or sit above them without overlapping") {
    const tempo::plan shown = cereal_plan();
    for (const double width : {320.0, 560.0, 960.0}) {
        tempo::gantt_options options;
        options.width = width;
        const pt::ptree tree = parse_svg(tempo::gantt_svg(shown, options));
        std::map<double, std::vector<std::pair<double, double>>> above_by_baseline;
        for (const pt::ptree* group : find_all(tree, "g", "action")) {
            const tempo::planned_action& planned =
                shown.actions[std::stoul(attribute(*group, "data-action"))];
            const pt::ptree& bar = *find_all(*group, "rect", "bar").front();
            const double bar_left = number_attribute(bar, "x");
            const double bar_right = bar_left + number_attribute(bar, "width");
            const std::vector<const pt::ptree*> labels = find_all(*group, "text", "label");
            REQUIRE(labels.size() <= 1);
            if (labels.empty()) {
                continue; // the tooltip holds it (checked above)
            }
            const pt::ptree& label = *labels.front();
            const std::string shown_text = label.data();
            const std::string full = planned.what.label();
            const std::string ellipsis = "\xE2\x80\xA6";
            const bool whole = shown_text == full;
            const bool shortened = shown_text.size() > ellipsis.size() &&
                                   shown_text.compare(shown_text.size() - ellipsis.size(),
                                                      ellipsis.size(), ellipsis) == 0 &&
                                   full.compare(0, shown_text.size() - ellipsis.size(), shown_text,
                                                0, shown_text.size() - ellipsis.size()) == 0;
            CHECK_MESSAGE((whole || shortened), shown_text);
            const double x = number_attribute(label, "x");
            const double y = number_attribute(label, "y");
            const double font_size = number_attribute(label, "font-size");
            const double text_width = tempo::detail::svg::text_width(shown_text, font_size);
            if (y > number_attribute(bar, "y")) { // inside
                CHECK(x - 0.5 * text_width >= bar_left);
                CHECK(x + 0.5 * text_width <= bar_right);
            } else {
                CHECK(whole);
                above_by_baseline[y].emplace_back(x - 0.5 * text_width, x + 0.5 * text_width);
            }
        }
        for (auto& [baseline, extents] : above_by_baseline) {
            std::sort(extents.begin(), extents.end());
            for (std::size_t index = 1; index < extents.size(); ++index) {
                CHECK(extents[index - 1].second <= extents[index].first);
            }
        }
    }
    // The long hold of the bowl has its whole label inside at the default width.
    const pt::ptree tree = parse_svg(tempo::gantt_svg(shown));
    for (const pt::ptree* group : find_all(tree, "g", "action")) {
        if (attribute(*group, "data-action") == "1") {
            const pt::ptree& label = *find_all(*group, "text", "label").front();
            CHECK(label.data() == "hold bowl");
            CHECK(number_attribute(label, "y") >
                  number_attribute(*find_all(*group, "rect", "bar").front(), "y"));
        }
    }
}

TEST_CASE("svg: gantt draws each demonstration's actions faintly beneath the plan's bars") {
    const tempo::plan shown = cereal_plan();
    tempo::gantt_options options;
    options.demonstrations = jittered_demonstrations(shown, 7, {{0, 3}, {4, 7}, {6, 11}});
    options.subtask_names = {"fill the bowl"};
    const pt::ptree tree = parse_svg(tempo::gantt_svg(shown, options));
    const std::vector<const pt::ptree*> bars = find_all(tree, "rect", "demonstration-bar");
    CHECK(bars.size() == 7 * shown.actions.size() - 3);

    std::map<std::string, std::pair<double, double>> lane_span;
    for (const pt::ptree* lane : find_all(tree, "g", "lane")) {
        const pt::ptree& background = *find_all(*lane, "rect", "lane-background").front();
        const double top = number_attribute(background, "y");
        lane_span[attribute(*lane, "data-hand")] = {top,
                                                    top + number_attribute(background, "height")};
    }
    std::map<std::string, double> plan_bar_bottom;
    std::map<std::string, std::string> fill_of_label;
    for (const pt::ptree* group : find_all(tree, "g", "action")) {
        const pt::ptree& bar = *find_all(*group, "rect", "bar").front();
        plan_bar_bottom[attribute(*group, "data-hand")] =
            number_attribute(bar, "y") + number_attribute(bar, "height");
        fill_of_label[shown.actions[std::stoul(attribute(*group, "data-action"))].what.label()] =
            attribute(bar, "fill");
    }
    for (const pt::ptree* bar : bars) {
        CHECK(number_attribute(*bar, "fill-opacity") < 1);
        const std::string tooltip = bar->get_child("title").data();
        const tempo::planned_action* owner = nullptr;
        for (const tempo::planned_action& planned : shown.actions) {
            if (tooltip.find(": " + planned.what.label() + ",") != std::string::npos) {
                owner = &planned;
            }
        }
        REQUIRE(owner != nullptr);
        const std::string hand(tempo::to_string(owner->performer));
        const double y = number_attribute(*bar, "y");
        CHECK(y >= plan_bar_bottom[hand]);
        CHECK(y + number_attribute(*bar, "height") <= lane_span[hand].second);
        CHECK(attribute(*bar, "fill") == fill_of_label[owner->what.label()]);
    }
    const std::vector<const pt::ptree*> legend = find_all(tree, "g", "legend-item");
    REQUIRE(legend.size() == 3);
    CHECK(find_all(*legend[0], "text", "").front()->data() == "fill the bowl");
    CHECK(find_all(*legend[1], "text", "").front()->data() == "subtask 2");
    CHECK(find_all(*legend[2], "text", "").front()->data() == "7 demonstrations");

    CHECK(find_all(parse_svg(tempo::gantt_svg(shown)), "rect", "demonstration-bar").empty());
}

TEST_CASE("svg: gantt escapes labels, titles and names") {
    tempo::plan shown = cereal_plan();
    shown.actions[1].what = {"pour & <stir>", "\"M\xC3\xBCsli\" 'n' \xE6\x97\xA5\xE6\x9C\xAC"};
    shown.actions[1].label = "left: " + shown.actions[1].what.label();
    tempo::gantt_options options;
    options.title = "Tom & Jerry's <plan>";
    options.subtask_names = {"a < b", "c & d"};
    options.demonstrations = jittered_demonstrations(shown, 2, {});
    options.demonstration_names = {"take \"0\"", "take <1>"};
    const std::string text = tempo::gantt_svg(shown, options);
    check_standalone(text);
    CHECK(text.find("<stir>") == std::string::npos);
    CHECK(text.find("<plan>") == std::string::npos);
    const pt::ptree tree = parse_svg(text);
    CHECK(tree.get_child("svg.title").data() == options.title);
    CHECK(find_all(tree, "text", "title").front()->data() == options.title);
    bool found_label = false;
    for (const pt::ptree* group : find_all(tree, "g", "action")) {
        if (attribute(*group, "data-action") == "1") {
            CHECK(group->get_child("title").data().find(shown.actions[1].label) !=
                  std::string::npos);
            for (const pt::ptree* label : find_all(*group, "text", "label")) {
                found_label = label->data() == shown.actions[1].what.label();
            }
        }
    }
    CHECK(found_label);
    const std::vector<const pt::ptree*> legend = find_all(tree, "g", "legend-item");
    CHECK(find_all(*legend[0], "text", "").front()->data() == "a < b");
    CHECK(find_all(*legend[1], "text", "").front()->data() == "c & d");
    std::set<std::string> tooltip_names;
    for (const pt::ptree* bar : find_all(tree, "rect", "demonstration-bar")) {
        const std::string tooltip = bar->get_child("title").data();
        tooltip_names.insert(tooltip.substr(0, tooltip.find(':')));
    }
    CHECK(tooltip_names == std::set<std::string>{"take \"0\"", "take <1>"});
}

TEST_CASE("svg: an empty plan gives empty lanes with a note") {
    const std::string text = tempo::gantt_svg(tempo::plan{});
    check_standalone(text);
    const pt::ptree tree = parse_svg(text);
    CHECK(find_all(tree, "g", "lane").size() == 2);
    CHECK(find_all(tree, "g", "action").empty());
    CHECK(find_all(tree, "g", "tick").empty());
    CHECK(find_all(tree, "g", "legend-item").empty());
    REQUIRE(find_all(tree, "text", "note").size() == 1);
    CHECK(find_all(tree, "text", "note").front()->data() == "the plan has no actions");
}

TEST_CASE("svg: pictures are deterministic") {
    const tempo::plan shown = cereal_plan();
    tempo::gantt_options options;
    options.title = "again";
    options.demonstrations = jittered_demonstrations(shown, 5, {{1, 1}});
    const std::string first = tempo::gantt_svg(shown, options);
    const tempo::plan copy = cereal_plan();
    const tempo::gantt_options options_copy = options;
    CHECK(tempo::gantt_svg(copy, options_copy) == first);
    CHECK(tempo::gantt_svg(shown, options) == first);

    tempo::line_chart chart;
    chart.series = {{"a", {1, 2, 3}, {0.1, 0.25, 0.2}, {0, 0.2, 0.1}, {0.3, 0.3, 0.3}, "range"}};
    CHECK(tempo::line_chart_svg(chart) == tempo::line_chart_svg(chart));
    // Coordinates carry at most two decimals, whatever the inputs.
    chart.series[0].y = {1.0 / 3, 2.0 / 3, 0.1 + 0.2};
    for (const std::string& text : {tempo::line_chart_svg(chart), first}) {
        const pt::ptree tree = parse_svg(text);
        std::size_t numbers = 0;
        for (const pt::ptree* element : find_all(tree, "", "")) {
            for (const char* name :
                 {"x", "y", "x1", "y1", "x2", "y2", "cx", "cy", "r", "width", "height", "d"}) {
                const std::string value = attribute(*element, name);
                for (std::size_t at = value.find('.'); at != std::string::npos;
                     at = value.find('.', at + 1)) {
                    std::size_t digits = 0;
                    while (at + 1 + digits < value.size() &&
                           std::isdigit(static_cast<unsigned char>(value[at + 1 + digits]))) {
                        ++digits;
                    }
                    CHECK_MESSAGE(digits <= 2, value);
                    ++numbers;
                }
            }
        }
        CHECK(numbers > 10);
    }
}

TEST_CASE("svg: gantt rejects bad times, sizes and indices naming where") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    tempo::plan shown = cereal_plan();
    shown.actions[5].time.start = nan;
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown); }) ==
          "gantt_svg: plan action 5 (right: pour cereals) time = [nan, 3.5] is not a valid "
          "interval: its ends must be finite");

    shown = cereal_plan();
    shown.actions[2].time = {9.8, 9.0};
    CHECK(
        input_error_message([&] {
            (void)tempo::gantt_svg(shown);
        }).find("plan action 2 (left: approach banana) time = [9.8, 9] is not a valid interval") !=
        std::string::npos);

    shown = cereal_plan();
    shown.actions[4].action = 9;
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown); }) ==
          "gantt_svg: plan action at position 4 has index 9 (plan.actions[a].action must be a)");

    shown = cereal_plan();
    tempo::gantt_options options;
    options.demonstrations = jittered_demonstrations(shown, 3, {});
    options.demonstrations[1].pop_back();
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown, options); }) ==
          "gantt_svg: gantt_options.demonstrations[1] has 11 entries, the plan has 12 actions");

    options.demonstrations = jittered_demonstrations(shown, 3, {});
    options.demonstrations[2][3] = tempo::interval{1.0, std::numeric_limits<double>::infinity()};
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown, options); }) ==
          "gantt_svg: gantt_options.demonstrations[2], plan action 3 (left: hold banana) = "
          "[1, inf] is not a valid interval: its ends must be finite");

    options.demonstrations = jittered_demonstrations(shown, 3, {});
    options.demonstration_names = {"only one"};
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown, options); }) ==
          "gantt_svg: gantt_options.demonstration_names has 1 names for 3 demonstrations");

    options = {};
    options.width = 100;
    CHECK(input_error_message([&] { (void)tempo::gantt_svg(shown, options); }) ==
          "gantt_svg: gantt_options.width = 100 is too small or not finite (at least 320)");
    options.width = nan;
    CHECK(input_error_message([&] {
              (void)tempo::gantt_svg(shown, options);
          }).find("gantt_options.width = nan") != std::string::npos);
}

TEST_CASE("svg: line chart has a line per series, bands where given, and a legend") {
    tempo::line_chart chart;
    chart.title = "learning curve";
    chart.x_label = "demonstrations";
    chart.y_label = "distance [s]";
    tempo::line_series banded{"tempo",
                              {2, 4, 6, 8, 10},
                              {2.0, 1.4, 1.1, 0.9, 0.85},
                              {1.5, 1.0, 0.8, 0.7, 0.6},
                              {3.1, 2.0, 1.5, 1.2, 1.0},
                              "min-max"};
    tempo::line_series plain{"medoid", {2, 4, 6, 8, 10}, {2.2, 1.6, 1.4, 1.3, 1.25}, {}, {}, ""};
    tempo::line_series single{"one run", {7}, {-0.3}, {-0.5}, {0.1}, ""};
    chart.series = {banded, plain, single};
    const std::string text = tempo::line_chart_svg(chart);
    check_standalone(text);
    const pt::ptree tree = parse_svg(text);

    CHECK(find_all(tree, "path", "line").size() == 3);
    CHECK(find_all(tree, "path", "band").size() == 2);
    CHECK(find_all(tree, "", "marker").size() == 5 + 5 + 1 + 3); // points, then 3 legend lines
    const std::vector<const pt::ptree*> legend = find_all(tree, "g", "legend-item");
    REQUIRE(legend.size() == 4); // three series, and the one band with a label
    CHECK(find_all(*legend[0], "text", "").front()->data() == "tempo");
    CHECK(find_all(*legend[1], "text", "").front()->data() == "min-max");
    CHECK(find_all(*legend[2], "text", "").front()->data() == "medoid");
    CHECK(find_all(*legend[3], "text", "").front()->data() == "one run");

    // The band of the banded series outlines 2n points.
    const std::vector<const pt::ptree*> series_groups = find_all(tree, "g", "series");
    REQUIRE(series_groups.size() == 3);
    const std::string outline =
        attribute(*find_all(*series_groups[0], "path", "band").front(), "d");
    CHECK(std::count(outline.begin(), outline.end(), 'L') == 9);
    CHECK(find_all(*series_groups[1], "path", "band").empty());

    // Ticks: monotone, covering every value drawn; markers sit where the axes say.
    const std::vector<std::pair<double, double>> x_ticks = axis_ticks(tree, "x-tick");
    std::vector<std::pair<double, double>> y_ticks;
    for (const pt::ptree* tick : find_all(tree, "g", "y-tick")) {
        y_ticks.emplace_back(number_attribute(*tick, "data-value"),
                             number_attribute(tick->get_child("line"), "y1"));
    }
    REQUIRE(x_ticks.size() >= 2);
    REQUIRE(y_ticks.size() >= 2);
    for (std::size_t index = 1; index < x_ticks.size(); ++index) {
        CHECK(x_ticks[index].first > x_ticks[index - 1].first);
        CHECK(x_ticks[index].second > x_ticks[index - 1].second);
    }
    for (std::size_t index = 1; index < y_ticks.size(); ++index) {
        CHECK(y_ticks[index].first > y_ticks[index - 1].first);
        CHECK(y_ticks[index].second < y_ticks[index - 1].second); // up the page
    }
    CHECK(x_ticks.front().first <= 2);
    CHECK(x_ticks.back().first >= 10);
    CHECK(y_ticks.front().first <= -0.5);
    CHECK(y_ticks.back().first >= 3.1);
    const auto x_of = [&](double x) {
        return x_ticks.front().second + (x - x_ticks.front().first) *
                                            (x_ticks.back().second - x_ticks.front().second) /
                                            (x_ticks.back().first - x_ticks.front().first);
    };
    const auto y_of = [&](double y) {
        return y_ticks.front().second + (y - y_ticks.front().first) *
                                            (y_ticks.back().second - y_ticks.front().second) /
                                            (y_ticks.back().first - y_ticks.front().first);
    };
    const std::vector<const pt::ptree*> circles = find_all(*series_groups[0], "circle", "marker");
    REQUIRE(circles.size() == 5);
    for (std::size_t point = 0; point < 5; ++point) {
        CHECK(std::abs(number_attribute(*circles[point], "cx") - x_of(banded.x[point])) <= 0.02);
        CHECK(std::abs(number_attribute(*circles[point], "cy") - y_of(banded.y[point])) <= 0.02);
        CHECK(circles[point]->get_child("title").data().find("tempo: x = ") == 0);
    }
}

TEST_CASE("svg: line chart escapes its texts and notes when there is no data") {
    tempo::line_chart chart;
    chart.title = "<b>curve</b> & more";
    chart.x_label = "n \"demos\"";
    chart.y_label = "d 's'";
    chart.series = {{"tempo & co <1>", {1, 2}, {3, 4}, {}, {}, ""}};
    const std::string text = tempo::line_chart_svg(chart);
    CHECK(text.find("<b>") == std::string::npos);
    const pt::ptree tree = parse_svg(text);
    CHECK(tree.get_child("svg.title").data() == chart.title);
    const std::vector<const pt::ptree*> axis_labels = find_all(tree, "text", "axis-label");
    REQUIRE(axis_labels.size() == 2);
    CHECK(axis_labels[0]->data() == chart.x_label);
    CHECK(axis_labels[1]->data() == chart.y_label);
    CHECK(find_all(tree, "text", "legend-label").front()->data() == "tempo & co <1>");
    CHECK(find_all(tree, "text", "note").empty());

    for (const tempo::line_chart& empty :
         {tempo::line_chart{},
          tempo::line_chart{"t", "x", "y", {{"nothing yet", {}, {}, {}, {}, ""}}}}) {
        const std::string picture = tempo::line_chart_svg(empty);
        check_standalone(picture);
        const pt::ptree parsed = parse_svg(picture);
        REQUIRE(find_all(parsed, "text", "note").size() == 1);
        CHECK(find_all(parsed, "text", "note").front()->data() == "no data");
        CHECK(find_all(parsed, "path", "line").empty());
        CHECK(find_all(parsed, "g", "legend-item").size() == empty.series.size());
    }
}

TEST_CASE("svg: line chart rejects bad values and sizes naming the series") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    tempo::line_chart chart;
    chart.series = {{"fine", {1, 2}, {1, 2}, {}, {}, ""},
                    {"b", {1, 2, 3}, {1, 2, nan}, {}, {}, ""}};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\"): y[2] = nan is not finite");
    chart.series[1] = {"b", {1, inf}, {1, 2}, {}, {}, ""};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\"): x[1] = inf is not finite");
    chart.series[1] = {"b", {1, 2}, {1, 2}, {0, 1}, {2, -inf}, ""};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\"): high[1] = -inf is not finite");
    chart.series[1] = {"b", {1, 2, 3}, {1, 2}, {}, {}, ""};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\") has 3 x values and 2 y values");
    chart.series[1] = {"b", {1, 2}, {1, 2}, {0, 1}, {}, ""};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\") has 2 points but 2 low and 0 high values (both "
          "empty, or one per point)");
    chart.series[1] = {"b", {1, 2}, {1, 2}, {0, 3}, {2, 2.5}, ""};
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: series 1 (\"b\"): low[1] = 3 is above high[1] = 2.5");
    chart.series.pop_back();
    chart.width = 10;
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: line_chart.width = 10 is too small or not finite (at least 240)");
    chart.width = 720;
    chart.height = inf;
    CHECK(input_error_message([&] { (void)tempo::line_chart_svg(chart); }) ==
          "line_chart_svg: line_chart.height = inf is too small or not finite (at least 160)");
}

TEST_SUITE_END();

} // namespace tempo_tests::svg
