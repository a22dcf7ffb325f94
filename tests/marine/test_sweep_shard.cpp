// Shards of a sweep (mvff sweep --shard, sweep-merge, sweep_dask): the ranges cover every
// index once, a shard's rows are the whole sweep's, the CSV reads back to the same doubles,
// and the merge refuses incomplete sets. The encounter JSON reads back to the same run.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "marine/encounter_json.hpp"
#include "marine/sweep.hpp"
#include "marine/sweep_shard.hpp"

using namespace marine;

namespace {

SweepOptions tiny_sweep() {
    SweepOptions o;
    o.scenarios = 9;
    o.seed = 123;
    o.threads = 2;
    o.encounter.duration_min = 15.0;
    o.encounter.track_keeping_rules = MARINE_TEST_RULES_DIR "/track_keeping.json";
    o.encounter.collision_avoidance_rules = MARINE_TEST_RULES_DIR "/collision_avoidance.json";
    return o;
}

// Bitwise equality, NaN equal to NaN (the CSV may carry one).
bool same(double a, double b) { return a == b ? std::signbit(a) == std::signbit(b) : std::isnan(a) && std::isnan(b); }

bool same(const SweepRow& a, const SweepRow& b) {
    return a.index == b.index && a.obstacles == b.obstacles && same(a.min_distance_nm, b.min_distance_nm) &&
           a.collision == b.collision && a.clear_of_safety_radius == b.clear_of_safety_radius &&
           a.reached_goal == b.reached_goal && same(a.time_min, b.time_min) &&
           same(a.path_length_nm, b.path_length_nm) && same(a.max_cross_track_nm, b.max_cross_track_nm) &&
           same(a.avoidance_time_min, b.avoidance_time_min) && same(a.heading_span_deg, b.heading_span_deg) &&
           a.finite == b.finite && same(a.max_port_alteration_deg, b.max_port_alteration_deg) &&
           same(a.max_starboard_alteration_deg, b.max_starboard_alteration_deg) &&
           same(a.forbidden_port_alteration_deg, b.forbidden_port_alteration_deg) &&
           same(a.last_resort_port_alteration_deg, b.last_resort_port_alteration_deg) &&
           same(a.ruled_out_port_alteration_deg, b.ruled_out_port_alteration_deg);
}

}  // namespace

TEST_CASE("shard ranges split any count into contiguous near-equal parts", "[marine][sweep][shard]") {
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{10}, std::size_t{997},
                                std::numeric_limits<std::size_t>::max() / 2}) {
        for (const std::size_t shards : {1, 2, 3, 8, 100}) {
            std::size_t next = 0, smallest = n, largest = 0;
            for (std::size_t k = 1; k <= shards; ++k) {
                const ShardRange r = sweep_shard(n, k, shards);
                CHECK(r.first == next);
                next = r.first + r.count;
                smallest = std::min(smallest, r.count);
                largest = std::max(largest, r.count);
            }
            CHECK(next == n);
            CHECK(largest - smallest <= 1);
        }
    }
    CHECK(sweep_shard(10, 2, 4).first == 2);  // floor(10/4) = 2
    CHECK(sweep_shard(10, 2, 4).count == 3);  // floor(20/4) - 2 = 3
    CHECK_THROWS_WITH(sweep_shard(10, 0, 4), Catch::Contains("expected K/N with 1 <= K <= N"));
    CHECK_THROWS_WITH(sweep_shard(10, 5, 4), Catch::Contains("shard 5/4"));
    CHECK(parse_shard("3/8", 80).first == 20);
    for (const char* bad : {"3", "3/", "/8", "a/8", "3/8/1", "-1/8", " 3/8", "3/0"}) {
        CHECK_THROWS_AS(parse_shard(bad, 80), fuzzy::Error);
    }
}

TEST_CASE("a shard's rows are the whole sweep's rows of its indices", "[marine][sweep][shard]") {
    SweepOptions whole = tiny_sweep();
    const RuleEngines engines{fuzzy::load_engine(whole.encounter.track_keeping_rules),
                              fuzzy::load_engine(whole.encounter.collision_avoidance_rules)};
    const SweepResult all = run_sweep(whole, engines);
    std::vector<SweepRow> pieces;
    for (std::size_t k = 1; k <= 4; ++k) {
        SweepOptions part = whole;
        const ShardRange r = sweep_shard(whole.scenarios, k, 4);
        part.first = r.first;
        part.scenarios = r.count;
        const SweepResult shard = run_sweep(part, engines);
        REQUIRE(shard.rows.size() == r.count);
        for (std::size_t i = 0; i < r.count; ++i) CHECK(same(shard.rows[i], all.rows[r.first + i]));
        // Through the CSV, as sweep-merge reads it.
        const std::vector<SweepRow> read = read_sweep_rows_csv(sweep_rows_csv(shard.rows), "shard.csv");
        pieces.insert(pieces.begin(), read.begin(), read.end());  // shards in reverse order
    }
    const std::vector<SweepRow> merged = merge_sweep_rows(pieces, whole.scenarios);
    CHECK(sweep_rows_csv(merged) == sweep_rows_csv(all.rows));
}

TEST_CASE("the sweep CSV reads back to the same doubles", "[marine][sweep][shard]") {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<SweepRow> rows;
    const double specials[] = {0.0, -0.0, std::numeric_limits<double>::infinity(), 1e-310, 5e-324,
                               std::numeric_limits<double>::max(), 0.1, 1.0 / 3.0};
    for (std::size_t i = 0; i < 2000; ++i) {
        SweepRow r;
        r.index = i;
        r.obstacles = rng() % 4;
        const auto value = [&] {
            return rng() % 5 == 0 ? specials[rng() % std::size(specials)] : std::ldexp(uni(rng), static_cast<int>(rng() % 40) - 20);
        };
        r.min_distance_nm = value();
        r.collision = (rng() & 1U) != 0;
        r.clear_of_safety_radius = (rng() & 1U) != 0;
        r.reached_goal = (rng() & 1U) != 0;
        r.time_min = value();
        r.path_length_nm = value();
        r.max_cross_track_nm = value();
        r.avoidance_time_min = value();
        r.heading_span_deg = value();
        r.finite = (rng() & 1U) != 0;
        r.max_port_alteration_deg = value();
        r.max_starboard_alteration_deg = value();
        r.forbidden_port_alteration_deg = value();
        r.last_resort_port_alteration_deg = value();
        r.ruled_out_port_alteration_deg = value();
        rows.push_back(r);
    }
    const std::string csv = sweep_rows_csv(rows);
    const std::vector<SweepRow> read = read_sweep_rows_csv(csv, "rows.csv");
    REQUIRE(read.size() == rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) CHECK(same(read[i], rows[i]));
    CHECK(sweep_rows_csv(read) == csv);
}

TEST_CASE("reading and merging shards refuse what is not one whole sweep", "[marine][sweep][shard]") {
    const std::string header = sweep_rows_csv({});
    CHECK_THROWS_WITH(read_sweep_rows_csv("", "a.csv"), Catch::Contains("a.csv:line 1: expected the header"));
    CHECK_THROWS_WITH(read_sweep_rows_csv("index,x\n", "a.csv"), Catch::Contains("a.csv:line 1: expected the header"));
    CHECK_THROWS_WITH(read_sweep_rows_csv(header + "0,1,2\n", "a.csv"),
                      Catch::Contains("a.csv:line 2: expected 17 comma-separated fields"));
    CHECK_THROWS_WITH(read_sweep_rows_csv(header + "0,1,0.5,2,1,0,60,13,0.1,0,20,1,0,0,0,0,0\n", "a.csv"),
                      Catch::Contains("a.csv:line 2: expected 0 or 1, found '2'"));
    CHECK_THROWS_WITH(read_sweep_rows_csv(header + "0,1,half,0,1,0,60,13,0.1,0,20,1,0,0,0,0,0\n", "a.csv"),
                      Catch::Contains("expected a number, found 'half'"));
    CHECK_THROWS_WITH(read_sweep_rows_csv(header + "-1,1,0.5,0,1,0,60,13,0.1,0,20,1,0,0,0,0,0\n", "a.csv"),
                      Catch::Contains("expected a count, found '-1'"));
    std::vector<SweepRow> rows(5);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].index = i;
    CHECK(merge_sweep_rows(rows, 5).size() == 5);
    CHECK_THROWS_WITH(merge_sweep_rows(rows, 6), Catch::Contains("encounter 5 is missing"));
    CHECK_THROWS_WITH(merge_sweep_rows(rows, 4), Catch::Contains("encounter 4 is beyond the sweep's 4 encounters"));
    std::vector<SweepRow> gap = rows;
    gap.erase(gap.begin() + 2);
    CHECK_THROWS_WITH(merge_sweep_rows(gap, 5), Catch::Contains("encounter 2 is missing"));
    std::vector<SweepRow> twice = rows;
    twice[3].index = 2;
    CHECK_THROWS_WITH(merge_sweep_rows(twice, 5), Catch::Contains("encounter 2 appears twice"));
}

TEST_CASE("an encounter's JSON reads back to the same run", "[marine][sweep][shard]") {
    const SweepOptions o = tiny_sweep();
    const RuleEngines engines{fuzzy::load_engine(o.encounter.track_keeping_rules),
                              fuzzy::load_engine(o.encounter.collision_avoidance_rules)};
    for (std::size_t i = 0; i < 6; ++i) {
        const Scenario original = sweep_scenario(o, i);
        const Scenario read = parse_scenario(encounter_json(original), "encounter.json");
        CHECK(read.name == original.name);
        REQUIRE(read.obstacles.size() == original.obstacles.size());
        CHECK(read.heading_deg == original.heading_deg);
        CHECK(read.speed_nm_per_min == original.speed_nm_per_min);
        CHECK(read.track_keeping_rules == original.track_keeping_rules);
        CHECK(same(sweep_row(i, simulate(read, engines)), sweep_row(i, simulate(original, engines))));
    }
}

TEST_CASE("the oracle's columns read back too, and shards with and without them do not merge",
          "[marine][sweep][shard]") {
    std::vector<SweepRow> rows(3);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        rows[i].index = i;
        rows[i].min_distance_nm = 0.1 * static_cast<double>(i) + 1.0 / 3.0;
        OracleResult o;
        o.best_cpa_nm = 0.7 + static_cast<double>(i) / 7.0;
        o.avoidable = i != 1;
        o.safety_achievable = i == 2;
        o.no_manoeuvre_cpa_nm = 0.05 * static_cast<double>(i);
        o.detection_min = 12.5 + static_cast<double>(i);
        o.heading_change_deg = -35.0;
        o.hold_min = i == 0 ? std::numeric_limits<double>::infinity() : 4.0;
        rows[i].oracle = o;
    }
    const std::string csv = sweep_rows_csv(rows);
    const std::vector<SweepRow> read = read_sweep_rows_csv(csv, "oracle.csv");
    REQUIRE(read.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        REQUIRE(read[i].oracle.has_value());
        CHECK(read[i].oracle->best_cpa_nm == rows[i].oracle->best_cpa_nm);
        CHECK(read[i].oracle->avoidable == rows[i].oracle->avoidable);
        CHECK(read[i].oracle->safety_achievable == rows[i].oracle->safety_achievable);
        CHECK(read[i].oracle->hold_min == rows[i].oracle->hold_min);
    }
    CHECK(sweep_rows_csv(read) == csv);
    CHECK(aggregate_sweep(read).avoidable == 2);
    std::vector<SweepRow> mixed = read;
    mixed[2].oracle.reset();
    CHECK_THROWS_WITH(merge_sweep_rows(mixed, 3), Catch::Contains("only one has the oracle's columns"));
}
