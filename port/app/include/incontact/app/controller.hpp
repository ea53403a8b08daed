// The board application: the FRI remote side a Linux board runs (`incontact controller`,
// docs/fri-port.md). Loads the model, answers every measurement of its KRC at once (port::Session,
// port::KrcPeer: nobody else is answered),
// runs the skill in CMD at its own rate (port::SkillRate), prints one status line per
// status_period and a summary at exit.
#pragma once

#include <string>

#include "incontact/port/udp_transport.hpp"
#include "incontact/skill_controller.hpp"

namespace incontact::app {

struct ControllerOptions {
  std::string model_path;
  SkillOptions skill;
  port::UdpConfig udp;     // the port and address to bind (its receive timeout is the loop's)
  port::Endpoint krc;      // the KRC to answer (port::KrcPeer); zero address or port: the first sender
  double duration = 0;     // s, 0 = until SIGINT/SIGTERM
  double idle_exit = 0;    // s without any datagram (after the first) -> exit; 0 = never
  double status_period = 1.0;  // s between status lines on stdout; 0 = none
  double wrench_margin = 2.0;  // N beyond the demonstrated envelope (torque: a tenth, Nm)
  bool feed_forward = true;    // false: no feed-forward wrench is sent (--feed none, condition 1)
  std::string trace_path;  // one CSV row per commanded cycle; empty: none
  int rt_priority = 0;     // SCHED_FIFO priority; 0: normal scheduler
};

// Runs the loop until stopped (SIGINT/SIGTERM, duration, idle exit). Returns false with a
// message when it cannot start (model, socket, trace file).
bool run_controller(const ControllerOptions& options, std::string& error);

}  // namespace incontact::app
