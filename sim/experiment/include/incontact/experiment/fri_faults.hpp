// The faults of a real FRI cell, each a named profile of `incontact robot` options (loss, delay,
// reorder, outages and drives off placed by FaultOrigin) or a stall of the remote side, and the
// verdict on a run through them (docs/fri-port.md, "Riding through faults").
#pragma once

#include <string>
#include <vector>

namespace incontact::experiment {

struct FaultProfile {
  const char* name;
  const char* robot;      // `incontact robot` options, words separated by spaces
  double stall_ms;        // > 0: the remote side stops this long at its first measured contact
                          // (|f| >= krc::kFaultContactForce, the robot's contact origin)
  const char* what;       // one line for the reports
};

// Every profile, "none" (no fault, the reference) first.
const std::vector<FaultProfile>& fault_profiles();

// The profiles a comma-separated list names ("all": every one), in the list's order.
bool select_fault_profiles(const std::string& list, std::vector<const FaultProfile*>& out, std::string& error);

// A run through a fault either does the task, or holds safely (the arm simulated to the end,
// no task, the peak contact force within bounds), or is unsafe (a simulation error or a peak
// force above kFaultPeakRatio times the demonstrations').
enum class FaultVerdict { done, held, unsafe };
inline constexpr double kFaultPeakRatio = 1.5;
FaultVerdict fault_verdict(bool task_done, bool sim_failed, double peak_force, double demo_peak);
const char* to_string(FaultVerdict verdict);

}  // namespace incontact::experiment
