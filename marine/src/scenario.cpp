#include "marine/scenario.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "marine/angles.hpp"

#ifndef MARINE_INSTALL_RULES_DIR
#define MARINE_INSTALL_RULES_DIR ""
#endif
#ifndef MARINE_SOURCE_RULES_DIR
#define MARINE_SOURCE_RULES_DIR ""
#endif
#ifndef MARINE_INSTALL_SCENARIO_DIR
#define MARINE_INSTALL_SCENARIO_DIR ""
#endif
#ifndef MARINE_SOURCE_SCENARIO_DIR
#define MARINE_SOURCE_SCENARIO_DIR ""
#endif

namespace marine {

namespace {

using nlohmann::json;

/// A view of one JSON object that knows its pointer, so every error can name it.
class Reader {
public:
    Reader(const json& value, std::string pointer, const std::string& source)
        : value_(value), pointer_(std::move(pointer)), source_(source) {}

    [[noreturn]] void fail(const std::string& key, const std::string& detail) const {
        throw ScenarioError(source_, key.empty() ? pointer_ : pointer_ + "/" + key, detail);
    }

    [[nodiscard]] bool has(const std::string& key) const { return value_.contains(key); }

    [[nodiscard]] Reader object(const std::string& key) const {
        const json& v = value_.at(key);
        if (!v.is_object()) fail(key, "expected an object, got " + std::string(v.type_name()));
        return {v, pointer_ + "/" + key, source_};
    }

    [[nodiscard]] std::optional<Reader> optional_object(const std::string& key) const {
        if (!has(key) || value_.at(key).is_null()) return std::nullopt;
        return object(key);
    }

    [[nodiscard]] double number(const std::string& key) const {
        if (!has(key)) fail(key, "missing required number");
        const json& v = value_.at(key);
        if (!v.is_number()) fail(key, "expected a number, got " + std::string(v.type_name()));
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "expected a finite number");
        return d;
    }

    [[nodiscard]] double number(const std::string& key, double fallback) const {
        return has(key) && !value_.at(key).is_null() ? number(key) : fallback;
    }

    [[nodiscard]] double positive(const std::string& key, double fallback) const {
        const double d = number(key, fallback);
        if (!(d > 0.0)) fail(key, "expected a positive number, got " + format(d));
        return d;
    }

    [[nodiscard]] double non_negative(const std::string& key, double fallback) const {
        const double d = number(key, fallback);
        if (d < 0.0) fail(key, "expected a number >= 0, got " + format(d));
        return d;
    }

    [[nodiscard]] std::string string(const std::string& key, const std::string& fallback) const {
        if (!has(key) || value_.at(key).is_null()) return fallback;
        const json& v = value_.at(key);
        if (!v.is_string()) fail(key, "expected a string, got " + std::string(v.type_name()));
        return v.get<std::string>();
    }

    [[nodiscard]] bool boolean(const std::string& key, bool fallback) const {
        if (!has(key) || value_.at(key).is_null()) return fallback;
        const json& v = value_.at(key);
        if (!v.is_boolean()) fail(key, "expected true or false, got " + std::string(v.type_name()));
        return v.get<bool>();
    }

    [[nodiscard]] const json& raw(const std::string& key) const { return value_.at(key); }
    [[nodiscard]] const std::string& pointer() const { return pointer_; }
    [[nodiscard]] const std::string& source() const { return source_; }

    static std::string format(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }

private:
    const json& value_;
    std::string pointer_;
    const std::string& source_;
};

Eigen::Vector2d read_point(const json& v, const std::string& pointer, const std::string& source) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
        throw ScenarioError(source, pointer, "expected a point [x, y] of two numbers (nm)");
    }
    Eigen::Vector2d p{v[0].get<double>(), v[1].get<double>()};
    if (!p.allFinite()) throw ScenarioError(source, pointer, "expected finite coordinates");
    return p;
}

std::string line_column(std::string_view text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

void read_ship(const Reader& r, ShipParameters& p) {
    p.a_per_min = r.number("a", p.a_per_min);
    p.b_min = r.non_negative("b", p.b_min);
    p.c_per_min2 = r.number("c", p.c_per_min2);
    p.f_per_min = r.positive("f", p.f_per_min);
    p.w_nm_per_rad2 = r.number("W", p.w_nm_per_rad2);
    p.s_nm_per_min2 = r.number("S", p.s_nm_per_min2);
    p.g1_nm_per_rad = r.number("g1", p.g1_nm_per_rad);
    p.g2_nm_min2_per_rad3 = r.number("g2", p.g2_nm_min2_per_rad3);
    p.max_rudder_deg = r.positive("max_rudder_deg", p.max_rudder_deg);
    p.max_rudder_rate_deg_per_min = r.positive("max_rudder_rate_deg_min", p.max_rudder_rate_deg_per_min);
}

void read_avoidance(const Reader& r, Scenario& s) {
    CollisionAvoidanceSettings& a = s.avoidance;
    s.avoidance_enabled = r.boolean("enabled", s.avoidance_enabled);
    a.detection_range_nm = r.positive("detection_range_nm", a.detection_range_nm);
    a.activation_dcpa_nm = r.non_negative("activation_dcpa_nm", a.activation_dcpa_nm);
    a.release_dcpa_nm = r.non_negative("release_dcpa_nm", std::max(a.release_dcpa_nm, a.activation_dcpa_nm));
    if (a.release_dcpa_nm < a.activation_dcpa_nm) {
        r.fail("release_dcpa_nm", "must be >= activation_dcpa_nm");
    }
    a.offset_rate_deg_per_min = r.positive("offset_rate_deg_min", a.offset_rate_deg_per_min);
    a.colreg_offset_rate_deg_per_min =
        r.positive("colreg_offset_rate_deg_min", a.colreg_offset_rate_deg_per_min);
    a.psi_ca_sign = r.number("psi_ca_sign", a.psi_ca_sign);
    a.hold_course_while_avoiding = r.boolean("hold_course_while_avoiding", a.hold_course_while_avoiding);
    a.engagement_rate_per_min = r.positive("engagement_rate_per_min", a.engagement_rate_per_min);
    if (a.psi_ca_sign != 1.0 && a.psi_ca_sign != -1.0) r.fail("psi_ca_sign", "expected 1 or -1");
    const std::string phi = r.string("phi_reading", std::string(to_string(a.phi_reading)));
    const auto reading = phi_reading_from_string(phi);
    if (!reading) {
        r.fail("phi_reading", "unknown reading \"" + phi +
                                  "\"; expected course, from, relative_course or relative_from");
    }
    a.phi_reading = *reading;
    if (a.combination || r.has("combination")) {
        const std::string comb = r.string("combination", a.combination ? std::string(to_string(*a.combination)) : "");
        const auto combination = combination_from_string(comb);
        if (!combination) {
            r.fail("combination", "unknown rule \"" + comb +
                                      "\"; expected most_threatening, weighted or all_targets");
        }
        a.combination = *combination;
    }
    a.pass_distance_nm = r.positive("pass_distance_nm", a.pass_distance_nm);
    a.max_alteration_deg = r.positive("max_alteration_deg", a.max_alteration_deg);
    a.candidate_step_deg = r.positive("candidate_step_deg", a.candidate_step_deg);
    if (a.max_alteration_deg > 180.0) r.fail("max_alteration_deg", "expected at most 180");
    if (a.candidate_step_deg > a.max_alteration_deg) {
        r.fail("candidate_step_deg", "must be <= max_alteration_deg");
    }
    a.predicted_turn_rate_deg_per_min =
        r.positive("predicted_turn_rate_deg_min", a.predicted_turn_rate_deg_per_min);
    a.prediction_horizon_min = r.positive("prediction_horizon_min", a.prediction_horizon_min);
    a.close_quarters_nm = r.non_negative("close_quarters_nm", a.close_quarters_nm);
    a.close_quarters_turn_deg = r.positive("close_quarters_turn_deg", a.close_quarters_turn_deg);
    CloseQuartersHelmSettings& h = a.close_quarters_helm;
    h.kp = r.positive("close_quarters_helm_kp", h.kp);
    h.kd_min = r.non_negative("close_quarters_helm_kd", h.kd_min);
    h.release_deg = r.positive("close_quarters_release_deg", h.release_deg);
}

// Appends a leg starting at `start_min` with velocity `v`; the start point is where the
// previous leg has brought the obstacle, so the path is continuous.
void add_leg(ObstacleSpec& spec, double start_min, const Eigen::Vector2d& v) {
    spec.legs.push_back({start_min, spec.position_at(start_min), v});
}

// "legs": [{"from_min", "vx", "vy"}, ...] or "waypoints": [[x, y], ...] with "speed"
// (docs/marine.md, "Targets that turn").
void read_obstacle_turns(const Reader& o, ObstacleSpec& spec) {
    const bool has_legs = o.has("legs") && !o.raw("legs").is_null();
    const bool has_waypoints = o.has("waypoints") && !o.raw("waypoints").is_null();
    if (has_legs && has_waypoints) o.fail("waypoints", "give either legs or waypoints, not both");
    if (has_legs) {
        const json& legs = o.raw("legs");
        if (!legs.is_array()) o.fail("legs", "expected an array of {from_min, vx, vy} objects");
        double previous = 0.0;
        for (std::size_t j = 0; j < legs.size(); ++j) {
            const std::string key = "legs/" + std::to_string(j);
            if (!legs[j].is_object()) o.fail(key, "expected an object {from_min, vx, vy}");
            const Reader leg(legs[j], o.pointer() + "/" + key, o.source());
            const double from = leg.number("from_min");
            if (!(from > previous)) {
                leg.fail("from_min", "expected a time after " + Reader::format(previous) +
                                         " min (legs start in increasing order, after t = 0)");
            }
            add_leg(spec, from, {leg.number("vx", 0.0), leg.number("vy", 0.0)});
            previous = from;
        }
    }
    if (has_waypoints) {
        if (o.has("vx") || o.has("vy")) o.fail("vx", "an obstacle with waypoints takes its velocity from speed");
        if (!o.has("speed")) o.fail("speed", "missing required number: an obstacle with waypoints needs its speed (nm/min)");
        const double speed = o.positive("speed", 1.0);
        const json& wps = o.raw("waypoints");
        if (!wps.is_array() || wps.empty()) o.fail("waypoints", "expected a non-empty array of [x, y] points");
        Eigen::Vector2d at = spec.position_nm;
        double t = 0.0;
        for (std::size_t j = 0; j < wps.size(); ++j) {
            const std::string pointer = o.pointer() + "/waypoints/" + std::to_string(j);
            const Eigen::Vector2d next = read_point(wps[j], pointer, o.source());
            const Eigen::Vector2d d = next - at;
            if (d.norm() < 1e-9) throw ScenarioError(o.source(), pointer, "repeats the previous point; a leg needs a length");
            const Eigen::Vector2d v = d * (speed / d.norm());
            if (j == 0) {
                spec.velocity_nm_per_min = v;
            } else {
                add_leg(spec, t, v);
            }
            t += d.norm() / speed;
            at = next;
        }
        // After the last waypoint it keeps its last course and speed.
    }
}

}  // namespace

std::vector<std::filesystem::path> rule_search_path(const std::filesystem::path& scenario_dir) {
    std::vector<std::filesystem::path> dirs;
    if (!scenario_dir.empty()) dirs.push_back(scenario_dir);
    for (const char* d : {MARINE_INSTALL_RULES_DIR, MARINE_SOURCE_RULES_DIR}) {
        if (*d != '\0') dirs.emplace_back(d);
    }
    return dirs;
}

std::filesystem::path resolve_rule_file(const std::filesystem::path& name,
                                        const std::filesystem::path& scenario_dir) {
    if (name.is_absolute()) return name;
    std::error_code ec;
    for (const auto& dir : rule_search_path(scenario_dir)) {
        auto candidate = dir / name;
        if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
    }
    return scenario_dir.empty() ? name : scenario_dir / name;
}

std::filesystem::path default_scenario_dir() {
    std::error_code ec;
    std::filesystem::path installed = MARINE_INSTALL_SCENARIO_DIR;
    if (!installed.empty() && std::filesystem::is_directory(installed, ec)) return installed;
    return MARINE_SOURCE_SCENARIO_DIR;
}

Scenario parse_scenario(std::string_view text, std::string_view source_name,
                        const std::filesystem::path& base_dir) {
    const std::string source(source_name);
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const std::string what = e.what();
        const auto pos = what.find("syntax error");
        throw ScenarioError(source, line_column(text, e.byte),
                            pos == std::string::npos ? what : what.substr(pos));
    } catch (const json::exception& e) {
        // Not a syntax error but still bad text: out_of_range.406 for a number such as 1e400
        // that no double can hold. Without this it escaped as a nlohmann exception.
        const std::string what = e.what();
        const auto bracket = what.find("] ");
        throw ScenarioError(source, "", bracket == std::string::npos ? what : what.substr(bracket + 2));
    }
    if (!root.is_object()) throw ScenarioError(source, "", "expected a JSON object at the top level");
    const Reader r(root, "", source);

    Scenario s;
    s.source = base_dir.empty() ? std::filesystem::path() : std::filesystem::path(source);
    s.name = r.string("name", std::filesystem::path(source).stem().string());

    if (!r.has("own_ship")) r.fail("own_ship", "missing required object own_ship {x, y}");
    const Reader own = r.object("own_ship");
    s.start_nm = {own.number("x"), own.number("y")};
    s.speed_nm_per_min = own.non_negative("speed", s.ship.steady_speed_nm_per_min());

    if (!r.has("waypoints")) r.fail("waypoints", "missing required array of [x, y] points");
    const json& wps = r.raw("waypoints");
    if (!wps.is_array() || wps.empty()) r.fail("waypoints", "expected a non-empty array of [x, y] points");
    if (wps.size() == 1) s.waypoints.push_back(s.start_nm);
    for (std::size_t i = 0; i < wps.size(); ++i) {
        s.waypoints.push_back(read_point(wps[i], "/waypoints/" + std::to_string(i), source));
    }
    for (std::size_t i = 0; i + 1 < s.waypoints.size(); ++i) {
        if ((s.waypoints[i + 1] - s.waypoints[i]).norm() < 1e-9) {
            r.fail("waypoints/" + std::to_string(i + (wps.size() == 1 ? 0 : 1)),
                   "repeats the previous point; a leg needs a length");
        }
    }
    const Eigen::Vector2d first_leg = s.waypoints[1] - s.waypoints[0];
    s.heading_deg = own.number("heading_deg", rad_to_deg(std::atan2(first_leg.y(), first_leg.x())));

    if (auto mode = r.optional_object("mode")) {
        s.track.mode_max = mode->positive("max", s.track.mode_max);
        s.track.mode_s = mode->number("S", s.track.mode_s);
        if (s.track.mode_s < 0.0 || s.track.mode_s > s.track.mode_max) {
            mode->fail("S", "expected S in [0, max] = [0, " + Reader::format(s.track.mode_max) + "]");
        }
    }
    if (auto regions = r.optional_object("regions")) {
        s.track.safe_half_width_nm = regions->positive("safe_half_width", s.track.safe_half_width_nm);
        s.track.danger_width_nm = regions->non_negative("danger_width", s.track.danger_width_nm);
        s.track.boundary_layer_nm = regions->non_negative("boundary_layer_nm", s.track.boundary_layer_nm);
    }
    s.track.acceptance_radius_nm = r.positive("acceptance_radius_nm", s.track.acceptance_radius_nm);

    if (r.has("obstacles") && !r.raw("obstacles").is_null()) {
        const json& obs = r.raw("obstacles");
        if (!obs.is_array()) r.fail("obstacles", "expected an array of {x, y, vx, vy} objects");
        for (std::size_t i = 0; i < obs.size(); ++i) {
            const std::string key = "obstacles/" + std::to_string(i);
            if (!obs[i].is_object()) r.fail(key, "expected an object {x, y, vx, vy}");
            const Reader o(obs[i], "/" + key, source);
            ObstacleSpec spec;
            spec.name = o.string("name", "O" + std::to_string(i + 1));
            spec.position_nm = {o.number("x"), o.number("y")};
            spec.velocity_nm_per_min = {o.number("vx", 0.0), o.number("vy", 0.0)};
            read_obstacle_turns(o, spec);
            s.obstacles.push_back(std::move(spec));
        }
    }

    s.duration_min = r.positive("duration_min", s.duration_min);
    s.dt_min = r.positive("dt_min", s.dt_min);
    if (s.dt_min > 0.5) r.fail("dt_min", "expected a step of at most 0.5 min");
    if (s.duration_min / s.dt_min > 5e7) r.fail("dt_min", "too many steps for duration_min");
    const double outer = r.number("outer_every", s.outer_every);
    if (outer < 1.0 || outer != std::floor(outer) || outer > 1000.0) {
        r.fail("outer_every", "expected an integer in [1, 1000]");
    }
    s.outer_every = static_cast<int>(outer);
    s.safety_radius_nm = r.non_negative("safety_radius_nm", s.safety_radius_nm);
    s.collision_radius_nm = r.non_negative("collision_radius_nm", s.collision_radius_nm);
    s.rejoin_tolerance_nm = r.positive("rejoin_tolerance_nm", s.rejoin_tolerance_nm);

    if (auto ship = r.optional_object("ship")) read_ship(*ship, s.ship);
    if (!own.has("speed")) s.speed_nm_per_min = s.ship.steady_speed_nm_per_min();
    if (auto c = r.optional_object("controller")) {
        s.controller.kp = c->number("kp", s.controller.kp);
        s.controller.ki_per_min = c->number("ki", s.controller.ki_per_min);
        s.controller.kd_min = c->number("kd", s.controller.kd_min);
    }
    if (auto a = r.optional_object("avoidance")) read_avoidance(*a, s);
    if (auto w = r.optional_object("watchdog")) {
        s.watchdog.window_min = w->positive("window_min", s.watchdog.window_min);
        s.watchdog.turn_deg = w->positive("turn_deg", s.watchdog.turn_deg);
        s.watchdog.min_progress_nm = w->non_negative("min_progress_nm", s.watchdog.min_progress_nm);
    }

    std::string tk = "track_keeping.json";
    std::string ca = "collision_avoidance_colreg.json";
    if (auto rules = r.optional_object("rules")) {
        tk = rules->string("track_keeping", tk);
        ca = rules->string("collision_avoidance", ca);
        if (tk.empty()) rules->fail("track_keeping", "expected a file name");
        if (ca.empty()) rules->fail("collision_avoidance", "expected a file name");
    }
    s.track_keeping_rules = resolve_rule_file(tk, base_dir);
    s.collision_avoidance_rules = resolve_rule_file(ca, base_dir);
    return s;
}

Scenario load_scenario(const std::filesystem::path& path) {
    // An ifstream opens a folder on Linux and then reads nothing: "syntax error at 1:1".
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw ScenarioError(path.string(), "", "is a folder, not a scenario file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ScenarioError(path.string(), "", "cannot open the scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path()
                                                             : std::filesystem::path(".");
    return parse_scenario(text.str(), path.string(), dir);
}

}  // namespace marine
