// A campaign: many independently seeded demonstration sets per scene, each taught, trained and
// run through every condition and variant (incontact campaign). Here: collecting the finished
// runs of a campaign directory, the 95 % Wilson intervals, campaign.csv and CAMPAIGN.md with
// the targets checked one by one (docs/experiments.md, "Campaigns").
#pragma once

#include <string>
#include <vector>

namespace incontact::experiment {

// One row of a run's table.csv (incontact experiment) and the run's seed and demonstrated peak.
struct CampaignRow {
  long seed = 0;
  std::string condition, variant;
  double position = 0, orientation = 0, force = 0;  // RMSE: m, deg, N
  bool success = false, completed = false;
  double peak_push = 0;  // N
  double extreme = 0;    // button: max travel (mm); handle: max angle (deg)
  int lost_track_ticks = 0;
  double demo_peak = 0;  // N, the largest |f| in the run's demonstrations
};

// A run directory of a campaign: DIR/s<seed>/ with demos/ and exp/table.csv.
std::string campaign_run_dir(const std::string& dir, long seed);

// The seeds of a campaign that have no table: those whose teaching failed (a demonstration
// did not succeed, teach.log says so; no model was trained) and the other unfinished runs.
struct CampaignGaps {
  std::vector<long> demos_failed;
  std::vector<long> unfinished;
};

// One fault run of a seed (its exp/faults.csv: incontact experiment --faults).
struct FaultRow {
  long seed = 0;
  std::string condition, variant, profile, verdict;  // verdict: done, held or unsafe
  bool success = false, sim_failed = false;
  double peak_force = 0, demo_peak = 0;  // N
  int fri_starts = 0, fallbacks = 0;
  unsigned link_losses = 0;
};

struct CampaignData {
  std::vector<CampaignRow> rows;
  CampaignGaps gaps;
  std::vector<FaultRow> faults;  // a fault campaign's (campaign --faults)
};

// Every finished run under dir (s<seed>/exp/table.csv and faults.csv), by seed; the gaps are
// the s<seed>/ directories without a table. False with a message on a malformed file.
bool collect_campaign(const std::string& dir, CampaignData& data, std::string& error);

struct Interval {
  double low = 0, high = 0;
};
// The 95 % Wilson score interval of k successes in n trials.
Interval wilson_interval(int k, int n);

bool write_campaign_csv(const std::string& path, const std::vector<CampaignRow>& rows, std::string& error);
bool write_faults_campaign_csv(const std::string& path, const std::vector<FaultRow>& rows, std::string& error);

struct TargetCheck {
  std::string what;
  std::string measured;
  bool met = false;
};
// The targets for the scene ("button" or "handle") on the variant `default`; a fault
// campaign's instead: every fault run done or held safely (fri_faults.hpp).
std::vector<TargetCheck> campaign_targets(const std::string& scene, const CampaignData& data);

// CAMPAIGN.md: success counts with intervals per condition and variant, RMSE medians and
// ranges, the force order, the safety ratios, the fault runs per profile and the targets.
// `command` is quoted at the top.
bool write_campaign_report(const std::string& path, const std::string& scene, const std::string& command,
                           const CampaignData& data, std::string& error);

}  // namespace incontact::experiment
