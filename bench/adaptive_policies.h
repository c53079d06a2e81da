// adaptive_compare --policies: what each VEGAS+ policy buys. For every cell of the table
// (integrand × d × N) and seed, VEGAS+ runs with the policy and without it — interleaved, the
// same seeds — and the table compares the two: median |error| without ÷ with (> 1: the policy
// buys accuracy), coverage, and the time ratio. Only the cells where some run's estimate
// changed count for the ratios; a policy that changes nothing on the table shows "0 cells".
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "adaptive_runs.h"
#include "genz.h"
#include "mc/adaptive/vegas.h"

namespace ruleta::bench {

struct Policy {
  const char* name;
  const char* without;                // what the run without it changes
  void (*with)(mc::VegasOptions&);    // the run with it (nullptr: the options as given)
  void (*remove)(mc::VegasOptions&);  // the run without it
};

inline const std::vector<Policy>& vegas_policies() {
  static const std::vector<Policy> p = {
      {"coarsen", "redistribution_gain = 0", nullptr,
       [](mc::VegasOptions& o) { o.redistribution_gain = 0.0; }},
      {"hold", "hold_gain = 0", nullptr, [](mc::VegasOptions& o) { o.hold_gain = 0.0; }},
      {"lattice_samples", "lattice_samples = false", nullptr,
       [](mc::VegasOptions& o) { o.lattice_samples = false; }},
      {"warmups", "warmup = 1", nullptr, [](mc::VegasOptions& o) { o.warmup = 1; }},
      {"antithetic", "antithetic = false", nullptr,
       [](mc::VegasOptions& o) { o.antithetic = false; }},
      {"weighting", "weighting = inverse_variance", nullptr,
       [](mc::VegasOptions& o) { o.weighting = mc::IterationWeighting::inverse_variance; }},
      {"fallback", "fallback = false", nullptr, [](mc::VegasOptions& o) { o.fallback = false; }},
      {"defensive", "defensive = 0 (with it: 0.1)", [](mc::VegasOptions& o) { o.defensive = 0.1; },
       [](mc::VegasOptions& o) { o.defensive = 0.0; }},
  };
  return p;
}

struct PolicyCell {
  std::string integrand;
  std::size_t dim;
  std::uint64_t n;
  Summary with, without;
  int changed = 0;        // runs whose estimate differs
  double time_ratio = 0;  // median time without ÷ with
};

// Runs every policy named in `names` (all when empty) on the cells; prints the summary table to
// stdout and, when `detail` is given, every changed cell to it.
inline void compare_policies(const std::vector<std::string>& names,
                             const std::vector<TestFamily>& families,
                             const std::vector<std::size_t>& dims,
                             const std::vector<std::uint64_t>& budgets, int seeds,
                             std::uint64_t first_seed, const mc::VegasOptions& base,
                             std::FILE* detail) {
  std::vector<Policy> chosen;
  for (const Policy& p : vegas_policies())
    if (names.empty() || std::find(names.begin(), names.end(), p.name) != names.end())
      chosen.push_back(p);
  std::vector<std::vector<PolicyCell>> cells(chosen.size());
  for (TestFamily fam : families)
    for (std::size_t d : dims) {
      const TestFunction f(fam, d);
      for (std::uint64_t n : budgets) {
        // Runs with the options as given are shared by the policies whose `with` is nullptr.
        std::vector<Run> base_runs;
        std::vector<std::vector<Run>> with(chosen.size()), without(chosen.size());
        for (int s = 0; s < seeds; ++s) {
          const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(s);
          base_runs.push_back(run_vegas(f, n, seed, base));
          for (std::size_t i = 0; i < chosen.size(); ++i) {
            mc::VegasOptions on = base, off = base;
            if (chosen[i].with) chosen[i].with(on), chosen[i].with(off);
            chosen[i].remove(off);
            with[i].push_back(chosen[i].with ? run_vegas(f, n, seed, on) : base_runs.back());
            without[i].push_back(run_vegas(f, n, seed, off));
          }
        }
        for (std::size_t i = 0; i < chosen.size(); ++i) {
          PolicyCell c{f.name(), d, n, summarise(with[i]), summarise(without[i])};
          std::vector<double> times;
          for (int s = 0; s < seeds; ++s) {
            c.changed +=
                with[i][s].error != without[i][s].error || with[i][s].sigma != without[i][s].sigma;
            times.push_back(without[i][s].seconds / with[i][s].seconds);
          }
          c.time_ratio = median(times);
          cells[i].push_back(c);
        }
        std::fprintf(stderr, "policies: %s d=%zu N=%.0e done\n", f.name().c_str(), d,
                     static_cast<double>(n));
      }
    }
  // The summary goes to stdout and `detail`, the changed cells after it to `detail`.
  print_to(detail,
           "| policy | without it | cells changed | median error without ÷ with: geometric mean "
           "over changed cells | "
           "largest (cell) | smallest (cell) | cells > 1.1 / < 0.9 | coverage with / without | "
           "cells < 90 %% with / "
           "without | time without ÷ with |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::string rows =
      "\n| policy | integrand | d | N | error with | error without | without ÷ with | cov with | "
      "cov without | runs changed |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    int changed = 0, better = 0, worse = 0, below_with = 0, below_without = 0;
    int kept_with = 0, covered_with = 0, kept_without = 0, covered_without = 0;
    double log_sum = 0, best = 0, worst = 1e300;
    std::string best_cell = "–", worst_cell = "–";
    std::vector<double> times;
    for (const PolicyCell& c : cells[i]) {
      kept_with += c.with.kept, covered_with += c.with.covered;
      kept_without += c.without.kept, covered_without += c.without.covered;
      below_with += c.with.kept > 0 && c.with.coverage < 0.9;
      below_without += c.without.kept > 0 && c.without.coverage < 0.9;
      times.push_back(c.time_ratio);
      if (c.changed == 0) continue;
      ++changed;
      const double r = c.without.median_error / c.with.median_error;
      log_sum += std::log(r);
      better += r > 1.1, worse += r < 0.9;
      char name[96];
      std::snprintf(name, sizeof name, "%s d=%zu N=%.0e", c.integrand.c_str(), c.dim,
                    static_cast<double>(c.n));
      if (r > best) best = r, best_cell = name;
      if (r < worst) worst = r, worst_cell = name;
      char row[256];
      std::snprintf(
          row, sizeof row, "| %s | %s | %zu | %.0e | %.3e | %.3e | %.2f | %.2f | %.2f | %d |\n",
          chosen[i].name, c.integrand.c_str(), c.dim, static_cast<double>(c.n), c.with.median_error,
          c.without.median_error, r, c.with.coverage, c.without.coverage, c.changed);
      rows += row;
    }
    const auto ratio = [](int a, int b) {
      return b > 0 ? static_cast<double>(a) / b : std::nan("");
    };
    print_to(detail,
             "| %s | %s | %d of %zu | %.2f | %.2f (%s) | %.2f (%s) | %d / %d | %.3f / %.3f | %d / "
             "%d | %.2f |\n",
             chosen[i].name, chosen[i].without, changed, cells[i].size(),
             changed ? std::exp(log_sum / changed) : 1.0, changed ? best : 1.0, best_cell.c_str(),
             changed ? worst : 1.0, worst_cell.c_str(), better, worse,
             ratio(covered_with, kept_with), ratio(covered_without, kept_without), below_with,
             below_without, median(times));
    std::fflush(stdout);
  }
  if (detail) std::fputs(rows.c_str(), detail);
}

}  // namespace ruleta::bench
