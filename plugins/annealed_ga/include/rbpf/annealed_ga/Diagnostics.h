#pragma once
// The figures annealed-ga reports about each step (filter::StepStats::diagnostics): names as
// report.json and rbpf-studio show them.

namespace rbpf::annealed_ga::diag {

/// Event: a genetic resampling round happened (E17-E30).
inline constexpr char kGaRound[] = "ga_round";
/// Counts: the E18 weight classes of the round's particles.
inline constexpr char kClassHigh[] = "class_high";
inline constexpr char kClassMedium[] = "class_medium";
inline constexpr char kClassLow[] = "class_low";
/// Counts: children made by crossover (mode P) or accepted DE moves (mode S), and mutations.
inline constexpr char kCrossovers[] = "crossovers";
inline constexpr char kMutations[] = "mutations";
/// Counts: Metropolis-Hastings proposals and acceptances of mode S's move sweep.
inline constexpr char kMhProposals[] = "mh_proposals";
inline constexpr char kMhAccepts[] = "mh_accepts";
/// Means over the particles: the motion model's share in the proposal (E9) and the scan
/// match's quality in [0, 1].
inline constexpr char kAlphaMean[] = "alpha_mean";
inline constexpr char kMatchQualityMean[] = "match_quality_mean";

}  // namespace rbpf::annealed_ga::diag
