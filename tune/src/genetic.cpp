#include "dvp/tune/genetic.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dvp/tune/random.hpp"

namespace dvp::tune {

namespace {

double distance(const Point& a, const Point& b) {
  return (a - b).norm() / std::sqrt(static_cast<double>(std::max<Eigen::Index>(a.size(), 1)));
}

}  // namespace

std::vector<double> shared_fitness(const std::vector<Point>& ranked, const GeneticOptions& options,
                                   std::vector<std::size_t>* peaks_out) {
  const std::size_t p = ranked.size();
  std::vector<double> fitness(p);
  for (std::size_t i = 0; i < p; ++i)
    fitness[i] = static_cast<double>(p - i) / static_cast<double>(p);
  // [10] dynamic peak identification, best first.
  std::vector<std::size_t> peaks;
  std::vector<long> niche_of(p, -1);
  for (std::size_t i = 0; i < p; ++i) {
    long found = -1;
    for (std::size_t k = 0; k < peaks.size(); ++k) {
      if (distance(ranked[i], ranked[peaks[k]]) < options.niche_radius) {
        found = static_cast<long>(k);
        break;
      }
    }
    if (found < 0 && peaks.size() < options.niches) {
      peaks.push_back(i);
      found = static_cast<long>(peaks.size() - 1);
    }
    niche_of[i] = found;
  }
  std::vector<double> size(peaks.size(), 0.0);
  for (long k : niche_of) {
    if (k >= 0) size[static_cast<std::size_t>(k)] += 1.0;
  }
  std::vector<double> shared(p);
  for (std::size_t i = 0; i < p; ++i) {
    double count = 0.0;
    if (niche_of[i] >= 0) {
      count = size[static_cast<std::size_t>(niche_of[i])];
    } else {
      for (std::size_t j = 0; j < p; ++j) {
        const double d = distance(ranked[i], ranked[j]);
        if (d < options.niche_radius)
          count += 1.0 - std::pow(d / options.niche_radius, options.sharing_alpha);
      }
    }
    shared[i] = fitness[i] / std::max(count, 1.0);
  }
  if (peaks_out) *peaks_out = peaks;
  return shared;
}

SearchResult genetic(const BatchObjective& objective, const SearchOptions& search,
                     const GeneticOptions& options) {
  History history(search, objective);
  Rng rng(search.seed);
  const auto n = search.start.size();
  const std::size_t p = std::max<std::size_t>(options.population, 2);
  // Generation 0: the start point and uniform draws.
  std::vector<Point> population{clamp_unit(search.start)};
  while (population.size() < p) {
    Point x(n);
    for (Eigen::Index d = 0; d < n; ++d) x[d] = rng.uniform();
    population.push_back(x);
  }
  std::vector<double> values = history.evaluate(population);
  population.resize(values.size());
  while (history.left() > 0 && !population.empty()) {
    std::vector<std::size_t> order(population.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<Point> ranked;
    for (auto i : order) ranked.push_back(population[i]);
    std::vector<std::size_t> peaks;
    const std::vector<double> shared = shared_fitness(ranked, options, &peaks);
    auto tournament = [&]() -> const Point& {
      const auto a = rng.below(ranked.size()), b = rng.below(ranked.size());
      return shared[a] >= shared[b] ? ranked[a] : ranked[b];
    };
    std::vector<Point> next;
    std::vector<double> next_values;
    for (std::size_t k = 0; k < peaks.size() && k < options.elites; ++k) {
      next.push_back(ranked[peaks[k]]);
      next_values.push_back(values[order[peaks[k]]]);
    }
    std::vector<Point> children;
    while (next.size() + children.size() < p) {
      const Point& a = tournament();
      const Point& b = tournament();
      Point child = a;
      if (rng.uniform() < options.crossover) {
        for (Eigen::Index d = 0; d < n; ++d) {
          const double lo = std::min(a[d], b[d]), hi = std::max(a[d], b[d]);
          const double span = hi - lo;
          child[d] = lo - options.blend * span + rng.uniform() * (1.0 + 2.0 * options.blend) * span;
        }
      }
      for (Eigen::Index d = 0; d < n; ++d) {
        if (rng.uniform() < 1.0 / static_cast<double>(n))
          child[d] += options.mutation_sigma * rng.normal();
      }
      children.push_back(clamp_unit(child));
    }
    const std::vector<double> child_values = history.evaluate(children);
    children.resize(child_values.size());
    for (std::size_t i = 0; i < children.size(); ++i) {
      next.push_back(children[i]);
      next_values.push_back(child_values[i]);
    }
    population = std::move(next);
    values = std::move(next_values);
    if (child_values.empty()) break;
  }
  return history.result();
}

}  // namespace dvp::tune
