#include "incontact/app/controller.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "incontact/host/any_skill_client.hpp"
#include "incontact/host/line_log.hpp"
#include "incontact/port/remote_loop.hpp"
#include "incontact/port/session.hpp"
#include "incontact/port/skill_client.hpp"
#include "incontact/port/skill_rate.hpp"
#include "incontact/port/wire_map.hpp"

namespace incontact::app {

namespace {

namespace fri = port::fri;
using host::LineLog;

// The receive timeout while nothing arrives: the watchdog looks four times per period.
std::uint32_t poll_timeout_us(double period) { return static_cast<std::uint32_t>(period * 1e6 / 4); }

std::string to_string(const port::Endpoint& e) {
  char text[32];
  std::snprintf(text, sizeof text, "%u.%u.%u.%u:%u", (e.address >> 24) & 0xFFu, (e.address >> 16) & 0xFFu,
                (e.address >> 8) & 0xFFu, e.address & 0xFFu, static_cast<unsigned>(e.port));
  return text;
}

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

// One trace row per commanded cycle, base frame: the measurement (seq: its sendSeqCount), the
// skill's own command and what the session sent after the limits (port/limits.hpp), before
// the wire's float32 and TCP frame.
const char* trace_header() {
  return "t,seq,x,y,z,fx,fy,fz,tx,ty,tz,skill_x,skill_y,skill_z,skill_fz,skill_kz,cmd_x,cmd_y,cmd_z,cmd_fx,cmd_fy,"
         "cmd_fz,cmd_tx,cmd_ty,cmd_tz,cmd_kx,cmd_ky,cmd_kz,cmd_krx,cmd_kry,cmd_krz,belief,status";
}

template <class Session, class Client>
void trace_row(LineLog& trace, double t, const Session& s, const Client& client) {
  const fri::MsrDatagram& m = s.last_measurement();
  const port::Mat3<double> r = port::rotation_of<double>(m.data.msr_cart_pos);
  const port::Vec3<double> x = port::translation_of<double>(m.data.msr_cart_pos);
  const port::Vec6<double> w = port::wrench_from_est_ext_tcp_ft<double>(m.data.est_ext_tcp_ft, r);
  const ImpedanceCommand<double>& sent = s.last_command();
  const port::Vec3<double>& xc = sent.pose.position;
  const port::Vec6<double>& wc = sent.wrench;
  const port::Vec6<double>& kc = sent.stiffness;
  const host::AnySkillStep& step = client.last_step();
  const ImpedanceCommand<double>& k = step.command;
  char row[640];
  std::snprintf(row, sizeof row,
                "%.4f,%u,%.6f,%.6f,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%.6f,%.6f,%.3f,%.1f,%.6f,%.6f,%.6f,"
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%u",
                t, static_cast<unsigned>(m.head.send_seq), x(0), x(1), x(2), w(0), w(1), w(2), w(3), w(4), w(5),
                k.pose.position(0), k.pose.position(1), k.pose.position(2), k.wrench(2), k.stiffness(2), xc(0), xc(1),
                xc(2), wc(0), wc(1), wc(2), wc(3), wc(4), wc(5), kc(0), kc(1), kc(2), kc(3), kc(4), kc(5),
                client.belief_argmax(), static_cast<unsigned>(step.status));
  trace.write(row);
}

template <class Session, class Client>
void print_status(LineLog& log, double t, const Session& s, const port::KrcPeer& peer, const Client& client) {
  const port::SessionCounters& c = s.counters();
  char line[352];
  std::snprintf(line, sizeof line, "t=%.1f state=%s krc=%s quality=%s cycles=%u commanded=%u misses=%u rejected=%u "
              "foreign=%u seeds=%u losses=%u belief=%d status=%u",
              t, port::to_string(s.state()), fri::to_string(s.krc_state()), fri::to_string(s.quality()), c.accepted,
              c.cycles_commanded, s.last_measurement().intf.stat.miss_counter,
              c.rejected_size + c.rejected_packet_size + c.rejected_id + c.rejected_non_finite + c.rejected_frame,
              peer.foreign(), c.seeds, c.link_losses, client.belief_argmax(), static_cast<unsigned>(client.last_status()));
  log.write(line);
}

}  // namespace

bool run_controller(const ControllerOptions& rq, std::string& error) {
  const std::unique_ptr<host::AnySkill> skill = host::load_skill(rq.model_path, rq.skill, error);
  if (!skill) return false;
  port::SessionConfig<double> config;
  config.default_period = skill->period();
  skill->wrench_envelope(config.limits.wrench_min, config.limits.wrench_max);
  config.limits.wrench_margin.head<3>().setConstant(rq.wrench_margin);
  config.limits.wrench_margin.tail<3>().setConstant(rq.wrench_margin / 10);
  config.feed_forward = rq.feed_forward;

  using Client = host::AnySkillClient;
  auto client = std::make_unique<Client>(*skill, config);
  // The skill steps at its model's period whatever the KRC's (port/skill_rate.hpp).
  auto rate = std::make_unique<port::SkillRate<Client>>(*client, skill->period());
  auto session = std::make_unique<port::Session<port::SkillRate<Client>>>(*rate, config);
  port::UdpTransport transport;
  port::UdpConfig udp = rq.udp;
  udp.receive_timeout_us = poll_timeout_us(session->period());
  if (!transport.open(udp)) {
    error = "cannot bind UDP port " + std::to_string(udp.port) + ": " + std::strerror(errno);
    return false;
  }
  std::printf("controller: model %s (%d states, force_dim %d, eq. 12 from the %s pose, feed %s), listening on UDP port %u\n",
              rq.model_path.c_str(), skill->states(), skill->force_dim(),
              rq.skill.position_integration == PositionIntegration::commanded ? "commanded" : "measured",
              rq.feed_forward ? "force" : "none", transport.local_port());
  if (rq.rt_priority > 0) {
    if (port::request_realtime(rq.rt_priority)) {
      std::printf("controller: real-time: SCHED_FIFO priority %d, memory locked\n", rq.rt_priority);
    } else {
      std::printf("controller: real-time refused (%s): normal scheduler\n", std::strerror(errno));
    }
  }
  std::fflush(stdout);

  std::FILE* trace_file = nullptr;
  if (!rq.trace_path.empty()) {
    trace_file = std::fopen(rq.trace_path.c_str(), "w");
    if (trace_file == nullptr) {
      error = "cannot write " + rq.trace_path;
      return false;
    }
  }
  LineLog log(stdout);  // the loop never blocks on a write
  std::unique_ptr<LineLog> trace;
  if (trace_file != nullptr) {
    trace = std::make_unique<LineLog>(trace_file);
    trace->write(trace_header());
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  auto buffers = std::make_unique<port::CycleBuffers>();
  port::KrcPeer peer(rq.krc);
  if (peer.pinned()) log.write("controller: answering only the KRC at " + to_string(peer.endpoint()));
  bool pinned = peer.pinned();
  const double start = port::monotonic_seconds();
  double next_status = start + rq.status_period;
  double last_datagram = 0;
  bool seen = false;
  double polled_period = session->period();
  std::uint32_t traced = 0;
  while (!g_stop) {
    const port::ReceiveStatus r = port::remote_cycle(transport, *session, peer, *buffers, &port::monotonic_seconds);
    const double now = port::monotonic_seconds();
    if (peer.pinned() != pinned) {
      pinned = true;
      log.write("controller: the KRC is " + to_string(peer.endpoint()) + " until the controller ends; others are dropped");
    }
    if (session->period() != polled_period) {  // the KRC's period: the watchdog looks at T/4
      polled_period = session->period();
      transport.set_receive_timeout(poll_timeout_us(polled_period));
      log.write("controller: KRC period " + std::to_string(polled_period * 1e3) + " ms, the skill steps every " +
                std::to_string(port::skill_decimation(skill->period(), polled_period)) + " periods");
    }
    if (r == port::ReceiveStatus::datagram) {
      last_datagram = now;
      seen = true;
      if (trace && session->counters().cycles_commanded != traced) {
        traced = session->counters().cycles_commanded;
        trace_row(*trace, now - start, *session, *client);
      }
    }
    if (rq.status_period > 0 && now >= next_status) {
      print_status(log, now - start, *session, peer, *client);
      next_status += rq.status_period;
    }
    if (rq.duration > 0 && now - start >= rq.duration) break;
    if (rq.idle_exit > 0 && seen && now - last_datagram >= rq.idle_exit) break;
  }
  log.stop();
  if (trace) {
    trace->stop();
    std::fclose(trace_file);
  }
  const port::SessionCounters& c = session->counters();
  const port::LimitCounters& l = session->limit_counters();
  std::printf("controller summary: accepted=%u foreign=%u replies=%u commanded=%u skill_steps=%u seeds=%u resumes=%u link_losses=%u duplicates=%u stale=%u "
              "rejected_size=%u rejected_packet_size=%u rejected_id=%u rejected_non_finite=%u rejected_frame=%u "
              "rejected_state=%u zero_offsets=%u non_finite_unread=%u drives_off=%u "
              "limit_non_finite=%u limit_stiffness=%u limit_damping=%u limit_rate=%u limit_wrench=%u limit_step=%u\n",
              c.accepted, peer.foreign(), c.replies, c.cycles_commanded, rate->skill_steps(), c.seeds, c.resumes, c.link_losses, c.duplicates, c.stale,
              c.rejected_size, c.rejected_packet_size, c.rejected_id, c.rejected_non_finite, c.rejected_frame,
              c.rejected_state, c.zero_offsets, c.non_finite_unread, c.drives_off,
              l.non_finite_held, l.stiffness_clamped, l.damping_clamped, l.stiffness_rate_limited, l.wrench_bounded,
              l.pose_step_limited);
  return true;
}

}  // namespace incontact::app
