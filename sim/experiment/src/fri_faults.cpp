#include "incontact/experiment/fri_faults.hpp"

#include "incontact/experiment/named.hpp"

namespace incontact::experiment {

const std::vector<FaultProfile>& fault_profiles() {
  // Faults from an origin (robot --fault-origin): "cmd" the first cycle in CMD (the approach
  // 0.5 s after it), "contact" the first |f| >= 3 N, "press" 1 mm of button travel (5 deg of
  // lever); each cycle's draws are seeded by the run (--seed).
  static const std::vector<FaultProfile> profiles = {
      {"none", "", 0, "no fault (the reference)"},
      {"loss-1", "--fault-origin cmd --drop 0.01 --drop-answers 0.01", 0,
       "from friStart on, 1 % of measurements and of answers lost"},
      {"loss-10", "--fault-origin cmd --drop 0.10 --drop-answers 0.10", 0,
       "from friStart on, 10 % of measurements and of answers lost"},
      {"loss-10-open", "--drop 0.10 --drop-answers 0.10", 0,
       "10 % lost each way from friOpen on (quality never PERFECT: no friStart)"},
      {"delay", "--fault-origin cmd --delay 0.10 --delay-ms 5 --reorder 0.05", 0,
       "from friStart on, 10 % of measurements 5 ms late, 5 % swapped with the next"},
      {"late", "--fault-origin cmd --delay 0.05 --delay-ms 12", 0,
       "from friStart on, 5 % of measurements 12 ms late (past their period)"},
      {"outage-approach-50", "--fault-origin cmd --outage-at 0.5 --outage-ms 50", 0,
       "50 ms outage 0.5 s into CMD (the approach)"},
      {"outage-approach-500", "--fault-origin cmd --outage-at 0.5 --outage-ms 500", 0,
       "500 ms outage 0.5 s into CMD (the approach)"},
      {"outage-contact-50", "--fault-origin contact --outage-at 0 --outage-ms 50", 0,
       "50 ms outage at the first contact"},
      {"outage-contact-500", "--fault-origin contact --outage-at 0 --outage-ms 500", 0,
       "500 ms outage at the first contact"},
      {"outage-press-50", "--fault-origin press --outage-at 0 --outage-ms 50", 0, "50 ms outage in the press"},
      {"outage-press-500", "--fault-origin press --outage-at 0 --outage-ms 500", 0, "500 ms outage in the press"},
      {"drives-off-press", "--fault-origin press --drives-off-at 0 --drives-off-ms 300", 0,
       "every drive off for 300 ms in the press (brakes)"},
      {"stall-100", "", 100, "the remote side stalls 100 ms at its first measured contact"},
  };
  return profiles;
}

bool select_fault_profiles(const std::string& list, std::vector<const FaultProfile*>& out, std::string& error) {
  const std::vector<FaultProfile>& all = fault_profiles();
  if (list == "all") {
    out.clear();
    for (const FaultProfile& p : all) out.push_back(&p);
    return true;
  }
  return select_named(list, all.data(), all.size(), "faults", "profile", out, error);
}

FaultVerdict fault_verdict(bool task_done, bool sim_failed, double peak_force, double demo_peak) {
  if (sim_failed || !(peak_force <= kFaultPeakRatio * demo_peak)) return FaultVerdict::unsafe;
  return task_done ? FaultVerdict::done : FaultVerdict::held;
}

const char* to_string(FaultVerdict verdict) {
  switch (verdict) {
    case FaultVerdict::done: return "done";
    case FaultVerdict::held: return "held";
    case FaultVerdict::unsafe: return "unsafe";
  }
  return "?";
}

}  // namespace incontact::experiment
