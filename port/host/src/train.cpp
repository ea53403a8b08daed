#include "incontact/host/train.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "incontact/host/format.hpp"
#include "incontact/host/model_io.hpp"
#include "demo_quality.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "train_model_file.hpp"
#include "train_shapes.inc"  // generated: kWritableStates, kSkillsReadWrench, kTrainShapes

namespace incontact::host {

namespace {

void log_iteration(void* context, const learn::IterationReport& r) {
  const TrainRequest& rq = *static_cast<const TrainRequest*>(context);
  rq.log(format("  iteration %3d  log-likelihood %.9g  objective %.9g  change %+.3e", r.iteration, r.log_likelihood,
                r.objective, r.change));
}

template <int F>
TrainResult train(TrainRequest& rq) {
  using Set = learn::DemoSet<F, kTrainMaxDemos, kTrainMaxSamples>;
  using TrainerT = learn::Trainer<F, kTrainMaxStates, kTrainMaxDuration, kTrainMaxSamples, kTrainMaxDemos>;
  using Skill = learn::TrainedSkill<F, kTrainMaxStates>;
  const auto log = [&rq](const std::string& line) {
    if (rq.log) rq.log(line);
  };
  TrainResult result;
  const std::size_t demos = rq.demos.size() + rq.texts.size();
  if (demos == 0) {
    result.error = "no demonstrations";
    return result;
  }
  if (demos > static_cast<std::size_t>(kTrainMaxDemos)) {
    result.error = "more than " + std::to_string(kTrainMaxDemos) + " demonstrations";
    return result;
  }
  auto set = std::make_unique<Set>();
  learn::DemoReadOptions read_options;
  read_options.resample_period = rq.resample_period;
  read_options.tare_seconds = rq.tare_seconds;
  const auto add = [&](const std::string& name, const std::string& text) {
    learn::DemoDiagnostic diag;
    if (learn::add_demo_csv(*set, name.c_str(), text.data(), text.size(), read_options, diag) ==
        learn::DemoError::none) {
      const int d = set->count - 1;
      if (rq.resample_period > 0) {
        log(format("%s: %.4g Hz, %d samples, resampled onto %.4g Hz: %d samples", name.c_str(),
                   1 / set->source_period[d], set->source_samples[d], 1 / rq.resample_period, set->length[d]));
      }
      if (rq.tare_seconds > 0) {
        std::string tare;
        for (int a = 0; a < Set::kForceDim; ++a) tare += (a == 0 ? "" : ", ") + format("%.4g", set->tare[d](a));
        log(format("%s: tared over the first %.4g s: subtracted (%s) %s", name.c_str(), rq.tare_seconds,
                   tare.c_str(), Set::kForceDim == 3 ? "N" : "N, Nm"));
      }
      return true;
    }
    result.error = diag.message;
    return false;
  };
  std::string text;
  for (const auto& f : rq.demos) {
    if (!read_text_file(f, text, result.error)) {
      result.error = f + ": cannot read";
      return result;
    }
    if (!add(f, text)) return result;
  }
  for (const DemoText& d : rq.texts) {
    if (!add(d.name, d.text)) return result;
  }
  double period = 0;
  for (int d = 0; d < set->count; ++d) period += set->period[d];
  period /= set->count;
  result.demos = set->count;
  result.min_samples = *std::min_element(set->length.begin(), set->length.begin() + set->count);
  result.max_samples = set->max_length();
  result.period = period;
  log(format("%d demonstrations, %d to %d samples, period %.6g s", result.demos, result.min_samples,
             result.max_samples, period));

  result.warnings = demo_quality_warnings(*set);
  for (const std::string& w : result.warnings) log("warning: " + w);
  if (rq.strict && !result.warnings.empty()) {
    result.error = "--strict: " + std::to_string(result.warnings.size()) + " data-quality warning" +
                   (result.warnings.size() > 1 ? "s" : "") + ", the first: " + result.warnings.front();
    return result;
  }

  learn::SequenceList<Set::ObsDim, kTrainMaxDemos> seqs;
  learn::sequences_of(*set, seqs);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  auto best = std::make_unique<Skill>();
  rq.options.progress = rq.log && rq.iterations ? &log_iteration : nullptr;
  rq.options.progress_context = &rq;
  std::vector<int> counts;
  if (!trainable_state_counts(rq, counts, result.error)) return result;
  if (!rq.states && static_cast<int>(counts.size()) < rq.states_max - rq.states_min + 1) {
    std::string tried;
    for (int n : counts) tried += (tried.empty() ? "" : " ") + std::to_string(n);
    log(format("this build writes models of %s: --states auto tries %s of %d..%d", kTrainShapes, tried.c_str(),
               rq.states_min, rq.states_max));
  }
  double best_bic = learn::kInfinity;
  for (int n : counts) {
    learn::DemoDiagnostic diag;
    if (learn::check_demo_lengths(*set, n, rq.options.min_samples_per_state, diag) != learn::DemoError::none) {
      result.error = diag.message;
      return result;
    }
    rq.options.states = n;
    log(format("training %d states (%s durations)", n,
               rq.options.durations == learn::DurationMode::em ? "explicit-duration EM" : "counted"));
    const learn::TrainSummary r = trainer->train(seqs, rq.options, *skill);
    if (!r.ok()) {
      result.error = std::to_string(n) + " states: " + learn::to_string(r.error) +
                     (r.demo >= 0 ? std::string(" in ") + set->name[r.demo].data() : std::string()) +
                     (r.step >= 0 ? format(" at t = %.2f s", r.step * set->period[r.demo]) : std::string());
      return result;
    }
    log(format("  %s after %d iterations: log-likelihood %.9g, BIC %.9g", r.converged ? "converged" : "stopped",
               r.iterations, r.log_likelihood, r.bic));
    if (r.objective_fell > 0) {
      log(format("  (the next EM step would have %s at the limits of double precision: not taken)",
                 std::isinf(r.objective_fell) ? "made a demonstration impossible"
                                              : format("lowered the objective by %.3g", r.objective_fell).c_str()));
    }
    result.candidates.push_back({n, r});
    if (r.bic < best_bic) {
      best_bic = r.bic;
      result.chosen = n;
      *best = *skill;
    }
  }
  for (int k = 0; k < F; ++k) {
    const auto& c = best->contact[k];
    result.contact.push_back({c.phi, c.rate, c.mean, c.stddev, best->contact_fit[k].no_contact});
  }
  if (!model_file_text(result.chosen, *best, period, rq.ranges, result.model, result.error)) {
    result.model.clear();
    if (result.error.empty()) result.error = "no model for " + std::to_string(result.chosen) + " states";
  }
  return result;
}

}  // namespace

const char* train_shapes() { return kTrainShapes; }

bool trainable_state_counts(const TrainRequest& rq, std::vector<int>& counts, std::string& error) {
  counts.clear();
  if (rq.wrench && !kSkillsReadWrench) {
    error = std::string("this build's skills read 3 force axes only (") + kTrainShapes +
            "; INCONTACT_SKILL_FORCE_DIMS): it cannot replay a 6-axis wrench model";
    return false;
  }
  const int lo = rq.states ? rq.states : rq.states_min;
  const int hi = rq.states ? rq.states : rq.states_max;
  for (int n : kWritableStates) {
    if (n >= lo && n <= hi) counts.push_back(n);
  }
  if (counts.empty()) {
    error = "this build writes models of " + std::string(kTrainShapes) + " (INCONTACT_SKILL_STATES): " +
            (rq.states ? std::to_string(rq.states) + " states cannot be written"
                       : "none in " + std::to_string(lo) + ".." + std::to_string(hi));
    return false;
  }
  return true;
}

TrainResult train_model(TrainRequest request) {
  TrainResult result;
  if (!check_train_request(request, "", result.error)) return result;
  std::vector<int> counts;
  if (!trainable_state_counts(request, counts, result.error)) return result;
  return request.wrench ? train<6>(request) : train<3>(request);
}

bool collect_demo_files(const std::vector<std::string>& paths, std::vector<std::string>& files, std::string& error) {
  namespace fs = std::filesystem;
  for (const auto& a : paths) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(a, ec)) {
        if (e.is_regular_file() && e.path().extension() == ".csv") found.push_back(e.path().string());
      }
      std::sort(found.begin(), found.end());
      if (found.empty()) {
        error = a + ": no .csv files";
        return false;
      }
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(a);
    }
  }
  return true;
}

bool write_text_file(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream file(path, std::ios::binary);
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!file) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace incontact::host
