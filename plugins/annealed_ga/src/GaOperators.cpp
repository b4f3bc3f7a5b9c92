#include <rbpf/annealed_ga/GaOperators.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::annealed_ga {

Classes classify(const std::vector<double>& w, double n_eff, double k_high, double c_low) {
    const std::size_t n = w.size();
    Classes c;
    c.of.assign(n, filter::WeightClass::Medium);
    if (n == 0) return c;
    const double nd = static_cast<double>(n);
    // E18 in units of the uniform weight 1/N; E17 gives sigma_w = sqrt(N/N_eff - 1) / N.
    const double c_high = 1.0 + k_high * std::sqrt(std::max(0.0, nd / n_eff - 1.0));
    const std::size_t best =
        static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
    for (std::size_t i = 0; i < n; ++i) {
        const double nw = nd * w[i];
        if (i == best || nw >= c_high)
            c.of[i] = filter::WeightClass::High;
        else if (nw < c_low)
            c.of[i] = filter::WeightClass::Low;
    }
    for (std::size_t i = 0; i < n; ++i) {
        switch (c.of[i]) {
            case filter::WeightClass::High:
                c.high.push_back(i);
                break;
            case filter::WeightClass::Low:
                c.low.push_back(i);
                break;
            default:
                c.medium.push_back(i);
                break;
        }
    }
    return c;
}

double crossoverRate(double f_prime, double f_max, double f_avg, double k1, double k3) {
    // E19.
    if (f_prime < f_avg) return std::clamp(k3, 0.0, 1.0);
    const double span = f_max - f_avg;
    if (!(span > 0.0)) return 0.0;
    return std::clamp(k1 * (f_max - f_prime) / span, 0.0, 1.0);
}

double mutationRate(double f, double f_max, double f_avg, double k2, double k4, double floor) {
    // E20, with the Srinivas-Patnaik floor.
    double pm = k4;
    if (f >= f_avg) {
        const double span = f_max - f_avg;
        pm = span > 0.0 ? k2 * (f_max - f) / span : 0.0;
    }
    return std::clamp(std::max(pm, floor), 0.0, 1.0);
}

Pose2 crossover(const Pose2& x_low, const Pose2& x_high, double lambda) {
    // E23: never average raw angles; interpolate along the shortest arc.
    return interpolate(x_low, x_high, lambda);
}

Pose2 perturb(const Pose2& x, const Eigen::Vector3d& e) {
    return {x.x + e(0), x.y + e(1), wrapAngle(x.theta + e(2))};
}

double logAcceptance(double log_tau, double log_tau_star, double p, double p_star) {
    // E30: min(1, tau(x*) p(x*) / (tau(x) p(x))).
    if (!(p_star > 0.0) || !std::isfinite(log_tau_star))
        return -std::numeric_limits<double>::infinity();
    if (!std::isfinite(log_tau) || !(p > 0.0)) return 0.0;
    return std::min(0.0, log_tau_star + std::log(p_star) - log_tau - std::log(p));
}

SweepResult moveSweep(std::vector<Pose2>& xs, std::vector<double>& log_tau,
                      const std::vector<PoseGaussian>& mutation,
                      const std::function<double(std::size_t, const Pose2&)>& log_target,
                      const MoveSweepParams& prm, filter::Random& rng) {
    const std::size_t n = xs.size();
    SweepResult r;
    r.moved.assign(n, SweepResult::kNone);
    if (n == 0) return r;
    const auto stats = [&](std::size_t skip, double& f_max, double& f_avg) {
        f_max = -std::numeric_limits<double>::infinity();
        double f_sum = 0.0;
        std::size_t finite = 0;
        for (std::size_t j = 0; j < n; ++j)
            if (j != skip && std::isfinite(log_tau[j])) {
                f_max = std::max(f_max, log_tau[j]);
                f_sum += log_tau[j];
                ++finite;
            }
        f_avg = finite ? f_sum / static_cast<double>(finite) : 0.0;
        return finite > 0 && f_max - f_avg >= prm.epsilon;
    };
    double f_max = 0.0, f_avg = 0.0;
    if (!stats(n, f_max, f_avg)) {
        r.skipped = true;
        return r;
    }
    // The rates of particle i use f_max, f_avg of the *other* particles (their current values):
    // they do not depend on x_i, so each update below is an exact MH kernel for tau_i (E30).
    const auto fit = [&](double f) { return std::isfinite(f) ? f : f_avg - 1.0; };
    const auto pc = [&](double f_prime) {
        return std::max(prm.rate_floor, crossoverRate(f_prime, f_max, f_avg, prm.k1, prm.k3));
    };
    const auto pm = [&](double f) {
        return mutationRate(f, f_max, f_avg, prm.k2, prm.k4, prm.rate_floor);
    };
    const auto accept = [&](double log_a) {
        return log_a >= 0.0 || rng.uniform() < std::exp(log_a);
    };

    for (std::size_t i = 0; i < n; ++i) {
        if (n < 2 || !stats(i, f_max, f_avg)) continue;
        if (n >= 3) {
            // E28: B != C != i, drawn independently of x_i.
            std::size_t b = rng.below(n - 1);
            if (b >= i) ++b;
            std::size_t c = rng.below(n - 2);
            for (std::size_t skip : {std::min(i, b), std::max(i, b)})
                if (c >= skip) ++c;
            const double f_bc = std::max(fit(log_tau[b]), fit(log_tau[c]));
            const double p_x = pc(std::max(fit(log_tau[i]), f_bc));
            if (rng.uniform() < p_x) {
                const double g = prm.gamma_random ? rng.uniform(0.5, 1.0) : prm.gamma;
                const Pose2 d = {xs[b].x - xs[c].x, xs[b].y - xs[c].y,
                                 wrapAngle(xs[b].theta - xs[c].theta)};
                const Pose2 star = {
                    xs[i].x + g * d.x + prm.jitter * rng.normal(),
                    xs[i].y + g * d.y + prm.jitter * rng.normal(),
                    wrapAngle(xs[i].theta + g * d.theta + prm.jitter * rng.normal())};
                const double lt_star = log_target(i, star);
                const double p_star = pc(std::max(fit(lt_star), f_bc));
                ++r.de_proposals;
                if (accept(logAcceptance(log_tau[i], lt_star, p_x, p_star))) {
                    xs[i] = star;
                    log_tau[i] = lt_star;
                    ++r.de_accepts;
                    r.moved[i] = SweepResult::kDe;
                }
            }
        }
        if (i < mutation.size() && mutation[i].valid()) {
            // E25 as a symmetric random walk, then E30.
            const double p_x = pm(fit(log_tau[i]));
            if (rng.uniform() < p_x) {
                const Pose2 star = perturb(xs[i], mutation[i].sampleOffset(rng));
                const double lt_star = log_target(i, star);
                const double p_star = pm(fit(lt_star));
                ++r.mutation_proposals;
                if (accept(logAcceptance(log_tau[i], lt_star, p_x, p_star))) {
                    xs[i] = star;
                    log_tau[i] = lt_star;
                    ++r.mutation_accepts;
                    r.moved[i] = SweepResult::kMutation;
                }
            }
        }
    }
    return r;
}

}  // namespace rbpf::annealed_ga
