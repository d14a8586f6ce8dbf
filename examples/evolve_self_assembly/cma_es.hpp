// SPDX-License-Identifier: MIT
#pragma once
// CMA-ES (covariance matrix adaptation evolution strategy, (mu/mu_w, lambda) with rank-one and
// rank-mu updates and cumulative step-size adaptation), written after the standard parameter
// choices of Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial", 2016). It maximises.
//
// Deterministic: all sampling comes from one swarmbot::Random seeded by the caller (normals by
// Box-Muller on its uniforms), and ranking breaks fitness ties by sample index.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include <Eigen/Dense>

#include "swarmbot/random.hpp"

namespace swarmbot::evolution {

class CmaEs {
public:
    CmaEs(Eigen::VectorXd mean, double sigma, std::size_t lambda, std::uint64_t seed)
        : n_(static_cast<std::size_t>(mean.size())), lambda_(lambda), mean_(std::move(mean)), sigma_(sigma), rng_(seed) {
        const double n = static_cast<double>(n_);
        mu_ = lambda_ / 2;
        weights_.resize(static_cast<Eigen::Index>(mu_));
        for (std::size_t i = 0; i < mu_; ++i)
            weights_(static_cast<Eigen::Index>(i)) = std::log(static_cast<double>(mu_) + 0.5) - std::log(static_cast<double>(i + 1));
        weights_ /= weights_.sum();
        mueff_ = 1.0 / weights_.squaredNorm();
        cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
        cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
        c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
        cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
        damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
        chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
        const auto ni = static_cast<Eigen::Index>(n_);
        pc_ = Eigen::VectorXd::Zero(ni);
        ps_ = Eigen::VectorXd::Zero(ni);
        b_ = Eigen::MatrixXd::Identity(ni, ni);
        d_ = Eigen::VectorXd::Ones(ni);
        c_ = Eigen::MatrixXd::Identity(ni, ni);
    }

    // lambda new candidates x_k = mean + sigma * B D z_k, z_k ~ N(0, I).
    const std::vector<Eigen::VectorXd>& ask() {
        const auto ni = static_cast<Eigen::Index>(n_);
        samples_.assign(lambda_, Eigen::VectorXd(ni));
        for (auto& x : samples_) {
            Eigen::VectorXd z(ni);
            for (Eigen::Index k = 0; k < ni; ++k) z(k) = normal();
            x = mean_ + sigma_ * (b_ * d_.cwiseProduct(z));
        }
        return samples_;
    }

    // Update the distribution from the fitness of every candidate of the last ask().
    void tell(const std::vector<double>& fitness) {
        const auto ni = static_cast<Eigen::Index>(n_);
        std::vector<std::size_t> order(lambda_);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(), [&fitness](std::size_t a, std::size_t b) {
            return fitness[a] > fitness[b] || (fitness[a] == fitness[b] && a < b);
        });
        const Eigen::VectorXd old_mean = mean_;
        mean_.setZero();
        for (std::size_t i = 0; i < mu_; ++i) mean_ += weights_(static_cast<Eigen::Index>(i)) * samples_[order[i]];
        const Eigen::VectorXd y_w = (mean_ - old_mean) / sigma_;

        // C^(-1/2) = B D^-1 B^T
        const Eigen::VectorXd c_inv_half_y = b_ * (b_.transpose() * y_w).cwiseQuotient(d_);
        ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * c_inv_half_y;
        ++generation_;
        const double ps_norm = ps_.norm();
        const double n = static_cast<double>(n_);
        const bool hsig = ps_norm / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * static_cast<double>(generation_))) / chi_n_ <
                          1.4 + 2.0 / (n + 1.0);
        pc_ = (1.0 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2.0 - cc_) * mueff_) : 0.0) * y_w;

        Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(ni, ni);
        for (std::size_t i = 0; i < mu_; ++i) {
            const Eigen::VectorXd y = (samples_[order[i]] - old_mean) / sigma_;
            rank_mu += weights_(static_cast<Eigen::Index>(i)) * (y * y.transpose());
        }
        const double hsig_correction = hsig ? 0.0 : cc_ * (2.0 - cc_);
        c_ = (1.0 - c1_ - cmu_) * c_ + c1_ * (pc_ * pc_.transpose() + hsig_correction * c_) + cmu_ * rank_mu;
        sigma_ *= std::exp((cs_ / damps_) * (ps_norm / chi_n_ - 1.0));

        // Eigen decomposition of the (symmetrised) covariance: n = 15, so every generation.
        c_ = 0.5 * (c_ + c_.transpose());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c_);
        b_ = eig.eigenvectors();
        d_ = eig.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
    }

    const Eigen::VectorXd& mean() const { return mean_; }
    double sigma() const { return sigma_; }
    std::size_t lambda() const { return lambda_; }
    std::size_t mu() const { return mu_; }
    // Square root of the largest and smallest eigenvalue of C (the spread of the search).
    double axis_ratio() const { return d_.maxCoeff() / d_.minCoeff(); }

private:
    double normal() {
        // Box-Muller on two uniforms of our RNG; u1 in (0, 1] keeps the log finite.
        const double u1 = 1.0 - static_cast<double>(rng_.uniform());
        const double u2 = static_cast<double>(rng_.uniform());
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

    std::size_t n_, lambda_, mu_ = 0;
    Eigen::VectorXd mean_;
    double sigma_;
    Random rng_;
    Eigen::VectorXd weights_;
    double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chi_n_ = 0;
    Eigen::VectorXd pc_, ps_, d_;
    Eigen::MatrixXd b_, c_;
    std::vector<Eigen::VectorXd> samples_;
    std::uint64_t generation_ = 0;
};

}  // namespace swarmbot::evolution
