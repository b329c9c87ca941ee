#include "dvp/tune/cmaes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "dvp/tune/random.hpp"

namespace dvp::tune {

Point reflect_unit(Point x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double v = std::fmod(std::abs(x[i]), 2.0);  // period 2: 0..1 up, 1..2 back down
    x[i] = v > 1.0 ? 2.0 - v : v;
  }
  return x;
}

namespace {

// The recombination weights of the `mu` best of `lambda` samples and the learning
// rates in `nd` dimensions.
struct Rates {
  std::size_t mu = 0;
  Eigen::VectorXd w;
  double mueff = 0.0;
  double cs = 0.0, ds = 0.0, cc = 0.0, c1 = 0.0, cmu = 0.0, chi_n = 0.0;
};

Rates rates_for(std::size_t lambda, double nd) {
  Rates r;
  r.mu = lambda / 2;
  // Recombination weights (tutorial eq. 49, positive part).
  r.w = Eigen::VectorXd(static_cast<Eigen::Index>(r.mu));
  for (std::size_t i = 0; i < r.mu; ++i) {
    r.w[static_cast<Eigen::Index>(i)] =
        std::log((static_cast<double>(lambda) + 1.0) / 2.0) - std::log(i + 1.0);
  }
  r.w /= r.w.sum();
  r.mueff = 1.0 / r.w.squaredNorm();
  const double mueff = r.mueff;
  // Step-size control and covariance learning rates (tutorial Table 1).
  r.cs = (mueff + 2.0) / (nd + mueff + 5.0);
  r.ds = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff - 1.0) / (nd + 1.0)) - 1.0) + r.cs;
  r.cc = (4.0 + mueff / nd) / (nd + 4.0 + 2.0 * mueff / nd);
  r.c1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mueff);
  r.cmu =
      std::min(1.0 - r.c1, 2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nd + 2.0) * (nd + 2.0) + mueff));
  r.chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
  return r;
}

}  // namespace

SearchResult cmaes(const BatchObjective& objective, const SearchOptions& search,
                   const CmaesOptions& options) {
  History history(search, objective);
  Rng rng(search.seed);
  const Eigen::Index n = search.start.size();
  const double nd = static_cast<double>(n);
  const std::size_t lambda = options.population > 0
                                 ? options.population
                                 : 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(nd)));
  const auto [mu, w, mueff, cs, ds, cc, c1, cmu, chi_n] = rates_for(lambda, nd);

  Point mean = clamp_unit(search.start);
  double sigma = options.sigma;
  Eigen::VectorXd ps = Eigen::VectorXd::Zero(n), pc = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd C = Eigen::MatrixXd::Identity(n, n), B = C, C_inv_sqrt = C;
  Eigen::VectorXd D = Eigen::VectorXd::Ones(n);
  std::size_t generation = 0;
  bool first = true;
  while (history.left() > 0) {
    std::vector<Point> batch;
    if (first) batch.push_back(mean);
    std::vector<Point> samples;
    for (std::size_t k = 0; k < lambda; ++k) {
      Eigen::VectorXd z(n);
      for (Eigen::Index i = 0; i < n; ++i) z[i] = rng.normal();
      samples.push_back(reflect_unit(mean + sigma * (B * D.asDiagonal() * z)));
      batch.push_back(samples.back());
    }
    std::vector<double> values = history.evaluate(batch);
    if (first)
      values.erase(values.begin(),
                   values.begin() + std::min<std::ptrdiff_t>(1, std::ssize(values)));
    first = false;
    if (values.size() < lambda) break;  // the budget ran out inside this generation
    std::vector<std::size_t> order(lambda);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    const Point old_mean = mean;
    mean.setZero();
    for (std::size_t i = 0; i < mu; ++i)
      mean += w[static_cast<Eigen::Index>(i)] * samples[order[i]];
    const Eigen::VectorXd y_w = (mean - old_mean) / sigma;
    ps = (1.0 - cs) * ps + std::sqrt(cs * (2.0 - cs) * mueff) * (C_inv_sqrt * y_w);
    ++generation;
    const double ps_norm = ps.norm();
    const double h_sigma_bound =
        (1.4 + 2.0 / (nd + 1.0)) * chi_n *
        std::sqrt(1.0 - std::pow(1.0 - cs, 2.0 * static_cast<double>(generation)));
    const double h_sigma = ps_norm < h_sigma_bound ? 1.0 : 0.0;
    pc = (1.0 - cc) * pc + h_sigma * std::sqrt(cc * (2.0 - cc) * mueff) * y_w;
    Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < mu; ++i) {
      const Eigen::VectorXd y = (samples[order[i]] - old_mean) / sigma;
      rank_mu += w[static_cast<Eigen::Index>(i)] * y * y.transpose();
    }
    const double delta_h = (1.0 - h_sigma) * cc * (2.0 - cc);
    C = (1.0 - c1 - cmu) * C + c1 * (pc * pc.transpose() + delta_h * C) + cmu * rank_mu;
    sigma *= std::exp((cs / ds) * (ps_norm / chi_n - 1.0));
    sigma = std::min(sigma, 1.0);  // the cube is 1 wide
    // C = B D^2 B^T.
    C = (C + C.transpose()) / 2.0;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
    B = eig.eigenvectors();
    D = eig.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
    C_inv_sqrt = B * D.cwiseInverse().asDiagonal() * B.transpose();
  }
  return history.result();
}

}  // namespace dvp::tune
