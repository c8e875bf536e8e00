// Pictures as standalone SVG text: a Gantt chart of a plan (one lane per hand, optionally the
// demonstrations beneath it) and a line chart with spread bands (learning curves). The output
// is a complete document (xmlns, viewBox, white background, no scripts, no external fonts or
// images) and is byte-for-byte deterministic: numbers are printed with std::to_chars at a fixed
// precision, never through a locale. Every piece of text is XML-escaped. Nothing here may read
// or write files, measure real fonts, or draw a value it has not checked to be finite.
//
// Text widths are estimated (per code point, for a sans-serif face at a given size), so that
// labels can be placed without a font engine: the estimates lean wide so that a label judged
// to fit does fit in the common faces (DejaVu Sans, Helvetica, Arial).
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "tempo/core/error.hpp"
#include "tempo/core/format.hpp"
#include "tempo/plan/plan.hpp"
#include "tempo/task/demonstration.hpp"
#include "tempo/timing/interval.hpp"

namespace tempo {

struct gantt_options {
    std::string title;
    /// Per demonstration, per plan action index: that action's interval in the demonstration,
    /// already aligned to the plan's time frame by the caller; nullopt where it does not occur.
    std::vector<std::vector<std::optional<interval>>> demonstrations;
    /// Optional, one per demonstration: shown in the tooltips of its bars.
    std::vector<std::string> demonstration_names;
    /// Legend names by subtask position; a missing or empty entry reads "subtask N" (1-based).
    std::vector<std::string> subtask_names;
    double width = 960;
    std::string time_label = "time [s]";
};

struct line_series {
    std::string name;
    std::vector<double> x, y;
    /// Both empty, or one value per point each: the shaded spread band (what it spans, e.g.
    /// min–max or the quartiles, is the caller's choice and belongs in band_label).
    std::vector<double> low, high;
    /// Legend text of the band; when empty the band has no legend entry of its own.
    std::string band_label;
};

struct line_chart {
    std::string title, x_label, y_label;
    /// Points are joined in the order given.
    std::vector<line_series> series;
    double width = 720;
    double height = 440;
};

namespace detail::svg {

struct code_point {
    std::size_t offset = 0;
    std::size_t length = 0;
    char32_t value = 0;
    bool valid = false; ///< false for bytes that are not UTF-8 or not allowed in XML 1.0
};

/// Decodes UTF-8; each malformed byte becomes one invalid code point of length 1, so that
/// text from anywhere can be shown (as U+FFFD) instead of producing a broken document.
inline std::vector<code_point> decode_utf8(std::string_view text) {
    std::vector<code_point> points;
    std::size_t at = 0;
    while (at < text.size()) {
        const auto lead = static_cast<unsigned char>(text[at]);
        code_point point{at, 1, lead, false};
        if (lead < 0x80) {
            point.valid = lead >= 0x20 || lead == '\t' || lead == '\n' || lead == '\r';
            points.push_back(point);
            ++at;
            continue;
        }
        std::size_t length = 0;
        char32_t value = 0;
        char32_t smallest = 0;
        if ((lead & 0xE0U) == 0xC0U) {
            length = 2;
            value = lead & 0x1FU;
            smallest = 0x80;
        } else if ((lead & 0xF0U) == 0xE0U) {
            length = 3;
            value = lead & 0x0FU;
            smallest = 0x800;
        } else if ((lead & 0xF8U) == 0xF0U) {
            length = 4;
            value = lead & 0x07U;
            smallest = 0x10000;
        }
        bool well_formed = length > 0 && at + length <= text.size();
        for (std::size_t next = 1; well_formed && next < length; ++next) {
            const auto continuation = static_cast<unsigned char>(text[at + next]);
            well_formed = (continuation & 0xC0U) == 0x80U;
            value = (value << 6U) | (continuation & 0x3FU);
        }
        well_formed = well_formed && value >= smallest && value <= 0x10FFFF &&
                      !(value >= 0xD800 && value <= 0xDFFF) && value != 0xFFFE && value != 0xFFFF;
        if (well_formed) {
            point.length = length;
            point.value = value;
            point.valid = true;
        }
        points.push_back(point);
        at += point.length;
    }
    return points;
}

inline constexpr std::string_view replacement_character = "\xEF\xBF\xBD";
inline constexpr std::string_view ellipsis = "\xE2\x80\xA6";

} // namespace detail::svg

/// `text` made safe for XML character data and attribute values: & < > " ' become entities;
/// bytes that are not UTF-8, and characters XML 1.0 forbids (controls other than tab, line
/// feed and carriage return), become U+FFFD so that they stay visible. Other Unicode passes.
[[nodiscard]] inline std::string escape_xml(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const detail::svg::code_point& point : detail::svg::decode_utf8(text)) {
        if (!point.valid) {
            out += detail::svg::replacement_character;
            continue;
        }
        switch (point.value) {
        case U'&': out += "&amp;"; break;
        case U'<': out += "&lt;"; break;
        case U'>': out += "&gt;"; break;
        case U'"': out += "&quot;"; break;
        case U'\'': out += "&apos;"; break;
        default: out.append(text.substr(point.offset, point.length));
        }
    }
    return out;
}

namespace detail::svg {

/// Advances of printable ASCII (space to tilde) in DejaVu Sans, in em: the widest of the common
/// sans-serif faces, so estimates made with it are safe for Helvetica and Arial too.
inline constexpr std::array<double, 95> ascii_advances = {
    0.318, 0.401, 0.460, 0.838, 0.636, 0.950, 0.780, 0.275, 0.390, 0.390, 0.500, 0.838,
    0.318, 0.361, 0.318, 0.337, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636, 0.636,
    0.636, 0.636, 0.337, 0.337, 0.838, 0.838, 0.838, 0.531, 1.000, 0.684, 0.686, 0.698,
    0.770, 0.632, 0.575, 0.775, 0.752, 0.295, 0.295, 0.656, 0.557, 0.863, 0.748, 0.787,
    0.603, 0.787, 0.695, 0.635, 0.611, 0.732, 0.684, 0.989, 0.685, 0.611, 0.685, 0.390,
    0.337, 0.390, 0.838, 0.500, 0.500, 0.613, 0.635, 0.550, 0.635, 0.615, 0.352, 0.635,
    0.634, 0.278, 0.278, 0.579, 0.278, 0.974, 0.634, 0.612, 0.635, 0.635, 0.411, 0.521,
    0.392, 0.634, 0.592, 0.818, 0.592, 0.592, 0.525, 0.636, 0.337, 0.636, 0.838};

/// Estimated advance of one code point in em, with a small margin for rendering differences.
inline double advance_in_em(char32_t value) {
    constexpr double margin = 1.04;
    if (value >= 0x20 && value <= 0x7E) {
        return margin * ascii_advances[value - 0x20];
    }
    if (value >= 0x2E80 && value <= 0xFFDC) {
        return 1.0; // CJK, Hangul, full-width forms
    }
    return margin * 0.7;
}

inline double text_width(std::string_view text, double font_size) {
    double width = 0;
    for (const code_point& point : decode_utf8(text)) {
        width += advance_in_em(point.valid ? point.value : 0xFFFD);
    }
    return width * font_size;
}

/// The longest prefix of `text` (whole code points) that, followed by an ellipsis, fits in
/// `available` pixels; empty when not even one code point does.
inline std::string abbreviate(std::string_view text, double font_size, double available) {
    double width = text_width(ellipsis, font_size);
    std::size_t end = 0;
    for (const code_point& point : decode_utf8(text)) {
        width += advance_in_em(point.valid ? point.value : 0xFFFD) * font_size;
        if (width > available) {
            break;
        }
        end = point.offset + point.length;
    }
    if (end == 0) {
        return {};
    }
    std::string shortened(text.substr(0, end));
    while (!shortened.empty() && shortened.back() == ' ') {
        shortened.pop_back();
    }
    return shortened + std::string(ellipsis);
}

/// Fixed-point text with at most `decimals` digits after the point, trailing zeros dropped.
inline std::string number(double value, int decimals = 2) {
    char buffer[64];
    const std::to_chars_result written =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    std::string text = written.ec == std::errc{} ? std::string(buffer, written.ptr) : "0";
    if (text.find('.') != std::string::npos) {
        while (text.back() == '0') {
            text.pop_back();
        }
        if (text.back() == '.') {
            text.pop_back();
        }
    }
    if (text == "-0") {
        text = "0";
    }
    return text;
}

/// Fixed-point text with exactly `decimals` digits (tick labels and times line up).
inline std::string fixed(double value, int decimals) {
    char buffer[64];
    const std::to_chars_result written =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    std::string text = written.ec == std::errc{} ? std::string(buffer, written.ptr) : "0";
    if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) {
        text.erase(0, 1);
    }
    return text;
}

/// A tick label: fixed() with a typographic minus sign.
inline std::string tick_text(double value, int decimals) {
    std::string text = fixed(value, decimals);
    if (text.front() == '-') {
        text.replace(0, 1, "\xE2\x88\x92");
    }
    return text;
}

struct tick_scale {
    std::vector<double> ticks;
    double step = 1;
    int decimals = 0;
};

inline tick_scale make_ticks(double low, double high, std::size_t target_count,
                             std::string_view where) {
    if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(high - low)) {
        throw input_error(std::string(where) + ": the range [" + format_number(low) + ", " +
                          format_number(high) + "] must be finite");
    }
    if (low > high) {
        throw input_error(std::string(where) + ": the range [" + format_number(low) + ", " +
                          format_number(high) + "] is reversed");
    }
    if (low == high) {
        const double pad = low == 0 ? 1.0 : std::abs(low) * 0.1;
        low -= pad;
        high += pad;
    }
    const double target = static_cast<double>(std::max<std::size_t>(target_count, 1));
    const double magnitude = std::pow(10.0, std::floor(std::log10((high - low) / target)));
    // The tolerance keeps 0.6 / 0.2 = 2.9999999999999996 from adding a tick below the data.
    const auto first_tick = [&](double step) { return std::floor(low / step + 1e-9); };
    const auto last_tick = [&](double step) { return std::ceil(high / step - 1e-9); };
    // The nice step whose tick intervals are closest in number to the target (ties: fewer).
    // Judging the count after rounding the ends out, rather than the raw step, keeps an axis
    // over [0, 11] at 0–12 in steps of 2 instead of 0–15 in steps of 5.
    tick_scale scale;
    double best_miss = std::numeric_limits<double>::infinity();
    for (const double decade : {10.0, 1.0, 0.1}) {
        for (const double mantissa : {5.0, 2.0, 1.0}) {
            const double step = mantissa * decade * magnitude;
            const double miss = std::abs(last_tick(step) - first_tick(step) - target);
            if (miss < best_miss) {
                best_miss = miss;
                scale.step = step;
            }
        }
    }
    const double first = first_tick(scale.step);
    const double last = std::max(last_tick(scale.step), first + 1);
    for (double k = first; k <= last + 0.5; k += 1) {
        scale.ticks.push_back(k * scale.step);
    }
    scale.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(scale.step) + 1e-9)));
    return scale;
}

/// The Okabe–Ito palette without black, ordered so that neighbours contrast most.
inline constexpr std::array<std::string_view, 7> palette = {
    "#0072B2", "#E69F00", "#009E73", "#D55E00", "#56B4E9", "#CC79A7", "#F0E442"};

inline std::string_view colour(std::size_t index) { return palette[index % palette.size()]; }

inline double relative_luminance(std::string_view hex) {
    double luminance = 0;
    const std::array<double, 3> weights = {0.2126, 0.7152, 0.0722};
    for (std::size_t channel = 0; channel < 3; ++channel) {
        unsigned value = 0;
        std::from_chars(hex.data() + 1 + 2 * channel, hex.data() + 3 + 2 * channel, value, 16);
        const double srgb = value / 255.0;
        const double linear =
            srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4);
        luminance += weights[channel] * linear;
    }
    return luminance;
}

inline constexpr std::string_view ink = "#1a1a1a";
inline constexpr std::string_view muted_ink = "#555555";
inline constexpr std::string_view grid_colour = "#e3e3e3";

/// White or near-black, whichever contrasts more with the fill (WCAG contrast ratio).
inline std::string_view text_colour_on(std::string_view fill) {
    const double background = relative_luminance(fill) + 0.05;
    const double with_white = 1.05 / background;
    const double with_ink = background / (relative_luminance(ink) + 0.05);
    return with_white >= with_ink ? std::string_view("#ffffff") : ink;
}

/// One attribute, ` name="value"`, with the value escaped or printed at fixed precision.
inline std::string attribute(std::string_view name, std::string_view value) {
    return " " + std::string(name) + "=\"" + escape_xml(value) + "\"";
}
inline std::string attribute(std::string_view name, double value) {
    return " " + std::string(name) + "=\"" + number(value) + "\"";
}

inline void check_size(double value, double smallest, std::string_view where) {
    if (!std::isfinite(value) || value < smallest) {
        throw input_error(std::string(where) + " = " + format_number(value) +
                          " is too small or not finite (at least " + format_number(smallest) + ")");
    }
}

inline constexpr std::string_view font_family =
    "'DejaVu Sans', Helvetica, Arial, 'Liberation Sans', sans-serif";

inline std::string open_document(double width, double height, std::string_view title) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\"" + attribute("width", width) +
           attribute("height", height) + " viewBox=\"0 0 " + number(width) + " " + number(height) +
           "\" font-family=\"" + std::string(font_family) + "\" role=\"img\">\n";
    out += "<title>" + std::string(title) + "</title>\n";
    out += "<rect class=\"background\" x=\"0\" y=\"0\"" + attribute("width", width) +
           attribute("height", height) + " fill=\"#ffffff\"/>\n";
    return out;
}

inline std::string text_element(std::string_view css_class, double x, double y,
                                std::string_view escaped_text, std::string_view anchor,
                                double font_size, std::string_view fill,
                                std::string_view extra = {}) {
    return "<text" + attribute("class", css_class) + attribute("x", x) + attribute("y", y) +
           attribute("text-anchor", anchor) + attribute("font-size", font_size) +
           attribute("fill", fill) + std::string(extra) + ">" + std::string(escaped_text) +
           "</text>\n";
}

/// The baseline that centres a line of text of this size on `middle`.
inline double centred_baseline(double middle, double font_size) {
    return middle + 0.35 * font_size;
}

/// A one-pixel line: grid lines, axis lines and tick marks.
inline std::string thin_line(double x1, double y1, double x2, double y2, std::string_view stroke) {
    return "<line" + attribute("x1", x1) + attribute("y1", y1) + attribute("x2", x2) +
           attribute("y2", y2) + attribute("stroke", stroke) + " stroke-width=\"1\"/>\n";
}

inline std::string chart_title(std::string_view title, double x, double baseline) {
    return text_element("title", x, baseline, escape_xml(title), "start", 18, ink,
                        " font-weight=\"bold\"");
}

/// An italic remark centred on (x, middle), where a chart has nothing to draw.
inline std::string empty_chart_note(std::string_view text, double x, double middle) {
    return text_element("note", x, centred_baseline(middle, 13), text, "middle", 13, muted_ink,
                        " font-style=\"italic\"");
}

/// A tick on a horizontal axis at `axis_y`: its mark below the axis and its label below that.
inline std::string x_axis_tick(std::string_view css_class, double x, double axis_y, double tick,
                               int decimals) {
    std::string out = "<g" + attribute("class", css_class) +
                      attribute("data-value", fixed(tick, decimals)) + ">\n";
    out += thin_line(x, axis_y, x, axis_y + 5, muted_ink);
    out += text_element("tick-label", x, axis_y + 18, tick_text(tick, decimals), "middle", 11,
                        muted_ink);
    return out + "</g>\n";
}

} // namespace detail::svg

/// Axis ticks on 1–2–5 steps (times a power of ten) spanning [low, high]: increasing, equally
/// spaced multiples of the step, the first ≤ low and the last ≥ high (to within rounding of
/// the step), with the step whose number of intervals is closest to `target_count` (ties go
/// to fewer). A single value gets a range padded around it. A range that is not finite or
/// reversed raises input_error.
[[nodiscard]] inline std::vector<double> nice_ticks(double low, double high,
                                                    std::size_t target_count) {
    return detail::svg::make_ticks(low, high, target_count, "nice_ticks").ticks;
}

namespace detail::svg {

struct gantt_label {
    enum class placement { inside, above, hidden } where = placement::hidden;
    std::string text;    ///< what is shown (the whole label, or abbreviated)
    std::size_t row = 0; ///< for labels above the bar: 0 is nearest to the bar
    double centre = 0;
    double font_size = 12;
    /// For labels above the nearest row: a line down to the bar makes clear whose label it is;
    /// drawn only where it crosses no label of the nearer rows.
    bool leader = false;
};

inline constexpr double gantt_font_size = 12;
inline constexpr double gantt_small_font_size = 10.5;
inline constexpr double gantt_bar_height = 26;
inline constexpr double gantt_label_row_height = 16;
inline constexpr std::size_t gantt_label_rows = 2;

/// Places the labels of one lane's bars, in time order: inside when the whole label fits (at
/// the normal size, else a little smaller), else above the bar in the first row where it
/// collides with nothing, else abbreviated inside, else only in the tooltip.
inline std::vector<gantt_label> place_lane_labels(
    const std::vector<std::string>& labels, const std::vector<std::pair<double, double>>& bars,
    double plot_left, double plot_right) {
    constexpr double padding = 5;
    constexpr double gap = 8;
    std::vector<gantt_label> placed(labels.size());
    std::array<std::vector<std::pair<double, double>>, gantt_label_rows> taken;
    for (std::size_t index = 0; index < labels.size(); ++index) {
        const double left = bars[index].first;
        const double right = bars[index].second;
        const double width = text_width(labels[index], gantt_font_size);
        gantt_label& label = placed[index];
        label.centre = 0.5 * (left + right);
        if (width + 2 * padding <= right - left) {
            label.where = gantt_label::placement::inside;
            label.text = labels[index];
            continue;
        }
        if (text_width(labels[index], gantt_small_font_size) + padding <= right - left) {
            label.where = gantt_label::placement::inside;
            label.text = labels[index];
            label.font_size = gantt_small_font_size;
            continue;
        }
        const double start =
            std::max(plot_left, std::min(label.centre - 0.5 * width, plot_right - width));
        const std::pair<double, double> extent{start, start + width};
        for (std::size_t row = 0; row < gantt_label_rows; ++row) {
            const bool collides =
                std::any_of(taken[row].begin(), taken[row].end(), [&](const auto& other) {
                    return extent.first < other.second + gap && other.first < extent.second + gap;
                });
            if (!collides) {
                taken[row].push_back(extent);
                label.where = gantt_label::placement::above;
                label.text = labels[index];
                label.row = row;
                label.centre = 0.5 * (extent.first + extent.second);
                break;
            }
        }
        if (label.where == gantt_label::placement::hidden) {
            label.text = abbreviate(labels[index], gantt_small_font_size, right - left - padding);
            if (!label.text.empty()) {
                label.where = gantt_label::placement::inside;
                label.font_size = gantt_small_font_size;
            }
        }
    }
    for (std::size_t index = 0; index < placed.size(); ++index) {
        gantt_label& label = placed[index];
        if (label.where != gantt_label::placement::above || label.row == 0) {
            continue;
        }
        const double bar_centre = 0.5 * (bars[index].first + bars[index].second);
        label.leader = true;
        for (std::size_t row = 0; row < label.row; ++row) {
            label.leader =
                label.leader &&
                std::none_of(taken[row].begin(), taken[row].end(), [&](const auto& other) {
                    return other.first - 3 < bar_centre && bar_centre < other.second + 3;
                });
        }
    }
    return placed;
}

struct gantt_legend_entry {
    std::string text;
    std::string_view fill;
    bool faint = false; ///< drawn as thin stripes, like the demonstrations' bars
};

struct gantt_legend_item {
    gantt_legend_entry entry;
    double x = 0, y = 0; ///< the swatch's top left corner
};

/// Lays the legend out in rows from `left`, wrapped before `right`, starting at `cursor`;
/// moves `cursor` below it (not at all when there is nothing to show).
inline std::vector<gantt_legend_item> place_gantt_legend(
    const std::vector<gantt_legend_entry>& legend, double left, double right, double& cursor) {
    if (legend.empty()) {
        return {};
    }
    std::vector<gantt_legend_item> placed;
    cursor += 8;
    double x = left;
    for (const gantt_legend_entry& entry : legend) {
        const double item_width = 18 + text_width(entry.text, gantt_font_size) + 22;
        if (x > left && x + item_width > right) {
            x = left;
            cursor += 20;
        }
        placed.push_back({entry, x, cursor});
        x += item_width;
    }
    cursor += 13;
    return placed;
}

inline std::string gantt_legend(const std::vector<gantt_legend_item>& legend) {
    if (legend.empty()) {
        return {};
    }
    std::string out = "<g class=\"legend\">\n";
    for (const auto& [entry, x, y] : legend) {
        out += "<g class=\"legend-item\">\n";
        if (entry.faint) {
            for (int stripe = 0; stripe < 3; ++stripe) {
                out += "<rect" + attribute("x", x + (stripe == 1 ? 1.5 : 0)) +
                       attribute("y", y + 1 + 4.0 * stripe) + attribute("width", 11.5) +
                       attribute("height", 2.5) + attribute("fill", entry.fill) +
                       " fill-opacity=\"0.45\"/>\n";
            }
        } else {
            out += "<rect" + attribute("x", x) + attribute("y", y) + attribute("width", 13) +
                   attribute("height", 13) + attribute("rx", 3) + attribute("fill", entry.fill) +
                   "/>\n";
        }
        out += text_element("legend-label", x + 18, centred_baseline(y + 6.5, gantt_font_size),
                            escape_xml(entry.text), "start", gantt_font_size, ink);
        out += "</g>\n";
    }
    return out + "</g>\n";
}

/// One action: a group with its tooltip, its bar and its label (inside, or above with an
/// optional leader line).
/// An action that spans subtasks is drawn apart: its bar lighter, outlined with dashes in
/// the ink colour, so that a long hold reads as running beneath the subtasks it spans.
inline std::string gantt_action(const planned_action& shown_action, const gantt_label& label,
                                const std::string& tooltip, std::string_view fill, double left,
                                double right, double bar_top, bool spanning) {
    const double bar_width = right - left;
    std::string out = "<g class=\"action\"" +
                      attribute("data-action", std::to_string(shown_action.action)) +
                      attribute("data-hand", to_string(shown_action.performer)) + ">\n";
    out += "<title>" + escape_xml(tooltip) + "</title>\n";
    out += std::string(spanning ? "<rect class=\"bar spanning\"" : "<rect class=\"bar\"") +
           attribute("x", left) + attribute("y", bar_top) + attribute("width", bar_width) +
           attribute("height", gantt_bar_height) + attribute("rx", std::min(4.0, 0.5 * bar_width)) +
           attribute("fill", fill) +
           (spanning ? std::string(" fill-opacity=\"0.45\" stroke=\"") + std::string(ink) +
                           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"/>\n"
                     : std::string(" stroke=\"#ffffff\" stroke-width=\"1\"/>\n"));
    if (label.where == gantt_label::placement::inside) {
        out +=
            text_element("label", left + 0.5 * bar_width,
                         centred_baseline(bar_top + 0.5 * gantt_bar_height, label.font_size),
                         escape_xml(label.text), "middle", label.font_size, text_colour_on(fill));
    } else if (label.where == gantt_label::placement::above) {
        const double baseline =
            bar_top - 5 - gantt_label_row_height * static_cast<double>(label.row);
        if (label.leader) {
            const double bar_centre = left + 0.5 * bar_width;
            out += "<line class=\"leader\"" + attribute("x1", bar_centre) +
                   attribute("y1", bar_top - 1) + attribute("x2", bar_centre) +
                   attribute("y2", baseline + 3) + attribute("stroke", muted_ink) +
                   " stroke-width=\"0.75\"/>\n";
        }
        out += text_element("label", label.centre, baseline, escape_xml(label.text), "middle",
                            label.font_size, ink);
    }
    return out + "</g>\n";
}

inline std::string seconds_span(const interval& time) {
    return fixed(time.start, 2) + "\xE2\x80\x93" + fixed(time.end, 2) + " s (" +
           fixed(time.length(), 2) + " s)";
}

inline std::string subtask_name(const gantt_options& options, std::size_t subtask) {
    if (subtask < options.subtask_names.size() && !options.subtask_names[subtask].empty()) {
        return options.subtask_names[subtask];
    }
    return "subtask " + std::to_string(subtask + 1);
}

inline std::string bar_label(const planned_action& shown) {
    const std::string label = shown.what.label();
    return label.empty() ? shown.label : label;
}

inline std::string action_location(const plan& shown, std::size_t index) {
    return "plan action " + std::to_string(index) + " (" +
           std::string(to_string(shown.actions[index].performer)) + ": " +
           bar_label(shown.actions[index]) + ")";
}

inline void check_gantt_input(const plan& shown, const gantt_options& options) {
    check_size(options.width, 320, "gantt_svg: gantt_options.width");
    for (std::size_t index = 0; index < shown.actions.size(); ++index) {
        if (shown.actions[index].action != index) {
            throw input_error("gantt_svg: plan action at position " + std::to_string(index) +
                              " has index " + std::to_string(shown.actions[index].action) +
                              " (plan.actions[a].action must be a)");
        }
        check_interval(shown.actions[index].time,
                       "gantt_svg: " + action_location(shown, index) + " time");
    }
    if (shown.chains && (shown.chains->home.size() != shown.actions.size() ||
                         shown.chains->spans.size() != shown.actions.size())) {
        throw input_error("gantt_svg: plan.chains has " +
                          std::to_string(shown.chains->home.size()) + " homes and " +
                          std::to_string(shown.chains->spans.size()) + " spans for " +
                          std::to_string(shown.actions.size()) + " actions");
    }
    if (!options.demonstration_names.empty() &&
        options.demonstration_names.size() != options.demonstrations.size()) {
        throw input_error("gantt_svg: gantt_options.demonstration_names has " +
                          std::to_string(options.demonstration_names.size()) + " names for " +
                          std::to_string(options.demonstrations.size()) + " demonstrations");
    }
    for (std::size_t demo = 0; demo < options.demonstrations.size(); ++demo) {
        const std::vector<std::optional<interval>>& times = options.demonstrations[demo];
        if (times.size() != shown.actions.size()) {
            throw input_error("gantt_svg: gantt_options.demonstrations[" + std::to_string(demo) +
                              "] has " + std::to_string(times.size()) + " entries, the plan has " +
                              std::to_string(shown.actions.size()) + " actions");
        }
        for (std::size_t index = 0; index < times.size(); ++index) {
            if (times[index]) {
                check_interval(*times[index], "gantt_svg: gantt_options.demonstrations[" +
                                                  std::to_string(demo) + "], " +
                                                  action_location(shown, index));
            }
        }
    }
}

/// The time axis: where the plot lies across the picture and how times map onto it.
struct gantt_time_axis {
    double plot_left = 0, plot_right = 0, plot_width = 0;
    double first = 0, last = 1; ///< the times at the plot's left and right edges
    tick_scale scale;

    [[nodiscard]] double x_of(double time) const {
        return plot_left + (time - first) / (last - first) * plot_width;
    }
};

inline constexpr std::array<std::string_view, 2> gantt_lane_names = {"left hand", "right hand"};
inline constexpr double gantt_lane_font_size = 13;

/// The axis spans exactly the times shown (from 0 at the latest): extending it to the next nice
/// tick can waste a third of a narrow chart. Without any time it is [0, 1].
inline interval gantt_axis_span(const plan& shown, const gantt_options& options) {
    double first = 0;
    double last = 0;
    bool any_time = false;
    const auto include = [&](const interval& time) {
        first = any_time ? std::min(first, time.start) : time.start;
        last = any_time ? std::max(last, time.end) : time.end;
        any_time = true;
    };
    for (const planned_action& shown_action : shown.actions) {
        include(shown_action.time);
    }
    for (const std::vector<std::optional<interval>>& times : options.demonstrations) {
        for (const std::optional<interval>& time : times) {
            if (time) {
                include(*time);
            }
        }
    }
    return {std::min(0.0, first), any_time ? last : 1.0};
}

/// The plot starts right of the longer lane name; its ticks are those inside the axis span.
inline gantt_time_axis make_gantt_time_axis(const plan& shown, const gantt_options& options) {
    gantt_time_axis axis;
    double lane_label_width = 0;
    for (const std::string_view name : gantt_lane_names) {
        lane_label_width = std::max(lane_label_width, text_width(name, gantt_lane_font_size));
    }
    axis.plot_left = std::ceil(16 + lane_label_width + 14);
    axis.plot_right = options.width - 28;
    axis.plot_width = axis.plot_right - axis.plot_left;

    const interval span = gantt_axis_span(shown, options);
    axis.first = span.start;
    axis.last = span.end;
    axis.scale =
        make_ticks(axis.first, axis.last,
                   static_cast<std::size_t>(std::max(2.0, axis.plot_width / 75)), "gantt_svg");
    const double tick_tolerance = 1e-9 * axis.scale.step;
    std::erase_if(axis.scale.ticks, [&](double tick) {
        return tick < axis.first - tick_tolerance || tick > axis.last + tick_tolerance;
    });
    return axis;
}

/// One hand's lane: its actions in time order with their labels, and its vertical extent
/// (set by stack_gantt_lanes, once every lane's rows of labels are known).
struct gantt_lane {
    std::vector<std::size_t> actions;
    std::vector<gantt_label> labels;
    std::size_t label_rows = 0; ///< rows of labels above the bars
    double top = 0, bar_top = 0, strip_top = 0, bottom = 0;
};

inline gantt_lane place_gantt_lane_labels(const plan& shown, hand performer,
                                          const gantt_time_axis& axis) {
    gantt_lane lane;
    lane.actions = shown.sequence(performer);
    std::vector<std::string> labels;
    std::vector<std::pair<double, double>> bars;
    for (const std::size_t index : lane.actions) {
        labels.push_back(bar_label(shown.actions[index]));
        bars.emplace_back(axis.x_of(shown.actions[index].time.start),
                          axis.x_of(shown.actions[index].time.end));
    }
    lane.labels = place_lane_labels(labels, bars, axis.plot_left, axis.plot_right);
    for (const gantt_label& label : lane.labels) {
        if (label.where == gantt_label::placement::above) {
            lane.label_rows = std::max(lane.label_rows, label.row + 1);
        }
    }
    return lane;
}

/// The subtask an action is drawn in: its home among the paper's subtasks when the plan has
/// them, else the part of the search it was planned in.
inline std::size_t drawn_subtask(const plan& shown, std::size_t action) {
    return shown.chains ? shown.chains->home.at(action) : shown.actions.at(action).subtask;
}

inline bool drawn_spanning(const plan& shown, std::size_t action) {
    return shown.chains && shown.chains->spanning(action);
}

/// The subtasks the plan's actions are drawn in, ascending and each once: a subtask's
/// position here picks its colour.
inline std::vector<std::size_t> subtasks_shown(const plan& shown) {
    std::vector<std::size_t> subtasks;
    for (std::size_t action = 0; action < shown.actions.size(); ++action) {
        subtasks.push_back(drawn_subtask(shown, action));
    }
    std::sort(subtasks.begin(), subtasks.end());
    subtasks.erase(std::unique(subtasks.begin(), subtasks.end()), subtasks.end());
    return subtasks;
}

inline std::vector<gantt_legend_entry> gantt_legend_entries(
    const gantt_options& options, const std::vector<std::size_t>& subtasks) {
    std::vector<gantt_legend_entry> legend;
    for (std::size_t position = 0; position < subtasks.size(); ++position) {
        legend.push_back({subtask_name(options, subtasks[position]), colour(position)});
    }
    if (!options.demonstrations.empty()) {
        legend.push_back(
            {std::to_string(options.demonstrations.size()) +
                 (options.demonstrations.size() == 1 ? " demonstration" : " demonstrations"),
             muted_ink, true});
    }
    return legend;
}

/// The strip beneath each lane's bars that holds every demonstration's bars, one row each.
struct gantt_demonstration_strip {
    std::size_t count = 0;
    double height = 0, pitch = 0, bar_height = 0, opacity = 0;
};

inline gantt_demonstration_strip make_demonstration_strip(std::size_t count) {
    gantt_demonstration_strip strip;
    strip.count = count;
    strip.height = count == 0 ? 0 : std::clamp(4.0 * static_cast<double>(count), 8.0, 40.0);
    strip.pitch = count == 0 ? 0 : strip.height / static_cast<double>(count);
    strip.bar_height = std::max(1.0, std::min(3.0, 0.75 * strip.pitch));
    // Many demonstrations overlap: fainter bars keep the stack a density, not a solid block.
    strip.opacity = 0.45 * std::min(1.0, strip.pitch / strip.bar_height);
    return strip;
}

/// Stacks the lanes from `top` down, each with room for its rows of labels above the bars and
/// for the demonstration strip beneath them.
inline void stack_gantt_lanes(std::array<gantt_lane, 2>& lanes,
                              const gantt_demonstration_strip& strip, double top) {
    for (gantt_lane& lane : lanes) {
        lane.top = top;
        lane.bar_top = top + 10 + gantt_label_row_height * static_cast<double>(lane.label_rows);
        lane.strip_top = lane.bar_top + gantt_bar_height + 5;
        lane.bottom =
            lane.bar_top + gantt_bar_height + (strip.count == 0 ? 10 : 5 + strip.height + 8);
        top = lane.bottom + 6;
    }
}

/// What goes where in a Gantt chart, decided before anything is written.
struct gantt_layout {
    double height = 0;
    gantt_time_axis axis;
    double title_baseline = 0;
    std::vector<gantt_legend_item> legend;
    std::array<gantt_lane, 2> lanes; ///< left hand, right hand
    gantt_demonstration_strip demonstrations;
    double axis_y = 0;
    std::vector<std::size_t> subtasks; ///< as subtasks_shown

    [[nodiscard]] std::string_view colour_of(std::size_t subtask) const {
        return colour(static_cast<std::size_t>(
            std::lower_bound(subtasks.begin(), subtasks.end(), subtask) - subtasks.begin()));
    }
};

/// Labels are placed first: how many rows above the bars each lane needs decides the heights.
/// From the top down: the title, the legend, the lanes, the axis.
inline gantt_layout layout_gantt(const plan& shown, const gantt_options& options) {
    gantt_layout layout;
    layout.axis = make_gantt_time_axis(shown, options);
    for (std::size_t lane = 0; lane < 2; ++lane) {
        layout.lanes[lane] = place_gantt_lane_labels(shown, both_hands[lane], layout.axis);
    }
    layout.subtasks = subtasks_shown(shown);

    constexpr double top_margin = 14;
    layout.title_baseline = top_margin + 18;
    double cursor = top_margin + (options.title.empty() ? 0 : 30);
    layout.legend = place_gantt_legend(gantt_legend_entries(options, layout.subtasks),
                                       layout.axis.plot_left, layout.axis.plot_right, cursor);
    layout.demonstrations = make_demonstration_strip(options.demonstrations.size());
    stack_gantt_lanes(layout.lanes, layout.demonstrations, cursor + 14);
    layout.axis_y = layout.lanes[1].bottom + 4;
    layout.height = layout.axis_y + (shown.actions.empty() ? 16 : 52);
    return layout;
}

/// The lanes' backgrounds and names, beneath everything else of the lanes.
inline std::string gantt_lanes(const gantt_layout& layout) {
    std::string out;
    for (std::size_t lane = 0; lane < 2; ++lane) {
        const gantt_lane& shown_lane = layout.lanes[lane];
        out += "<g class=\"lane\"" + attribute("data-hand", to_string(both_hands[lane])) + ">\n";
        out += "<rect class=\"lane-background\"" + attribute("x", layout.axis.plot_left) +
               attribute("y", shown_lane.top) + attribute("width", layout.axis.plot_width) +
               attribute("height", shown_lane.bottom - shown_lane.top) + " fill=\"#f6f6f6\"/>\n";
        out += text_element(
            "lane-label", layout.axis.plot_left - 12,
            centred_baseline(shown_lane.bar_top + 0.5 * gantt_bar_height, gantt_lane_font_size),
            escape_xml(gantt_lane_names[lane]), "end", gantt_lane_font_size, ink,
            " font-weight=\"bold\"");
        if (layout.demonstrations.count > 0) {
            out += text_element(
                "lane-sublabel", layout.axis.plot_left - 12,
                centred_baseline(shown_lane.strip_top + 0.5 * layout.demonstrations.height, 10),
                "demonstrations", "end", 10, muted_ink);
        }
        out += "</g>\n";
    }
    return out;
}

inline std::string gantt_grid(const gantt_layout& layout) {
    std::string out = "<g class=\"grid\">\n";
    for (const double tick : layout.axis.scale.ticks) {
        const double x = layout.axis.x_of(tick);
        out += thin_line(x, layout.lanes[0].top, x, layout.axis_y, grid_colour);
    }
    return out + "</g>\n";
}

/// Every demonstration's actions as thin bars in the strip of their hand's lane, one row per
/// demonstration, coloured like the plan's action they stand for.
inline std::string gantt_demonstrations(const plan& shown, const gantt_options& options,
                                        const gantt_layout& layout) {
    const gantt_demonstration_strip& strip = layout.demonstrations;
    std::string out = "<g class=\"demonstrations\">\n";
    for (std::size_t demo = 0; demo < strip.count; ++demo) {
        const std::string name = options.demonstration_names.empty()
                                     ? "demonstration " + std::to_string(demo + 1)
                                     : options.demonstration_names[demo];
        for (std::size_t index = 0; index < shown.actions.size(); ++index) {
            const std::optional<interval>& time = options.demonstrations[demo][index];
            if (!time) {
                continue;
            }
            const planned_action& shown_action = shown.actions[index];
            const gantt_lane& lane = layout.lanes[shown_action.performer == hand::left ? 0 : 1];
            const double y = lane.strip_top + strip.pitch * static_cast<double>(demo) +
                             0.5 * (strip.pitch - strip.bar_height);
            out += "<rect class=\"demonstration-bar\"" +
                   attribute("x", layout.axis.x_of(time->start)) + attribute("y", y) +
                   attribute("width", layout.axis.x_of(time->end) - layout.axis.x_of(time->start)) +
                   attribute("height", strip.bar_height) +
                   attribute("fill", layout.colour_of(drawn_subtask(shown, index))) +
                   attribute("fill-opacity", strip.opacity) + "><title>" +
                   escape_xml(name + ": " + bar_label(shown_action) + ", " + seconds_span(*time)) +
                   "</title></rect>\n";
        }
    }
    return out + "</g>\n";
}

/// An action's tooltip: its whole label, its times and its subtask, or every subtask it
/// spans.
inline std::string action_tooltip(const plan& shown, std::size_t action,
                                  const gantt_options& options) {
    const planned_action& shown_action = shown.actions[action];
    std::string subtasks = subtask_name(options, drawn_subtask(shown, action));
    if (drawn_spanning(shown, action)) {
        subtasks = "spans";
        const char* separator = " ";
        for (const std::size_t spanned : shown.chains->spans[action]) {
            subtasks += separator + subtask_name(options, spanned);
            separator = ", ";
        }
    }
    return (shown_action.label.empty()
                ? std::string(to_string(shown_action.performer)) + ": " + shown_action.what.label()
                : shown_action.label) +
           "\n" + seconds_span(shown_action.time) + "\n" + subtasks;
}

/// The plan's actions, lane by lane in time order.
inline std::string gantt_actions(const plan& shown, const gantt_options& options,
                                 const gantt_layout& layout) {
    std::string out;
    for (const gantt_lane& lane : layout.lanes) {
        for (std::size_t position = 0; position < lane.actions.size(); ++position) {
            const std::size_t action = lane.actions[position];
            const planned_action& shown_action = shown.actions[action];
            out += gantt_action(
                shown_action, lane.labels[position], action_tooltip(shown, action, options),
                layout.colour_of(drawn_subtask(shown, action)),
                layout.axis.x_of(shown_action.time.start), layout.axis.x_of(shown_action.time.end),
                lane.bar_top, drawn_spanning(shown, action));
        }
    }
    return out;
}

inline std::string gantt_axis(const gantt_layout& layout, std::string_view time_label) {
    const gantt_time_axis& axis = layout.axis;
    std::string out = "<g class=\"axis\">\n";
    out += thin_line(axis.plot_left, layout.axis_y, axis.plot_right, layout.axis_y, muted_ink);
    for (const double tick : axis.scale.ticks) {
        out += x_axis_tick("tick", axis.x_of(tick), layout.axis_y, tick, axis.scale.decimals);
    }
    out += text_element("axis-label", axis.plot_left + 0.5 * axis.plot_width, layout.axis_y + 40,
                        escape_xml(time_label), "middle", 12, ink);
    return out + "</g>\n";
}

} // namespace detail::svg

/// A Gantt chart of the plan: one lane per hand (left above right), each action a rounded bar
/// coloured by subtask (the paper's subtasks when the plan has them, see drawn_subtask) and
/// labelled "verb object" (inside when it fits, else above, else abbreviated; the tooltip
/// always holds the whole label, the times and the subtasks), an action that spans subtasks
/// lighter with a dashed outline (class "bar spanning"), a time axis in seconds, a legend of
/// the subtasks and, when given, every demonstration's actions as thin
/// translucent bars beneath the plan's bars in the same lane. An empty plan gives empty lanes
/// with a note. Raises input_error naming the action or demonstration for times that are not
/// finite or not intervals, and for demonstrations that do not have one entry per action.
/// Elements carry classes for tools and tests: lane, lane-label, action (a group holding the
/// bar, its label and its title), bar, label, demonstration-bar, legend-item, tick, note.
[[nodiscard]] inline std::string gantt_svg(const plan& shown, const gantt_options& options = {}) {
    namespace svg = detail::svg;
    svg::check_gantt_input(shown, options);
    const svg::gantt_layout layout = svg::layout_gantt(shown, options);

    std::string body;
    if (!options.title.empty()) {
        body += svg::chart_title(options.title, layout.axis.plot_left, layout.title_baseline);
    }
    body += svg::gantt_legend(layout.legend);
    body += svg::gantt_lanes(layout);
    if (!shown.actions.empty()) {
        body += svg::gantt_grid(layout);
    }
    if (!options.demonstrations.empty()) {
        body += svg::gantt_demonstrations(shown, options, layout);
    }
    body += svg::gantt_actions(shown, options, layout);
    if (shown.actions.empty()) {
        const svg::gantt_lane& first_lane = layout.lanes[0];
        body += svg::empty_chart_note("the plan has no actions",
                                      layout.axis.plot_left + 0.5 * layout.axis.plot_width,
                                      0.5 * (first_lane.top + first_lane.bottom));
    } else {
        body += svg::gantt_axis(layout, options.time_label);
    }

    const std::string document_title = options.title.empty() ? std::string("plan") : options.title;
    return svg::open_document(options.width, std::ceil(layout.height), escape_xml(document_title)) +
           body + "</svg>\n";
}

namespace detail::svg {

inline void check_line_chart_input(const line_chart& chart) {
    check_size(chart.width, 240, "line_chart_svg: line_chart.width");
    check_size(chart.height, 160, "line_chart_svg: line_chart.height");
    for (std::size_t index = 0; index < chart.series.size(); ++index) {
        const line_series& series = chart.series[index];
        const std::string where =
            "line_chart_svg: series " + std::to_string(index) + " (\"" + series.name + "\")";
        if (series.y.size() != series.x.size()) {
            throw input_error(where + " has " + std::to_string(series.x.size()) + " x values and " +
                              std::to_string(series.y.size()) + " y values");
        }
        const bool banded = !series.low.empty() || !series.high.empty();
        if (banded &&
            (series.low.size() != series.x.size() || series.high.size() != series.x.size())) {
            throw input_error(where + " has " + std::to_string(series.x.size()) + " points but " +
                              std::to_string(series.low.size()) + " low and " +
                              std::to_string(series.high.size()) +
                              " high values (both empty, or one per point)");
        }
        const auto check_finite = [&](const std::vector<double>& values, std::string_view field) {
            for (std::size_t point = 0; point < values.size(); ++point) {
                if (!std::isfinite(values[point])) {
                    throw input_error(where + ": " + std::string(field) + "[" +
                                      std::to_string(point) +
                                      "] = " + format_number(values[point]) + " is not finite");
                }
            }
        };
        check_finite(series.x, "x");
        check_finite(series.y, "y");
        check_finite(series.low, "low");
        check_finite(series.high, "high");
        for (std::size_t point = 0; point < series.low.size(); ++point) {
            if (series.low[point] > series.high[point]) {
                throw input_error(where + ": low[" + std::to_string(point) +
                                  "] = " + format_number(series.low[point]) + " is above high[" +
                                  std::to_string(point) +
                                  "] = " + format_number(series.high[point]));
            }
        }
    }
}

inline std::string series_name(const line_series& series, std::size_t index) {
    return series.name.empty() ? "series " + std::to_string(index + 1) : series.name;
}

/// A filled marker of one of five shapes, so that series differ by more than colour; `inside`
/// is the element's content (a tooltip) or empty.
inline std::string marker(std::size_t shape, double x, double y, double radius,
                          std::string_view fill, std::string_view inside = {}) {
    const std::string style =
        " class=\"marker\"" + attribute("fill", fill) + " stroke=\"#ffffff\" stroke-width=\"1\"";
    std::string tag = "path";
    std::string geometry;
    const auto path = [](std::initializer_list<std::pair<double, double>> corners) {
        std::string d;
        for (const std::pair<double, double>& corner : corners) {
            d += (d.empty() ? "M" : "L") + number(corner.first) + " " + number(corner.second);
        }
        return " d=\"" + d + "Z\"";
    };
    switch (shape % 5) {
    case 0:
        tag = "circle";
        geometry = attribute("cx", x) + attribute("cy", y) + attribute("r", radius);
        break;
    case 1:
        tag = "rect";
        geometry = attribute("x", x - 0.9 * radius) + attribute("y", y - 0.9 * radius) +
                   attribute("width", 1.8 * radius) + attribute("height", 1.8 * radius);
        break;
    case 2:
        geometry = path({{x, y - 1.2 * radius},
                         {x + 1.1 * radius, y + 0.8 * radius},
                         {x - 1.1 * radius, y + 0.8 * radius}});
        break;
    case 3:
        geometry = path({{x, y - 1.25 * radius},
                         {x + 1.25 * radius, y},
                         {x, y + 1.25 * radius},
                         {x - 1.25 * radius, y}});
        break;
    default:
        geometry = path({{x, y + 1.2 * radius},
                         {x + 1.1 * radius, y - 0.8 * radius},
                         {x - 1.1 * radius, y - 0.8 * radius}});
        break;
    }
    if (inside.empty()) {
        return "<" + tag + geometry + style + "/>\n";
    }
    return "<" + tag + geometry + style + ">" + std::string(inside) + "</" + tag + ">\n";
}

/// The smallest box holding every point and band; all zero when the chart has no point.
struct data_extent {
    double x_low = 0, x_high = 0, y_low = 0, y_high = 0;
    bool any_point = false;
};

inline data_extent line_chart_extent(const line_chart& chart) {
    data_extent extent;
    for (const line_series& series : chart.series) {
        for (std::size_t point = 0; point < series.x.size(); ++point) {
            double bottom = series.y[point];
            double top = series.y[point];
            if (!series.low.empty()) {
                bottom = std::min(bottom, series.low[point]);
                top = std::max(top, series.high[point]);
            }
            const bool first = !extent.any_point;
            extent.x_low = first ? series.x[point] : std::min(extent.x_low, series.x[point]);
            extent.x_high = first ? series.x[point] : std::max(extent.x_high, series.x[point]);
            extent.y_low = first ? bottom : std::min(extent.y_low, bottom);
            extent.y_high = first ? top : std::max(extent.y_high, top);
            extent.any_point = true;
        }
    }
    return extent;
}

inline constexpr double line_chart_font_size = 12;
inline constexpr double line_chart_tick_font_size = 11;

struct line_legend_entry {
    std::string text, full; ///< what is shown (perhaps abbreviated), and the whole text
    std::size_t series = 0;
    bool band = false;
};

/// One entry per series and one more per band with a label. Very long names are abbreviated
/// (whole in the entry's tooltip) so that the plot keeps most of the width.
inline std::vector<line_legend_entry> line_legend_entries(const line_chart& chart) {
    std::vector<line_legend_entry> legend;
    for (std::size_t index = 0; index < chart.series.size(); ++index) {
        const line_series& series = chart.series[index];
        const std::string name = series_name(series, index);
        legend.push_back({name, name, index, false});
        if (!series.low.empty() && !series.band_label.empty()) {
            legend.push_back({series.band_label, series.band_label, index, true});
        }
    }
    const double text_limit = 0.34 * chart.width;
    for (line_legend_entry& entry : legend) {
        if (text_width(entry.text, line_chart_font_size) > text_limit) {
            entry.text = abbreviate(entry.text, line_chart_font_size, text_limit);
        }
    }
    return legend;
}

inline double widest_legend_text(const std::vector<line_legend_entry>& legend) {
    double widest = 0;
    for (const line_legend_entry& entry : legend) {
        widest = std::max(widest, text_width(entry.text, line_chart_font_size));
    }
    return widest;
}

/// What goes where in a line chart, decided before anything is written.
struct line_chart_layout {
    double height = 0;
    double plot_left = 0, plot_right = 0, plot_top = 0, plot_bottom = 0;
    double plot_width = 0, plot_height = 0;
    bool any_point = false;
    tick_scale x_scale, y_scale;
    /// The values at the plot's edges: the outer ticks, or the data where it reaches beyond.
    double x_first = 0, x_last = 1, y_first = 0, y_last = 1;
    std::vector<line_legend_entry> legend;

    [[nodiscard]] double x_of(double x) const {
        return plot_left + (x - x_first) / (x_last - x_first) * plot_width;
    }
    [[nodiscard]] double y_of(double y) const {
        return plot_bottom - (y - y_first) / (y_last - y_first) * plot_height;
    }
};

/// The legend's width decides the right margin, the y tick labels' width the left one; so the
/// y ticks are chosen before the x ticks.
inline line_chart_layout layout_line_chart(const line_chart& chart) {
    const data_extent extent = line_chart_extent(chart);
    line_chart_layout layout;
    layout.any_point = extent.any_point;
    layout.legend = line_legend_entries(chart);
    const double legend_text_width = widest_legend_text(layout.legend);

    layout.plot_top = chart.title.empty() ? 20 : 52;
    // A legend taller than the plot makes the picture taller rather than being cut off.
    layout.height = std::max(chart.height, layout.plot_top + 4 +
                                               20 * static_cast<double>(layout.legend.size()) + 8);
    layout.plot_bottom = layout.height - (chart.x_label.empty() ? 36 : 56);
    layout.plot_right = chart.width - 20 - (layout.legend.empty() ? 0 : legend_text_width + 44);
    layout.plot_height = layout.plot_bottom - layout.plot_top;

    layout.y_scale = make_ticks(
        extent.any_point ? extent.y_low : 0, extent.any_point ? extent.y_high : 1,
        static_cast<std::size_t>(std::max(2.0, layout.plot_height / 55)), "line_chart_svg");
    double y_label_width = 0;
    for (const double tick : layout.y_scale.ticks) {
        y_label_width = std::max(y_label_width, text_width(tick_text(tick, layout.y_scale.decimals),
                                                           line_chart_tick_font_size));
    }
    layout.plot_left = std::ceil(14 + (chart.y_label.empty() ? 0 : 22) + y_label_width + 8);
    layout.plot_width = layout.plot_right - layout.plot_left;
    layout.x_scale = make_ticks(
        extent.any_point ? extent.x_low : 0, extent.any_point ? extent.x_high : 1,
        static_cast<std::size_t>(std::max(2.0, layout.plot_width / 90)), "line_chart_svg");

    layout.x_first = std::min(layout.x_scale.ticks.front(), extent.x_low);
    layout.x_last = std::max(layout.x_scale.ticks.back(), extent.x_high);
    layout.y_first = std::min(layout.y_scale.ticks.front(), extent.y_low);
    layout.y_last = std::max(layout.y_scale.ticks.back(), extent.y_high);
    return layout;
}

inline std::string line_chart_grid(const line_chart_layout& layout) {
    std::string out = "<g class=\"grid\">\n";
    for (const double tick : layout.y_scale.ticks) {
        out += thin_line(layout.plot_left, layout.y_of(tick), layout.plot_right, layout.y_of(tick),
                         grid_colour);
    }
    for (const double tick : layout.x_scale.ticks) {
        out += thin_line(layout.x_of(tick), layout.plot_top, layout.x_of(tick), layout.plot_bottom,
                         grid_colour);
    }
    return out + "</g>\n";
}

inline std::string line_chart_ticks(const line_chart_layout& layout) {
    std::string out = "<g class=\"axis\">\n";
    for (const double tick : layout.x_scale.ticks) {
        out += x_axis_tick("x-tick", layout.x_of(tick), layout.plot_bottom, tick,
                           layout.x_scale.decimals);
    }
    for (const double tick : layout.y_scale.ticks) {
        const double y = layout.y_of(tick);
        out += "<g class=\"y-tick\"" +
               attribute("data-value", fixed(tick, layout.y_scale.decimals)) + ">\n";
        out += thin_line(layout.plot_left - 5, y, layout.plot_left, y, muted_ink);
        out += text_element(
            "tick-label", layout.plot_left - 8, centred_baseline(y, line_chart_tick_font_size),
            tick_text(tick, layout.y_scale.decimals), "end", line_chart_tick_font_size, muted_ink);
        out += "</g>\n";
    }
    return out + "</g>\n";
}

/// The frame's left and bottom sides, and the axis labels beside them.
inline std::string line_chart_frame(const line_chart& chart, const line_chart_layout& layout) {
    std::string out = "<path class=\"frame\" d=\"M" + number(layout.plot_left) + " " +
                      number(layout.plot_top) + "V" + number(layout.plot_bottom) + "H" +
                      number(layout.plot_right) + "\" fill=\"none\"" +
                      attribute("stroke", muted_ink) + " stroke-width=\"1\"/>\n";
    if (!chart.x_label.empty()) {
        out += text_element("axis-label", layout.plot_left + 0.5 * layout.plot_width,
                            layout.plot_bottom + 40, escape_xml(chart.x_label), "middle",
                            line_chart_font_size, ink);
    }
    if (!chart.y_label.empty()) {
        const double x = 14 + 0.5 * line_chart_font_size;
        const double y = layout.plot_top + 0.5 * layout.plot_height;
        out += text_element("axis-label", x, y, escape_xml(chart.y_label), "middle",
                            line_chart_font_size, ink,
                            " transform=\"rotate(-90 " + number(x) + " " + number(y) + ")\"");
    }
    return out;
}

/// The band's outline: along the highs forwards, then back along the lows.
inline std::string band_outline(const line_series& series, const line_chart_layout& layout) {
    std::string outline;
    for (std::size_t point = 0; point < series.x.size(); ++point) {
        outline += (point == 0 ? "M" : "L") + number(layout.x_of(series.x[point])) + " " +
                   number(layout.y_of(series.high[point]));
    }
    for (std::size_t point = series.x.size(); point-- > 0;) {
        outline += "L" + number(layout.x_of(series.x[point])) + " " +
                   number(layout.y_of(series.low[point]));
    }
    return outline + "Z";
}

inline std::string series_line(const line_series& series, const line_chart_layout& layout) {
    std::string line;
    for (std::size_t point = 0; point < series.x.size(); ++point) {
        line += (point == 0 ? "M" : "L") + number(layout.x_of(series.x[point])) + " " +
                number(layout.y_of(series.y[point]));
    }
    return line;
}

/// Markers shrink where points crowd; each has a tooltip with its values.
inline std::string series_markers(const line_series& series, std::size_t index,
                                  const line_chart_layout& layout) {
    const double spacing = layout.plot_width / static_cast<double>(series.x.size());
    const double radius = std::clamp(spacing / 3, 1.5, 3.5);
    std::string out;
    for (std::size_t point = 0; point < series.x.size(); ++point) {
        std::string tooltip = series_name(series, index) + ": x = " + number(series.x[point], 4) +
                              ", y = " + number(series.y[point], 4);
        if (!series.low.empty()) {
            tooltip +=
                " (" + number(series.low[point], 4) + " to " + number(series.high[point], 4) + ")";
        }
        out += marker(index, layout.x_of(series.x[point]), layout.y_of(series.y[point]), radius,
                      colour(index), "<title>" + escape_xml(tooltip) + "</title>");
    }
    return out;
}

/// A series with at least one point: its band (if any) beneath its line and markers.
inline std::string series_group(const line_series& series, std::size_t index,
                                const line_chart_layout& layout) {
    const std::string_view fill = colour(index);
    std::string out =
        "<g class=\"series\"" + attribute("data-series", std::to_string(index)) + ">\n";
    if (!series.low.empty()) {
        out += "<path class=\"band\"" + attribute("d", band_outline(series, layout)) +
               attribute("fill", fill) + " fill-opacity=\"0.18\" stroke=\"none\"/>\n";
    }
    out += "<path class=\"line\"" + attribute("d", series_line(series, layout)) + " fill=\"none\"" +
           attribute("stroke", fill) +
           " stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
    out += series_markers(series, index, layout);
    return out + "</g>\n";
}

/// The legend at the right of the plot, one entry per row from the plot's top.
inline std::string line_chart_legend(const line_chart_layout& layout) {
    std::string out = "<g class=\"legend\">\n";
    double y = layout.plot_top + 4;
    const double x = layout.plot_right + 20;
    for (const line_legend_entry& entry : layout.legend) {
        const std::string_view fill = colour(entry.series);
        out += "<g class=\"legend-item\">\n<title>" + escape_xml(entry.full) + "</title>\n";
        if (entry.band) {
            out += "<rect" + attribute("x", x) + attribute("y", y + 2) + attribute("width", 24) +
                   attribute("height", 10) + attribute("fill", fill) + " fill-opacity=\"0.18\"/>\n";
        } else {
            out += "<line" + attribute("x1", x) + attribute("y1", y + 7) + attribute("x2", x + 24) +
                   attribute("y2", y + 7) + attribute("stroke", fill) + " stroke-width=\"2\"/>\n";
            out += marker(entry.series, x + 12, y + 7, 3.5, fill);
        }
        out += text_element("legend-label", x + 32, centred_baseline(y + 7, line_chart_font_size),
                            escape_xml(entry.text), "start", line_chart_font_size, ink);
        out += "</g>\n";
        y += 20;
    }
    return out + "</g>\n";
}

} // namespace detail::svg

/// A line chart: axes with 1–2–5 ticks and light grid lines, per series a shaded band from
/// low to high (when given), a line with markers of its own colour and shape, and a legend at
/// the right (one entry per series, one more per band with a band_label). Without any point it
/// is a frame with a note. Raises input_error naming the series, field and index for values
/// that are not finite, mismatched sizes, or low above high.
/// Classes: series (a group per series), band, line, marker, legend-item, x-tick, y-tick, note.
[[nodiscard]] inline std::string line_chart_svg(const line_chart& chart) {
    namespace svg = detail::svg;
    svg::check_line_chart_input(chart);
    const svg::line_chart_layout layout = svg::layout_line_chart(chart);

    std::string body;
    if (!chart.title.empty()) {
        body += svg::chart_title(chart.title, layout.plot_left, 30);
    }
    if (layout.any_point) {
        body += svg::line_chart_grid(layout);
        body += svg::line_chart_ticks(layout);
    }
    body += svg::line_chart_frame(chart, layout);
    for (std::size_t index = 0; index < chart.series.size(); ++index) {
        if (!chart.series[index].x.empty()) {
            body += svg::series_group(chart.series[index], index, layout);
        }
    }
    if (!layout.legend.empty()) {
        body += svg::line_chart_legend(layout);
    }
    if (!layout.any_point) {
        body += svg::empty_chart_note("no data", layout.plot_left + 0.5 * layout.plot_width,
                                      layout.plot_top + 0.5 * layout.plot_height);
    }

    const std::string document_title = chart.title.empty() ? std::string("chart") : chart.title;
    return svg::open_document(chart.width, layout.height, escape_xml(document_title)) + body +
           "</svg>\n";
}

} // namespace tempo
