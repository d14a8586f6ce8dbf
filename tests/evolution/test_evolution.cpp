// SPDX-License-Identifier: MIT
// The evolution of the self-assembly perceptron: approach configurations, determinism of the
// evolution (same seed, same result, whatever the thread count), the weights header, and the
// committed weights' grip success on held-out configurations.
#include <catch2/catch.hpp>

#include <cmath>

#include "approach_trial.hpp"
#include "evolution.hpp"
#include "swarmbot/linear_self_assembly_weights.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "weights_header.hpp"

using namespace swarmbot;
using namespace swarmbot::evolution;

TEST_CASE("approach configurations are what the brief asks and sets are disjoint", "[evolution]") {
    const mock::WorldParams wp = trial_world_params(4, 1);
    std::size_t counts[max_red + 1] = {};
    for (std::uint64_t k = 0; k < 300; ++k) {
        const ApproachConfig c = make_config(config_id(ConfigSet::held_out, k));
        REQUIRE(c.red_count >= 1);
        REQUIRE(c.red_count <= max_red);
        ++counts[c.red_count];
        CHECK(c.distance <= max_start_distance);
        const auto centres = red_centres(c, wp);
        const mock::Vec2 me{c.assembler.x, c.assembler.y};
        CHECK((me - centres[c.reference]).norm() == Approx(c.distance).margin(1e-6));
        for (std::size_t r = 0; r < c.red_count; ++r) CHECK((me - centres[r]).norm() >= 2.0 * wp.sbot.radius + start_clearance - 1e-6);
        // Same id, same configuration.
        const ApproachConfig again = make_config(c.id);
        CHECK(again.assembler.x == c.assembler.x);
        CHECK(again.red_heading[0] == c.red_heading[0]);
    }
    CHECK(counts[1] > 50);
    CHECK(counts[2] > 50);
    CHECK(counts[3] > 50);
    for (std::uint64_t g = 0; g < 50; ++g) {
        for (std::uint64_t k = 0; k < 10; ++k) CHECK((training_config_id(1, g, k) >> config_set_shift) == 0);
    }
    CHECK((config_id(ConfigSet::held_out, 7) >> config_set_shift) == 2);
    CHECK((config_id(ConfigSet::validation, 7) >> config_set_shift) == 1);
}

TEST_CASE("a zero network never grips", "[evolution]") {
    const PerceptronWeights zero{};
    const SetSummary s = evaluate_set(zero, ConfigSet::held_out, 10, 2);
    CHECK(s.successes == 0);
}

TEST_CASE("the evolution is deterministic for a seed and any thread count", "[evolution]") {
    EvolutionOptions o;
    o.seed = 7;
    o.generations = 3;
    o.population = 8;
    o.configurations = 6;
    o.validation = 6;
    o.finalists = 2;
    o.jobs = 1;
    const EvolutionResult a = evolve(o);
    o.jobs = 2;
    const EvolutionResult b = evolve(o);
    REQUIRE(a.history.size() == 3);
    CHECK(a.best_fitness == b.best_fitness);
    CHECK(a.validation_fitness == b.validation_fitness);
    CHECK(a.weights == b.weights);
    for (std::size_t g = 0; g < a.history.size(); ++g) {
        CHECK(a.history[g].best == b.history[g].best);
        CHECK(a.history[g].mean == b.history[g].mean);
        CHECK(a.history[g].sigma == b.history[g].sigma);
    }
    o.seed = 8;
    const EvolutionResult c = evolve(o);
    CHECK(c.weights != a.weights);
    CHECK(c.history[0].mean != a.history[0].mean);
}

TEST_CASE("the weights header round-trips every weight exactly", "[evolution]") {
    PerceptronWeights w{};
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = static_cast<float>(std::pow(-1.7, static_cast<double>(k))) / 3.0f;
    w[3] = 2.0f;  // printed without a decimal point by %g
    w[4] = 1e-7f;
    WeightsProvenance p;
    p.command = "evolve_self_assembly --seed 3";
    p.seed = 3;
    p.generations = 5;
    const std::string text = weights_header(w, p);
    CHECK(text.find("self_assembly_weights_evolved = true") != std::string::npos);
    CHECK(text.find("evolve_self_assembly --seed 3") != std::string::npos);
    const auto back = parse_weights_header(text);
    REQUIRE(back.has_value());
    CHECK(*back == w);
    CHECK_FALSE(parse_weights_header("PerceptronWeights self_assembly_weights{1.0f, 2.0f};").has_value());
    CHECK_FALSE(parse_weights_header("nothing here").has_value());
}

TEST_CASE("the committed weights are the evolved ones", "[evolution]") {
    CHECK(self_assembly_weights_evolved);
}

TEST_CASE("the committed weights grip in at least 90% of 100 held-out approach configurations", "[evolution]") {
    const SetSummary s = evaluate_set(self_assembly_weights, ConfigSet::held_out, 100, 2);
    INFO("success rate " << s.success_rate << ", median time to grip " << s.median_time << " s");
    CHECK(s.success_rate >= 0.9);
}

TEST_CASE("the committed linear weights are evolved, and grip rear-lit chain ends in at least 90% of 100 held-out configurations",
          "[evolution]") {
    CHECK(linear_self_assembly_weights_evolved);
    const SetSummary s = evaluate_set(linear_self_assembly_weights, ConfigSet::held_out, 100, 2, behaviours::Morphology::linear);
    INFO("success rate " << s.success_rate << ", median time to grip " << s.median_time << " s");
    CHECK(s.success_rate >= 0.9);
    // The weights evolved for structures lit all round do markedly worse on rear-lit ones: the
    // reason connected coordination has its own.
    const SetSummary other = evaluate_set(self_assembly_weights, ConfigSet::held_out, 100, 2, behaviours::Morphology::linear);
    CHECK(other.success_rate < s.success_rate);
}

TEST_CASE("a weights header round-trips under the linear name too", "[evolution]") {
    PerceptronWeights w{};
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = 0.25f * static_cast<float>(k) - 1.0f;
    WeightsProvenance p;
    p.name = "linear_self_assembly_weights";
    const std::string text = weights_header(w, p);
    CHECK(text.find("inline constexpr PerceptronWeights linear_self_assembly_weights{") != std::string::npos);
    const auto back = parse_weights_header(text, "linear_self_assembly_weights");
    REQUIRE(back.has_value());
    CHECK(*back == w);
    CHECK_FALSE(parse_weights_header(text).has_value());  // not under the other name
}
