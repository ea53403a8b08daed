// `incontact replay --model M --input poses.csv --out steps.csv`: runs the skill over recorded
// poses and writes one row per step (belief, commanded pose, wrench, stiffness, damping, status).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "incontact/app/command_file.hpp"
#include "incontact/host/any_skill.hpp"
#include "incontact/host/csv.hpp"
#include "incontact/learn/demo_csv.hpp"

extern const incontact::app::Command incontact_cmd_replay;

namespace {

const Command& self() { return incontact_cmd_replay; }

struct Request {
  std::string model_path, input_path, out_path;
  incontact::SkillOptions options;
};

void put(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
}

// The time column as `train` checks it (incontact::learn::TimeColumn), and its period the
// model's (within the same tolerance).
bool check_time(const Request& rq, const incontact::host::CsvTable& poses, int t_column, double model_period) {
  const incontact::learn::DemoReadOptions rules;
  incontact::learn::TimeColumn time(rules);
  char message[220];
  for (std::size_t r = 0; r < poses.rows.size(); ++r) {
    if (time.next(poses.rows[r][t_column], message, sizeof message) != incontact::learn::DemoError::none) {
      std::fprintf(stderr, "incontact replay: %s:%zu: %s\n", rq.input_path.c_str(), r + 2, message);
      return false;
    }
  }
  const double period = time.mean_interval();
  if (poses.rows.size() > 1 && !(std::fabs(period - model_period) <= rules.period_tolerance * model_period)) {
    std::fprintf(stderr,
                 "incontact replay: %s: column t: period %.9g s (%.4g Hz), the model's is %.9g s: resample the "
                 "poses onto the model's period (train --resample does so for demonstrations)\n",
                 rq.input_path.c_str(), period, 1 / period, model_period);
    return false;
  }
  return true;
}

int replay(const Request& rq, const incontact::host::CsvTable& poses) {
  std::string error;
  auto skill = incontact::host::load_skill(rq.model_path, rq.options, error);
  if (!skill) {
    std::fprintf(stderr, "incontact replay: %s\n", error.c_str());
    return 1;
  }
  static const char* const kPoseColumns[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz"};
  int col[8];
  for (int k = 0; k < 8; ++k) col[k] = poses.column(kPoseColumns[k]);
  if (!check_time(rq, poses, col[0], skill->period())) return 1;
  // The measured force, when the input has it (a demonstration): the contact options read it.
  const int fx = poses.column("fx"), fy = poses.column("fy"), fz = poses.column("fz");
  const bool has_force = fx >= 0 && fy >= 0 && fz >= 0;
  const int torque[3] = {poses.column("tx"), poses.column("ty"), poses.column("tz")};
  if (!has_force && (rq.options.contact_clock || rq.options.measured_contact || rq.options.touch_evidence > 0)) {
    std::fprintf(stderr,
                 "incontact replay: warning: %s: no wrench columns (fx,fy,fz): the skill reads a zero wrench, so "
                 "its contact options (contact clock %s, measured contact %s, touch evidence %g) never see the "
                 "contact; for a pose-only replay leave them off (the defaults)\n",
                 rq.input_path.c_str(), rq.options.contact_clock ? "on" : "off",
                 rq.options.measured_contact ? "on" : "off", rq.options.touch_evidence);
  }

  std::ofstream out(rq.out_path, std::ios::binary);
  if (!out) {
    std::fprintf(stderr, "incontact replay: %s: cannot write\n", rq.out_path.c_str());
    return 1;
  }
  std::string line = "t";
  for (int i = 1; i <= skill->states(); ++i) line += ",h_" + std::to_string(i);
  line += ",x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz,kx,ky,kz,krx,kry,krz,dx,dy,dz,drx,dry,drz,status\n";
  out << line;

  int lost = 0;
  incontact::host::AnySkillStep c;
  for (std::size_t r = 0; r < poses.rows.size(); ++r) {
    const auto& row = poses.rows[r];
    incontact::Pose<double> p;
    p.position << row[col[1]], row[col[2]], row[col[3]];
    p.orientation << row[col[4]], row[col[5]], row[col[6]], row[col[7]];
    if (r == 0 && !skill->reset(p)) {
      std::fprintf(stderr, "incontact replay: %s:2: the first pose is not valid (non-finite or non-unit quaternion)\n",
                   rq.input_path.c_str());
      return 1;
    }
    incontact::Vec<double, 6> wrench = incontact::Vec<double, 6>::Zero();
    if (has_force) wrench.head<3>() << row[fx], row[fy], row[fz];
    for (int k = 0; k < 3; ++k) {
      if (torque[k] >= 0) wrench(3 + k) = row[torque[k]];
    }
    skill->step(p, wrench, c);
    if (c.status & incontact::step_status::lost_track) ++lost;
    line.clear();
    put(line, row[col[0]]);
    for (double h : c.belief) {
      line += ',';
      put(line, h);
    }
    const auto append = [&line](const auto& v) {
      for (int k = 0; k < v.size(); ++k) {
        line += ',';
        put(line, v(k));
      }
    };
    append(c.command.pose.position);
    append(c.command.pose.orientation);
    append(c.command.wrench);
    append(c.command.stiffness);
    append(c.command.damping);
    line += ',' + std::to_string(c.status) + '\n';
    out << line;
  }
  std::printf("replayed %zu steps of %s with %s (%d states): %d lost-track steps -> %s\n", poses.rows.size(),
              rq.input_path.c_str(), rq.model_path.c_str(), skill->states(), lost, rq.out_path.c_str());
  return 0;
}

int run(int argc, char** argv) {
  Args args;
  std::vector<incontact::app::OptionSpec> specs = {{"model", true}, {"input", true}, {"out", true}};
  incontact::app::add_skill_option_specs(specs);
  if (!args.parse(self(), argc, argv, specs)) return incontact::app::kExitUsage;
  if (args.help()) return 0;
  if (!args.require(self(), "model") || !args.require(self(), "input") || !args.require(self(), "out")) {
    return incontact::app::kExitUsage;
  }
  Request rq{args.get("model"), args.get("input"), args.get("out"), {}};
  if (!incontact::app::read_skill_options(self(), args, rq.options)) return incontact::app::kExitUsage;
  std::string error;

  incontact::host::CsvTable poses;
  if (!incontact::host::read_numeric_csv(rq.input_path, poses, error)) {
    std::fprintf(stderr, "incontact replay: %s\n", error.c_str());
    return 1;
  }
  for (const char* c : {"t", "x", "y", "z", "qw", "qx", "qy", "qz"}) {
    if (poses.column(c) < 0) {
      std::fprintf(stderr, "incontact replay: %s:1: missing column '%s'\n", rq.input_path.c_str(), c);
      return 1;
    }
  }
  if (poses.rows.empty()) {
    std::fprintf(stderr, "incontact replay: %s: no poses\n", rq.input_path.c_str());
    return 1;
  }
  return replay(rq, poses);
}

const char kUsage[] =
    "usage: incontact replay --model M --input poses.csv --out steps.csv [options]\n"
    "  Runs the skill over recorded poses and writes one row per step.\n"
    "  --model M             model file (docs/model-format.md)\n"
    "  --input poses.csv     columns t,x,y,z,qw,qx,qy,qz; fx,fy,fz (and tx,ty,tz), when present, are\n"
    "                        the measured wrench the contact options read (others are ignored)\n"
    "  --out steps.csv       t,h_1..h_N,x,y,z,qw,qx,qy,qz,fx..tz,kx..krz,dx..drz,status\n"
    "  status bits: 1 lost track, 2 belief held, 4 bad measurement, 8 not ready\n";

std::string help() {
  return incontact::app::help_text({{incontact::app::kSkillOptionsTitle, &incontact::host::skill_options()}});
}

}  // namespace

extern const incontact::app::Command incontact_cmd_replay = {"replay", "run the skill over recorded poses", kUsage,
                                                             run, help};
