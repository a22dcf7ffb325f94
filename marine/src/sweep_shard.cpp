#include "marine/sweep_shard.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>

#include "fuzzy/error.hpp"

namespace marine {

ShardRange sweep_shard(std::size_t scenarios, std::size_t k, std::size_t n) {
    if (n == 0 || k == 0 || k > n) {
        throw fuzzy::Error("", "", "shard " + std::to_string(k) + "/" + std::to_string(n) +
                                       ": expected K/N with 1 <= K <= N");
    }
    // (k s) / n without overflow for any s up to 2^64 / n.
    const auto bound = [&](std::size_t j) { return scenarios / n * j + scenarios % n * j / n; };
    return {bound(k - 1), bound(k) - bound(k - 1)};
}

namespace {

bool parse_size(std::string_view text, std::size_t& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

ShardRange parse_shard(std::string_view text, std::size_t scenarios) {
    const std::size_t slash = text.find('/');
    std::size_t k = 0, n = 0;
    if (slash == std::string_view::npos || !parse_size(text.substr(0, slash), k) ||
        !parse_size(text.substr(slash + 1), n)) {
        throw fuzzy::Error("", "", "--shard '" + std::string(text) + "': expected K/N, e.g. 3/8");
    }
    return sweep_shard(scenarios, k, n);
}

namespace {

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (std::size_t comma = line.find(','); comma != std::string_view::npos; comma = line.find(',', start)) {
        fields.push_back(line.substr(start, comma - start));
        start = comma + 1;
    }
    fields.push_back(line.substr(start));
    return fields;
}

class RowReader {
public:
    RowReader(std::string_view source, std::size_t line) : source_(source), line_(line) {}

    [[nodiscard]] std::size_t size(std::string_view field) const {
        std::size_t v = 0;
        if (!parse_size(field, v)) fail(field, "a count");
        return v;
    }
    [[nodiscard]] double number(std::string_view field) const {
        // strtod reads "inf" and "nan" as the writer prints them; from_chars would too, but
        // not a leading '+', which the writer never writes either.
        const std::string text(field);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) fail(field, "a number");
        return v;
    }
    [[nodiscard]] bool boolean(std::string_view field) const {
        if (field != "0" && field != "1") fail(field, "0 or 1");
        return field == "1";
    }
    [[noreturn]] void fail(std::string_view field, std::string_view expected) const {
        throw fuzzy::Error(std::string(source_), "line " + std::to_string(line_),
                           "expected " + std::string(expected) + ", found '" + std::string(field) + "'");
    }

private:
    std::string_view source_;
    std::size_t line_;
};

}  // namespace

namespace {

// The header lines the writer produces, without and with the oracle's columns.
std::string header_line(bool oracle) {
    SweepRow row;
    if (oracle) row.oracle = OracleResult{};
    const std::string csv = sweep_rows_csv({row});
    return csv.substr(0, csv.find('\n') + 1);
}

}  // namespace

std::vector<SweepRow> read_sweep_rows_csv(std::string_view text, std::string_view source) {
    const std::string header = header_line(false);
    const std::string oracle_header = header_line(true);
    bool oracle = false;
    std::vector<SweepRow> rows;
    std::size_t line_number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_number;
        if (line_number == 1) {
            oracle = std::string(line) + "\n" == oracle_header;
            if (!oracle && std::string(line) + "\n" != header) {
                throw fuzzy::Error(std::string(source), "line 1",
                                   "expected the header of mvff sweep's rows: " + header.substr(0, header.size() - 1));
            }
            continue;
        }
        const std::vector<std::string_view> f = split(line);
        const RowReader r(source, line_number);
        const std::size_t fields = oracle ? 24 : 17;
        if (f.size() != fields) r.fail(line, std::to_string(fields) + " comma-separated fields");
        SweepRow row;
        row.index = r.size(f[0]);
        row.obstacles = r.size(f[1]);
        row.min_distance_nm = r.number(f[2]);
        row.collision = r.boolean(f[3]);
        row.clear_of_safety_radius = r.boolean(f[4]);
        row.reached_goal = r.boolean(f[5]);
        row.time_min = r.number(f[6]);
        row.path_length_nm = r.number(f[7]);
        row.max_cross_track_nm = r.number(f[8]);
        row.avoidance_time_min = r.number(f[9]);
        row.heading_span_deg = r.number(f[10]);
        row.finite = r.boolean(f[11]);
        row.max_port_alteration_deg = r.number(f[12]);
        row.max_starboard_alteration_deg = r.number(f[13]);
        row.forbidden_port_alteration_deg = r.number(f[14]);
        row.last_resort_port_alteration_deg = r.number(f[15]);
        row.ruled_out_port_alteration_deg = r.number(f[16]);
        if (oracle) {
            // What the CSV holds of OracleResult (not `detected` and `candidates`), in its order.
            OracleResult o;
            o.best_cpa_nm = r.number(f[17]);
            o.avoidable = r.boolean(f[18]);
            o.safety_achievable = r.boolean(f[19]);
            o.no_manoeuvre_cpa_nm = r.number(f[20]);
            o.detection_min = r.number(f[21]);
            o.heading_change_deg = r.number(f[22]);
            o.hold_min = r.number(f[23]);
            row.oracle = o;
        }
        rows.push_back(row);
    }
    if (line_number == 0) throw fuzzy::Error(std::string(source), "line 1", "expected the header of mvff sweep's rows, found an empty file");
    return rows;
}

std::vector<SweepRow> merge_sweep_rows(std::vector<SweepRow> rows, std::size_t scenarios) {
    std::stable_sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
    for (const SweepRow& r : rows) {
        if (r.oracle.has_value() != rows.front().oracle.has_value()) {
            throw fuzzy::Error("", "", "encounters " + std::to_string(rows.front().index) + " and " +
                                           std::to_string(r.index) + " differ: only one has the oracle's columns "
                                           "(shards run with and without --oracle)");
        }
    }
    for (std::size_t i = 0; i < std::max(rows.size(), scenarios); ++i) {
        if (i >= scenarios) {
            throw fuzzy::Error("", "", "encounter " + std::to_string(rows[i].index) + " is beyond the sweep's " +
                                           std::to_string(scenarios) + " encounters");
        }
        if (i >= rows.size() || rows[i].index > i) {
            throw fuzzy::Error("", "", "encounter " + std::to_string(i) + " is missing (no shard has it)");
        }
        if (rows[i].index < i) {
            throw fuzzy::Error("", "", "encounter " + std::to_string(rows[i].index) + " appears twice");
        }
    }
    return rows;
}

}  // namespace marine
