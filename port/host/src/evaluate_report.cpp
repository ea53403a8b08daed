// The evaluation's table, CSV and per-fold series (evaluate.hpp).
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "incontact/host/evaluate.hpp"
#include "incontact/host/format.hpp"

namespace incontact::host {

namespace {

// Shortest text that reads back to the same double; "nan" for NaN.
void put(std::string& line, double v) {
  if (std::isnan(v)) {
    line += "nan";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
}

std::string file_name(const std::string& name) { return std::filesystem::path(name).filename().string(); }

// "  1.234" or "      -" for NaN, in a column of `width`.
std::string cell(double v, int width, int decimals) {
  return std::isnan(v) ? format("%*s", width, "-") : format("%*.*f", width, decimals, v);
}

}  // namespace

std::vector<std::pair<const char*, double>> figures(const FoldMetrics& m) {
  return {{"states", m.states},
          {"steps", m.steps},
          {"order_regression", m.order_regression},
          {"lost_track", m.lost_track},
          {"measured_entry", m.measured_entry},
          {"believed_entry", m.believed_entry},
          {"entry_error", m.entry_error},
          {"measured_exit", m.measured_exit},
          {"believed_exit", m.believed_exit},
          {"exit_error", m.exit_error},
          {"position_rmse", m.position_rmse},
          {"orientation_rmse", m.orientation_rmse},
          {"force_rmse", m.force_rmse},
          {"elapsed_rmse", m.elapsed_rmse},
          {"normalised_rmse", m.normalised_rmse},
          {"state_mean_rmse", m.state_mean_rmse},
          {"peak_command", m.peak_command},
          {"peak_training", m.peak_training},
          {"peak_free_command", m.peak_free_command},
          {"peak_free_training", m.peak_free_training}};
}

std::vector<double> mean_figures(const EvaluateResult& r) {
  std::vector<double> sum(figures(FoldMetrics{}).size(), 0.0);
  std::vector<int> count(sum.size(), 0);
  for (const Fold& f : r.folds) {
    const auto values = figures(f.metrics);
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (std::isnan(values[k].second)) continue;
      sum[k] += values[k].second;
      ++count[k];
    }
  }
  for (std::size_t k = 0; k < sum.size(); ++k) {
    sum[k] = count[k] ? sum[k] / count[k] : std::numeric_limits<double>::quiet_NaN();
  }
  return sum;
}

std::string evaluation_csv(const EvaluateResult& r) {
  std::string out = "fold,demo";
  for (const auto& f : figures(FoldMetrics{})) out += std::string(",") + f.first;
  out += '\n';
  for (std::size_t k = 0; k < r.folds.size(); ++k) {
    out += std::to_string(k + 1) + ',' + file_name(r.folds[k].held_out);
    for (const auto& f : figures(r.folds[k].metrics)) {
      out += ',';
      put(out, f.second);
    }
    out += '\n';
  }
  out += "mean,";
  for (double v : mean_figures(r)) {
    out += ',';
    put(out, v);
  }
  out += '\n';
  return out;
}

std::string evaluation_table(const EvaluateResult& r) {
  std::string out = format("%-4s %-16s %3s %5s %5s %7s %7s %7s %7s %7s %8s %8s %8s %6s %6s\n", "fold", "held out",
                           "N", "order", "lost", "entry", "exit", "x* m", "q* deg", "f* N", "elapsed", "normal.",
                           "states", "peak", "free");
  const auto line = [&out](const std::string& fold, const std::string& name, const std::vector<double>& v,
                           double peak_ratio, double free_ratio) {
    // v in figures() order: 0 states, 2 order, 3 lost, 6 entry error, 9 exit error, 10..15 RMSEs
    out += format("%-4s %-16.16s %3s %5s %5s %s %s %s %s %s %s %s %s %s %s\n", fold.c_str(), name.c_str(),
                  cell(v[0], 3, 0).c_str(), cell(v[2], 5, 0).c_str(), cell(v[3], 5, 0).c_str(),
                  cell(v[6], 7, 2).c_str(), cell(v[9], 7, 2).c_str(), cell(v[10], 7, 4).c_str(),
                  cell(v[11], 7, 2).c_str(), cell(v[12], 7, 2).c_str(), cell(v[13], 8, 2).c_str(),
                  cell(v[14], 8, 2).c_str(), cell(v[15], 8, 2).c_str(), cell(peak_ratio, 6, 2).c_str(),
                  cell(free_ratio, 6, 2).c_str());
  };
  double ratio = 0, free_ratio = 0;
  int below_normalised = 0, within_state_means = 0, in_order = 0, entry = 0, exit = 0, peak = 0, free = 0;
  for (std::size_t k = 0; k < r.folds.size(); ++k) {
    const FoldMetrics& m = r.folds[k].metrics;
    std::vector<double> v;
    for (const auto& f : figures(m)) v.push_back(f.second);
    const double free_k = m.peak_free_command / m.peak_free_training;
    line(std::to_string(k + 1), file_name(r.folds[k].held_out), v, m.peak_command / m.peak_training, free_k);
    ratio += m.peak_command / m.peak_training;
    free_ratio += free_k;
    free += m.peak_free_command <= m.peak_free_training;
    below_normalised += m.force_rmse < m.normalised_rmse;
    within_state_means += m.force_rmse <= m.state_mean_rmse;
    in_order += m.order_regression == 0;
    entry += std::fabs(m.entry_error) <= 0.5;  // NaN: not within
    exit += std::fabs(m.exit_error) <= 0.5;
    peak += m.peak_command <= 1.2 * m.peak_training;
  }
  const int n = static_cast<int>(r.folds.size());
  line("mean", "", mean_figures(r), ratio / n, free_ratio / n);
  out += format(
      "entry, exit: believed - measured contact (s); RMSE against the held-out demonstration; baselines: the\n"
      "training demonstrations' mean f at the same elapsed time, at the same normalised time, and the\n"
      "belief-weighted state means; peak: max |f*| / the training demonstrations' max |f|; free: the same\n"
      "where the measurement and the belief say free space / their max |f| in free space\n"
      "folds with f* below the normalised-time baseline %d/%d, no worse than the state means %d/%d, belief in\n"
      "order %d/%d, contact entry within 0.5 s %d/%d, exit %d/%d, peak |f*| <= 1.2x %d/%d, free-space |f*|\n"
      "within the demonstrations' %d/%d\n",
      below_normalised, n, within_state_means, n, in_order, n, entry, n, exit, n, peak, n, free, n);
  return out;
}

std::string fold_trace_csv(const Fold& fold) {
  const FoldTrace& t = fold.trace;
  const std::size_t steps = t.time.size();
  const std::size_t n = steps ? t.belief.size() / steps : 0;
  std::string out = "t";
  for (const char* series : {"", "command_", "elapsed_", "normalised_", "states_"}) {
    for (const char* axis : {"fx", "fy", "fz"}) out += std::string(",") + series + axis;
  }
  for (std::size_t i = 1; i <= n; ++i) out += ",h_" + std::to_string(i);
  out += ",contact_belief\n";
  for (std::size_t k = 0; k < steps; ++k) {
    put(out, t.time[k]);
    for (const std::vector<double>* series : {&t.measured, &t.command, &t.elapsed, &t.normalised, &t.state_mean}) {
      for (int a = 0; a < 3; ++a) {
        out += ',';
        put(out, (*series)[3 * k + a]);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      out += ',';
      put(out, t.belief[n * k + i]);
    }
    out += ',';
    put(out, t.contact_belief[k]);
    out += '\n';
  }
  return out;
}

}  // namespace incontact::host
