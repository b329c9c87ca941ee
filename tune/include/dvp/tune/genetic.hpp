#pragma once
// A real-coded genetic algorithm with dynamic niche sharing (the paper's reference
// [10]: Miller and Shaw, "Genetic Algorithms with Dynamic Niche Sharing for Multimodal
// Function Optimization", 1996), which IV.B.3 proposes for the multimodal weight
// landscape. Each generation:
//   1. rank the population by objective; linear-ranking fitness (best = 1);
//   2. dynamic peak identification [10]: in rank order, an individual farther than the
//      niche radius from every peak found so far becomes a peak, up to `niches` peaks;
//   3. niche counts [10]: an individual within the radius of a peak belongs to that
//      peak's dynamic niche and its count is the niche's size; any other individual
//      gets the standard sharing count sum_j sh(d_ij), sh(d) = 1 - (d / radius)^alpha;
//      shared fitness = fitness / count;
//   4. the best of each of the first `elites` niches survives unchanged; the rest are
//      children of binary-tournament parents (on shared fitness): BLX-alpha crossover,
//      then Gaussian mutation of each gene with probability 1/n.
// Distances are Euclidean in the unit cube divided by sqrt(n) (0..1 whatever n).
#include "dvp/tune/search.hpp"

namespace dvp::tune {

struct GeneticOptions {
  std::size_t population = 16;
  double crossover = 0.9;       // probability that a child is a crossover of its parents
  double blend = 0.5;           // BLX-alpha's alpha
  double mutation_sigma = 0.1;  // in unit-cube coordinates
  double niche_radius = 0.15;   // sigma_share, normalised distance
  double sharing_alpha = 1.0;
  std::size_t niches = 4;  // q, the most dynamic peaks
  std::size_t elites = 2;  // niche peaks copied into the next generation
};

SearchResult genetic(const BatchObjective& objective, const SearchOptions& search,
                     const GeneticOptions& options = {});

// Step 2-3 on their own (for tests): the shared fitness of a population already sorted
// best first.
std::vector<double> shared_fitness(const std::vector<Point>& ranked, const GeneticOptions& options,
                                   std::vector<std::size_t>* peaks = nullptr);

}  // namespace dvp::tune
