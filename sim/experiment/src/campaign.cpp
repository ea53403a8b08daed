#include "incontact/experiment/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "incontact/experiment/fri_faults.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/host/format.hpp"

namespace incontact::experiment {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The largest |f| over the demonstrations in `demos`.
bool demonstrated_peak(const std::string& demos, double& peak, std::string& error) {
  peak = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(demos, ec)) {
    if (entry.path().extension() != ".csv") continue;
    host::CsvTable t;
    if (!host::read_numeric_csv(entry.path().string(), t, error)) return false;
    int fx = -1;
    for (std::size_t c = 0; c < t.header.size(); ++c)
      if (t.header[c] == "fx") fx = static_cast<int>(c);
    if (fx < 0 || fx + 2 >= static_cast<int>(t.header.size())) {
      error = entry.path().string() + ": no fx, fy, fz columns";
      return false;
    }
    for (const auto& row : t.rows) {
      const double f = std::sqrt(row[fx] * row[fx] + row[fx + 1] * row[fx + 1] + row[fx + 2] * row[fx + 2]);
      peak = std::max(peak, f);
    }
  }
  if (ec) {
    error = demos + ": " + ec.message();
    return false;
  }
  return true;
}

bool read_table(const std::string& path, long seed, double demo_peak, std::vector<CampaignRow>& rows,
                std::string& error) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line) || line.rfind("condition,variant,position_m", 0) != 0) {
    error = path + ":1: not an experiment table.csv";
    return false;
  }
  int number = 1;
  while (std::getline(f, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> c = split(line);
    if (c.size() < 10) {
      error = path + ":" + std::to_string(number) + ": " + std::to_string(c.size()) + " fields, expected 13";
      return false;
    }
    CampaignRow r;
    r.seed = seed;
    r.condition = c[0];
    r.variant = c[1];
    double v[5];
    const int fields[5] = {2, 3, 4, 7, 8};
    for (int k = 0; k < 5; ++k) {
      const std::string& cell = c[static_cast<std::size_t>(fields[k])];
      char* end = nullptr;
      v[k] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') {
        error = path + ":" + std::to_string(number) + ": field " + std::to_string(fields[k] + 1) + ": '" + cell +
                "' is not a number";
        return false;
      }
    }
    r.position = v[0], r.orientation = v[1], r.force = v[2], r.peak_push = v[3], r.extreme = v[4];
    r.success = c[5] == "1";
    r.completed = c[6] == "1";
    r.lost_track_ticks = std::atoi(c[9].c_str());
    r.demo_peak = demo_peak;
    rows.push_back(r);
  }
  return true;
}

// exp/faults.csv (write_faults_csv): the columns read by name.
bool read_faults(const std::string& path, long seed, std::vector<FaultRow>& rows, std::string& error) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line) || line.rfind("condition,variant,faults,verdict", 0) != 0) {
    error = path + ":1: not an experiment faults.csv";
    return false;
  }
  const std::vector<std::string> header = split(line);
  const auto at = [&header](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t success = at("success"), sim_failed = at("sim_failed"), peak = at("peak_force_n"),
                    demo_peak = at("demo_peak_n"), starts = at("fri_starts"), fallbacks = at("fallbacks"),
                    losses = at("link_losses");
  for (int number = 2; std::getline(f, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> c = split(line);
    if (c.size() != header.size()) {
      error = path + ":" + std::to_string(number) + ": " + std::to_string(c.size()) + " fields, expected " +
              std::to_string(header.size());
      return false;
    }
    FaultRow r;
    r.seed = seed;
    r.condition = c[0], r.variant = c[1], r.profile = c[2], r.verdict = c[3];
    if (r.verdict != "done" && r.verdict != "held" && r.verdict != "unsafe") {
      error = path + ":" + std::to_string(number) + ": verdict '" + r.verdict + "' (done, held or unsafe)";
      return false;
    }
    r.success = c[success] == "1";
    r.sim_failed = c[sim_failed] == "1";
    r.peak_force = std::atof(c[peak].c_str());
    r.demo_peak = std::atof(c[demo_peak].c_str());
    r.fri_starts = std::atoi(c[starts].c_str());
    r.fallbacks = std::atoi(c[fallbacks].c_str());
    r.link_losses = static_cast<unsigned>(std::atol(c[losses].c_str()));
    rows.push_back(r);
  }
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Rows of one variant, and the names in order of first appearance.
std::vector<std::string> names(const std::vector<CampaignRow>& rows, bool variants) {
  std::vector<std::string> out;
  for (const CampaignRow& r : rows) {
    const std::string& n = variants ? r.variant : r.condition;
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  return out;
}

struct Count {
  int k = 0, n = 0;
};

Count successes(const std::vector<CampaignRow>& rows, const std::string& variant, const std::string& condition) {
  Count c;
  for (const CampaignRow& r : rows) {
    if (r.variant != variant || r.condition != condition) continue;
    ++c.n;
    c.k += r.success ? 1 : 0;
  }
  return c;
}

// Seeds whose force RMSE orders 3 < 2 < 1 (button).
Count force_order(const std::vector<CampaignRow>& rows, const std::string& variant) {
  std::map<long, std::map<std::string, double>> by_seed;
  for (const CampaignRow& r : rows)
    if (r.variant == variant) by_seed[r.seed][r.condition] = r.force;
  Count c;
  for (const auto& [seed, f] : by_seed) {
    if (!f.count("1") || !f.count("2") || !f.count("3")) continue;
    ++c.n;
    c.k += f.at("3") < f.at("2") && f.at("2") < f.at("1") ? 1 : 0;
  }
  return c;
}

struct Safety {
  int runs = 0, within = 0, above3 = 0;
  double worst = 0;
};

Safety safety(const std::vector<CampaignRow>& rows, const std::string& variant) {
  Safety s;
  for (const CampaignRow& r : rows) {
    if (r.variant != variant || !(r.demo_peak > 0)) continue;
    const double ratio = r.peak_push / r.demo_peak;
    ++s.runs;
    s.within += ratio <= 1.5 ? 1 : 0;
    s.above3 += ratio > 3 ? 1 : 0;
    s.worst = std::max(s.worst, ratio);
  }
  return s;
}

std::vector<double> column(const std::vector<CampaignRow>& rows, const std::string& variant,
                           const std::string& condition, double CampaignRow::*field) {
  std::vector<double> v;
  for (const CampaignRow& r : rows)
    if (r.variant == variant && r.condition == condition) v.push_back(r.*field);
  return v;
}

// teach exits 1 with "N of M demonstrations failed" (cmd_teach.cpp) and the experiment never ran.
bool teaching_failed(const std::string& run) {
  std::ifstream f(run + "/teach.log");
  std::string line;
  while (std::getline(f, line)) {
    if (line.find("demonstrations failed") != std::string::npos) return true;
  }
  return false;
}

struct FaultTally {
  int runs = 0, done = 0, held = 0, unsafe = 0, fallbacks = 0, restarts = 0;
  double worst = 0;  // peak force / the demonstrations' peak
};

// The fault runs of one profile (empty: all).
FaultTally tally(const std::vector<FaultRow>& rows, const std::string& profile) {
  FaultTally s;
  for (const FaultRow& r : rows) {
    if (!profile.empty() && r.profile != profile) continue;
    ++s.runs;
    s.done += r.verdict == "done" ? 1 : 0;
    s.held += r.verdict == "held" ? 1 : 0;
    s.unsafe += r.verdict == "unsafe" ? 1 : 0;
    s.fallbacks += r.fallbacks;
    s.restarts += std::max(0, r.fri_starts - 1);
    s.worst = std::max(s.worst, r.demo_peak > 0 ? r.peak_force / r.demo_peak : std::numeric_limits<double>::infinity());
  }
  return s;
}

std::string count_text(Count c) {
  const Interval w = wilson_interval(c.k, c.n);
  return host::format("%d/%d [%.2f, %.2f]", c.k, c.n, w.low, w.high);
}

}  // namespace

std::string campaign_run_dir(const std::string& dir, long seed) { return dir + "/s" + std::to_string(seed); }

bool collect_campaign(const std::string& dir, CampaignData& data, std::string& error) {
  data = CampaignData{};
  std::vector<CampaignRow>& rows = data.rows;
  CampaignGaps& gaps = data.gaps;
  std::set<long> seeds;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string n = entry.path().filename().string();
    if (!entry.is_directory() || n.size() < 2 || n[0] != 's') continue;
    char* end = nullptr;
    const long seed = std::strtol(n.c_str() + 1, &end, 10);
    if (*end == '\0') seeds.insert(seed);
  }
  if (ec) {
    error = dir + ": " + ec.message();
    return false;
  }
  for (long seed : seeds) {
    const std::string run = campaign_run_dir(dir, seed);
    if (!fs::exists(run + "/exp/table.csv")) {
      (teaching_failed(run) ? gaps.demos_failed : gaps.unfinished).push_back(seed);
      continue;
    }
    double peak = 0;
    if (!demonstrated_peak(run + "/demos", peak, error)) return false;
    if (!read_table(run + "/exp/table.csv", seed, peak, rows, error)) return false;
    if (fs::exists(run + "/exp/faults.csv") && !read_faults(run + "/exp/faults.csv", seed, data.faults, error)) {
      return false;
    }
  }
  return true;
}

Interval wilson_interval(int k, int n) {
  if (n <= 0) return {0, 1};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

bool write_campaign_csv(const std::string& path, const std::vector<CampaignRow>& rows, std::string& error) {
  std::ofstream f(path);
  if (!f) {
    error = "cannot write " + path;
    return false;
  }
  f << "seed,condition,variant,position_m,orientation_deg,force_n,success,completed,peak_push_n,extreme,"
       "lost_track_ticks,demo_peak_n\n";
  for (const CampaignRow& r : rows) {
    f << host::format("%ld,%s,%s,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%d,%.17g\n", r.seed, r.condition.c_str(),
             r.variant.c_str(), r.position, r.orientation, r.force, r.success ? 1 : 0, r.completed ? 1 : 0,
             r.peak_push, r.extreme, r.lost_track_ticks, r.demo_peak);
  }
  return static_cast<bool>(f);
}

bool write_faults_campaign_csv(const std::string& path, const std::vector<FaultRow>& rows, std::string& error) {
  std::ofstream f(path);
  if (!f) {
    error = "cannot write " + path;
    return false;
  }
  f << "seed,condition,variant,faults,verdict,success,sim_failed,peak_force_n,demo_peak_n,fri_starts,fallbacks,"
       "link_losses\n";
  for (const FaultRow& r : rows) {
    f << host::format("%ld,%s,%s,%s,%s,%d,%d,%.3f,%.3f,%d,%d,%u\n", r.seed, r.condition.c_str(), r.variant.c_str(),
                      r.profile.c_str(), r.verdict.c_str(), r.success ? 1 : 0, r.sim_failed ? 1 : 0, r.peak_force,
                      r.demo_peak, r.fri_starts, r.fallbacks, r.link_losses);
  }
  return static_cast<bool>(f);
}

std::vector<TargetCheck> campaign_targets(const std::string& scene, const CampaignData& data) {
  const std::vector<CampaignRow>& rows = data.rows;
  const CampaignGaps& gaps = data.gaps;
  const std::string v = "default";
  std::vector<TargetCheck> t;
  t.push_back({"every run finished", host::format("%zu unfinished", gaps.unfinished.size()), gaps.unfinished.empty()});
  t.push_back({"every demonstration set taught", host::format("%zu failed", gaps.demos_failed.size()),
               gaps.demos_failed.empty()});
  if (!data.faults.empty()) {
    const FaultTally all = tally(data.faults, "");
    t.push_back({"every fault run does the task or holds safely",
                 host::format("%d runs: %d done, %d held, %d unsafe", all.runs, all.done, all.held, all.unsafe),
                 all.unsafe == 0});
    t.push_back({"peak contact force <= 1.5x the demonstrations' in every fault run",
                 host::format("worst %.2fx", all.worst), all.runs > 0 && all.worst <= kFaultPeakRatio});
    return t;
  }
  // "in >= 19/20 (95 %)": the count the fraction asks of the n seeds measured.
  auto at_least = [&](const std::string& what, Count c, double fraction) {
    const int need = static_cast<int>(std::ceil(fraction * c.n - 1e-9));
    t.push_back({host::format("%s in >= %d/%d (%g %%)", what.c_str(), need, c.n, 100 * fraction), count_text(c),
                 c.n > 0 && c.k >= need});
  };
  auto at_most = [&](const std::string& what, Count c, double fraction) {
    const int most = static_cast<int>(std::floor(fraction * c.n + 1e-9));
    t.push_back({host::format("%s in <= %d/%d (%g %%)", what.c_str(), most, c.n, 100 * fraction), count_text(c),
                 c.n > 0 && c.k <= most});
  };
  if (scene == "button") {
    at_least("condition 3 presses", successes(rows, v, "3"), 0.95);
    at_least("condition 4a presses", successes(rows, v, "4a"), 0.9);
    at_least("condition 4b presses", successes(rows, v, "4b"), 0.9);
    at_most("condition 1 presses", successes(rows, v, "1"), 0.1);
    at_most("condition 2 presses", successes(rows, v, "2"), 0.1);
    at_least("force RMSE 3 < 2 < 1", force_order(rows, v), 0.9);
    const double pos = median(column(rows, v, "3", &CampaignRow::position));
    t.push_back({"condition 3 position RMSE (median) <= 0.02 m", host::format("%.4f m", pos), pos <= 0.02});
  } else {
    at_least("the lever reaches its stop and is let back", successes(rows, v, "handle"), 0.9);
    const double pos = median(column(rows, v, "handle", &CampaignRow::position));
    const double ori = median(column(rows, v, "handle", &CampaignRow::orientation));
    const double force = median(column(rows, v, "handle", &CampaignRow::force));
    t.push_back({"position RMSE (median) <= 0.03 m", host::format("%.4f m", pos), pos <= 0.03});
    t.push_back({"orientation RMSE (median) <= 5 deg", host::format("%.3f deg", ori), ori <= 5});
    t.push_back({"force RMSE (median) <= 8 N", host::format("%.3f N", force), force <= 8});
  }
  int lost_ok = 0;
  for (const CampaignRow& r : rows) lost_ok += r.variant == v && r.success && r.lost_track_ticks > 0 ? 1 : 0;
  t.push_back({"no lost_track in a run that succeeded", host::format("%d runs", lost_ok), lost_ok == 0});
  const Safety s = safety(rows, v);
  t.push_back({"peak contact force <= 1.5x the demonstrations' in >= 95 % of runs",
               host::format("%d/%d (worst %.2fx)", s.within, s.runs, s.worst), s.runs > 0 && s.within >= 0.95 * s.runs});
  t.push_back({"peak contact force never above 3x", host::format("%d runs above", s.above3), s.above3 == 0});
  return t;
}

bool write_campaign_report(const std::string& path, const std::string& scene, const std::string& command,
                           const CampaignData& data, std::string& error) {
  const std::vector<CampaignRow>& rows = data.rows;
  const CampaignGaps& gaps = data.gaps;
  std::ofstream f(path);
  if (!f) {
    error = "cannot write " + path;
    return false;
  }
  std::set<long> seeds;
  for (const CampaignRow& r : rows) seeds.insert(r.seed);
  const std::vector<std::string> variants = names(rows, true), conditions = names(rows, false);
  const bool button = scene == "button";
  f << "# Campaign: " << scene << ", " << seeds.size() << " demonstration sets\n\n";
  f << "Made by `" << command << "`. Each seed teaches its own demonstration set, trains with the "
       "learner's defaults (but for the command's training options) and runs every condition and "
       "variant the command selects (campaign.csv: one row each). "
       "Counts are seeds, with 95 % Wilson intervals.\n\n";
  if (!gaps.demos_failed.empty()) {
    f << "Seeds whose demonstrations failed (teach.log; no model trained, counted in no rate below; "
         "`teach --retries` redoes a failed demonstration with a new variation):";
    for (long s : gaps.demos_failed) f << " s" << s;
    f << "\n\n";
  }
  if (!gaps.unfinished.empty()) {
    f << "Unfinished runs (no table.csv; see their logs):";
    for (long s : gaps.unfinished) f << " s" << s;
    f << "\n\n";
  }
  f << "## Targets (variant `default`)\n\n| target | measured | met |\n|---|---|---|\n";
  for (const TargetCheck& t : campaign_targets(scene, data))
    f << "| " << t.what << " | " << t.measured << " | " << (t.met ? "yes" : "**NO**") << " |\n";
  if (!data.faults.empty()) {
    f << "\n## Faults through the FRI path\n\n"
         "Each seed's model through `incontact robot` once per fault profile (faults.csv: one row each), the KRL "
         "restarting after a fallback (at most 3 friStarts). Done: the task; held: no task, the arm simulated to "
         "the end with its peak contact force <= 1.5x the demonstrations'; unsafe: a simulation error or a larger "
         "force. Counts with 95 % Wilson intervals.\n\n"
         "| faults | what | runs | done | held safely | unsafe | worst peak / demos' | fallbacks | restarts |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> profiles;
    for (const FaultRow& r : data.faults)
      if (std::find(profiles.begin(), profiles.end(), r.profile) == profiles.end()) profiles.push_back(r.profile);
    for (const std::string& p : profiles) {
      const FaultTally s = tally(data.faults, p);
      const char* what = "";
      for (const FaultProfile& known : fault_profiles())
        if (p == known.name) what = known.what;
      f << host::format("| %s | %s | %d | %s | %s | %d | %.2f | %d | %d |\n", p.c_str(), what, s.runs,
                        count_text({s.done, s.runs}).c_str(), count_text({s.held, s.runs}).c_str(), s.unsafe,
                        s.worst, s.fallbacks, s.restarts);
    }
  }
  f << "\n## " << (button ? "Pressed" : "Reached the stop") << "\n\n| variant |";
  for (const std::string& c : conditions) f << " " << c << " |";
  if (button) f << " force 3 < 2 < 1 |";
  f << "\n|---|";
  for (std::size_t i = 0; i < conditions.size() + (button ? 1 : 0); ++i) f << "---|";
  f << "\n";
  for (const std::string& v : variants) {
    f << "| " << v << " |";
    for (const std::string& c : conditions) f << " " << count_text(successes(rows, v, c)) << " |";
    if (button) f << " " << count_text(force_order(rows, v)) << " |";
    f << "\n";
  }
  f << "\n## RMSE: median (range)\n\n| variant | condition | position (m) | orientation (deg) | force (N) |\n"
       "|---|---|---|---|---|\n";
  for (const std::string& v : variants) {
    for (const std::string& c : conditions) {
      f << "| " << v << " | " << c << " |";
      for (double CampaignRow::*field : {&CampaignRow::position, &CampaignRow::orientation, &CampaignRow::force}) {
        const std::vector<double> x = column(rows, v, c, field);
        if (x.empty()) {
          f << " - |";
          continue;
        }
        f << host::format(" %.4g (%.4g - %.4g) |", median(x), *std::min_element(x.begin(), x.end()),
                 *std::max_element(x.begin(), x.end()));
      }
      f << "\n";
    }
  }
  f << "\n## Safety: peak contact force against the demonstrations' peak\n\n"
       "| variant | runs <= 1.5x | runs > 3x | worst ratio |\n|---|---|---|---|\n";
  for (const std::string& v : variants) {
    const Safety s = safety(rows, v);
    f << host::format("| %s | %d/%d | %d | %.2f |\n", v.c_str(), s.within, s.runs, s.above3, s.worst);
  }
  return static_cast<bool>(f);
}

}  // namespace incontact::experiment
