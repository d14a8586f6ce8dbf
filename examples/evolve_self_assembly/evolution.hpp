// SPDX-License-Identifier: MIT
#pragma once
// The evolution of the self-assembly perceptron: CMA-ES over the 15 weights, fitness = mean
// trial fitness over a generation's approach configurations, evaluated on several threads.
//
// Results are identical for any number of threads: every trial is a pure function of the
// candidate's weights and the configuration id (the id is derived from the run's seed, the
// generation and the configuration's index), each result goes to its own slot, and sums are
// taken afterwards in a fixed order. All candidates of one generation meet the same
// configurations (common random numbers), so their ranking compares like with like.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "approach_trial.hpp"
#include "cma_es.hpp"

namespace swarmbot::evolution {

// Run f(i) for i in [0, count) on `jobs` threads (the calling thread is one of them).
template <class F>
void parallel_for(std::size_t count, std::size_t jobs, F&& f) {
    jobs = std::max<std::size_t>(1, std::min(jobs, count));
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) f(i);
    };
    std::vector<std::thread> threads;
    threads.reserve(jobs - 1);
    for (std::size_t t = 1; t < jobs; ++t) threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads) t.join();
}

inline PerceptronWeights to_weights(const Eigen::VectorXd& x) {
    PerceptronWeights w{};
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = static_cast<float>(x(static_cast<Eigen::Index>(k)));
    return w;
}

// Mean fitness of each candidate over the same configurations; trials run in parallel.
inline std::vector<double> mean_fitness(const std::vector<PerceptronWeights>& candidates,
                                        const std::vector<ApproachConfig>& configs, std::size_t jobs) {
    const std::size_t nc = configs.size();
    std::vector<double> trial(candidates.size() * nc, 0.0);
    parallel_for(trial.size(), jobs, [&](std::size_t i) { trial[i] = run_trial(candidates[i / nc], configs[i % nc]).fitness; });
    std::vector<double> mean(candidates.size(), 0.0);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        double s = 0.0;
        for (std::size_t k = 0; k < nc; ++k) s += trial[c * nc + k];  // fixed order
        mean[c] = nc > 0 ? s / static_cast<double>(nc) : 0.0;
    }
    return mean;
}

struct EvolutionOptions {
    std::uint64_t seed = 1;
    std::size_t generations = 150;
    std::size_t population = 20;      // lambda
    std::size_t configurations = 40;  // approach configurations per generation
    std::size_t validation = 200;     // validation configurations for the final choice
    std::size_t finalists = 5;        // best individuals of the last generations also validated
    std::size_t jobs = 1;
    double sigma0 = 1.0;              // initial step size (the mean starts at 0: a still s-bot)
    behaviours::Morphology targets = behaviours::Morphology::any;  // how the structures invite grips
};

struct GenerationStats {
    std::size_t generation = 0;
    double best = 0.0;  // best candidate's mean fitness on this generation's configurations
    double mean = 0.0;  // mean over the population
    double sigma = 0.0;
};

struct EvolutionResult {
    PerceptronWeights weights{};    // the chosen weights (best on the validation set)
    double best_fitness = 0.0;      // best fitness seen in any generation (training configurations)
    double validation_fitness = 0.0;  // of the chosen weights
    std::vector<GenerationStats> history;
};

// The evolution. `progress` is called after every generation.
inline EvolutionResult evolve(const EvolutionOptions& o,
                              const std::function<void(const GenerationStats&)>& progress = {}) {
    const auto n = static_cast<Eigen::Index>(perceptron_weight_count);
    CmaEs es(Eigen::VectorXd::Zero(n), o.sigma0, o.population, mix64(o.seed ^ 0xC3A5C85C97CB3127ull));
    EvolutionResult result;
    result.best_fitness = -std::numeric_limits<double>::infinity();
    // Finalists: the best candidate of each of the last `finalists` generations.
    std::vector<PerceptronWeights> finalists;
    std::vector<ApproachConfig> configs(o.configurations);
    for (std::size_t g = 0; g < o.generations; ++g) {
        for (std::size_t k = 0; k < o.configurations; ++k) configs[k] = make_config(training_config_id(o.seed, g, k), o.targets);
        const std::vector<Eigen::VectorXd>& xs = es.ask();
        std::vector<PerceptronWeights> candidates(xs.size());
        for (std::size_t i = 0; i < xs.size(); ++i) candidates[i] = to_weights(xs[i]);
        const std::vector<double> f = mean_fitness(candidates, configs, o.jobs);
        GenerationStats s;
        s.generation = g;
        std::size_t best = 0;
        double sum = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i) {
            sum += f[i];
            if (f[i] > f[best]) best = i;
        }
        s.best = f[best];
        s.mean = sum / static_cast<double>(f.size());
        es.tell(f);
        s.sigma = es.sigma();
        result.best_fitness = std::max(result.best_fitness, s.best);
        if (g + o.finalists >= o.generations) finalists.push_back(candidates[best]);
        result.history.push_back(s);
        if (progress) progress(s);
    }
    // Choose among the final mean and the finalists on validation configurations (disjoint from
    // the training and the held-out ones): the training fitness of a single generation is noisy.
    finalists.push_back(to_weights(es.mean()));
    std::vector<ApproachConfig> validation(o.validation);
    for (std::size_t k = 0; k < o.validation; ++k) validation[k] = make_config(config_id(ConfigSet::validation, k), o.targets);
    const std::vector<double> v = mean_fitness(finalists, validation, o.jobs);
    std::size_t chosen = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
        if (v[i] > v[chosen]) chosen = i;
    result.weights = finalists[chosen];
    result.validation_fitness = v.empty() ? 0.0 : v[chosen];
    return result;
}

// Grip success and time to grip over a fixed set of configurations.
struct SetSummary {
    std::size_t configurations = 0;
    std::size_t successes = 0;
    double success_rate = 0.0;
    double median_time = std::numeric_limits<double>::quiet_NaN();  // s, over the successes
    double mean_fitness = 0.0;
};

inline SetSummary evaluate_set(const PerceptronWeights& weights, ConfigSet set, std::size_t count, std::size_t jobs,
                               behaviours::Morphology targets = behaviours::Morphology::any) {
    std::vector<TrialResult> r(count);
    parallel_for(count, jobs, [&](std::size_t k) { r[k] = run_trial(weights, make_config(config_id(set, k), targets)); });
    SetSummary s;
    s.configurations = count;
    std::vector<double> times;
    double sum = 0.0;
    for (const TrialResult& t : r) {
        sum += t.fitness;
        if (t.success) times.push_back(t.time);
    }
    s.successes = times.size();
    s.success_rate = count > 0 ? static_cast<double>(times.size()) / static_cast<double>(count) : 0.0;
    s.mean_fitness = count > 0 ? sum / static_cast<double>(count) : 0.0;
    if (!times.empty()) {
        std::sort(times.begin(), times.end());
        const std::size_t m = times.size() / 2;
        s.median_time = times.size() % 2 == 1 ? times[m] : 0.5 * (times[m - 1] + times[m]);
    }
    return s;
}

}  // namespace swarmbot::evolution
