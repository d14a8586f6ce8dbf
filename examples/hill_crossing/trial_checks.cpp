// SPDX-License-Identifier: MIT
#include "trial_checks.hpp"

#include <algorithm>
#include <vector>

#include "printable.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"
#include "swarmbot/experiment/trial.hpp"

namespace swarmbot::hill_crossing {

namespace {

std::string field(const char* name) { return std::string("field \"") + name + "\": "; }

std::string number(double v) { return programs::formatted("%.10g", v); }

// The fields a record may have: those trial_to_json writes, its "error" (an invalid world),
// and the validity verdict ("valid", "invalid").
bool known_field(const std::string& key) {
    static const std::vector<std::string> known = [] {
        std::vector<std::string> k;
        const json written = trial_to_json(ex::TrialRecord{});
        for (const auto& item : written.items()) k.push_back(item.key());
        for (const char* extra : {"error", "valid", "invalid"}) k.emplace_back(extra);
        return k;
    }();
    return std::find(known.begin(), known.end(), key) != known.end();
}

std::optional<std::string> validity_problem(const json& t) {
    std::string reasons;
    if (t.contains("invalid")) {
        const json& list = t.at("invalid");
        if (!list.is_array()) return field("invalid") + "not a list of reasons";
        for (const json& why : list) {
            if (!why.is_string()) return field("invalid") + "not a list of reasons";
            reasons += (reasons.empty() ? "" : "; ") + ex::quoted_for_message(why.get<std::string>());
        }
    }
    if (t.contains("valid")) {
        const json& v = t.at("valid");
        if (!v.is_boolean()) return field("valid") + "not true or false";
        if (!v.get<bool>()) return "the trial is marked invalid" + (reasons.empty() ? std::string() : ": " + reasons);
        if (!reasons.empty()) return field("invalid") + "reasons given for a trial marked valid: " + reasons;
    } else if (!reasons.empty()) {
        return "the trial is marked invalid: " + reasons;
    }
    if (t.contains("error")) return "the trial is marked invalid (its world was refused): " + t.at("error").dump();
    return std::nullopt;
}

}  // namespace

std::optional<std::string> impossible_outcome(const ex::TrialRecord& r) {
    // A time limit hill_crossing accepts: only then is its tick count a number of ticks.
    if (!(r.scenario.time_limit_s > 0.0 && r.scenario.time_limit_s <= ex::max_time_limit_s))
        return field("time_limit_s") + number(r.scenario.time_limit_s) + " s, not in (0, 86400]";
    const std::size_t robots = r.scenario.robots;
    const std::uint64_t limit = ex::TrialTracker::tick_limit(r.scenario);
    const std::string of_robots = " of " + std::to_string(robots) + " s-bots";
    if (r.failure == ex::Failure::invalid) return field("failure") + "\"invalid\": the trial did not run";
    if (robots < 1) return field("robots") + "0";
    if (r.toppled > robots) return field("toppled") + std::to_string(r.toppled) + " s-bots toppled" + of_robots;
    if ((r.failure == ex::Failure::toppled) != (r.toppled > 0))
        return field("toppled") + std::to_string(r.toppled) + " s-bots toppled in a trial that ended " +
               (r.success ? "in success" : ex::failure_name(r.failure));
    if (r.swarmbot_size < 1 || r.swarmbot_size > robots)
        return field("swarmbot_size") + "a swarm-bot of " + std::to_string(r.swarmbot_size) + of_robots;
    if (r.assembled != (r.swarmbot_size >= 2))
        return field("assembled") + (r.assembled ? "true" : "false") + " with a largest swarm-bot of " +
               std::to_string(r.swarmbot_size);
    if (r.time_to_assemble_s.has_value() != (r.swarmbot_size >= 2))
        return field("time_to_assemble_s") + (r.time_to_assemble_s ? "a time" : "no time") +
               " with a largest swarm-bot of " + std::to_string(r.swarmbot_size);
    if (r.completion_time_s && *r.completion_time_s > mock::seconds_of(limit))
        return field("completion_time_s") + number(*r.completion_time_s) + " s, beyond the time limit of " +
               number(r.scenario.time_limit_s) + " s";
    if (r.ticks < 1 || r.ticks > limit)
        return field("ticks") + std::to_string(r.ticks) + ", beyond the " + std::to_string(limit) +
               " ticks of the time limit (" + number(r.scenario.time_limit_s) + " s at 10 Hz)";
    if (r.failure == ex::Failure::timeout && r.ticks != limit)
        return field("ticks") + "a timeout after " + std::to_string(r.ticks) + " ticks, not at the limit of " +
               std::to_string(limit);
    const double end = mock::seconds_of(r.ticks);  // as the mock's World::time()
    if (r.completion_time_s && *r.completion_time_s != end)
        return field("completion_time_s") + number(*r.completion_time_s) + " s, not the time of its last tick " +
               std::to_string(r.ticks) + " (" + number(end) + " s)";
    if (r.time_to_assemble_s && *r.time_to_assemble_s > end)
        return field("time_to_assemble_s") + number(*r.time_to_assemble_s) + " s, after the trial's end at " +
               number(end) + " s";
    if (r.retreat_cycles < 0 || static_cast<std::uint64_t>(r.retreat_cycles) > r.ticks)
        return field("retreat_cycles") + std::to_string(r.retreat_cycles) + " in " + std::to_string(r.ticks) + " ticks";
    return std::nullopt;
}

std::optional<std::string> trial_record_problem(const json& t, ex::TrialRecord& out) {
    if (!t.is_object()) return std::string("a trial record is not an object");
    for (const auto& item : t.items())
        if (!known_field(item.key())) return "unknown field " + ex::quoted_for_message(item.key());
    if (auto e = validity_problem(t)) return e;
    ex::TrialRecord r;
    if (auto e = trial_from_json(t, r)) return e;
    if (auto e = impossible_outcome(r)) return e;
    out = r;
    return std::nullopt;
}

}  // namespace swarmbot::hill_crossing
