#include "incontact/host/train.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "incontact/host/format.hpp"
#include "incontact/host/model_io.hpp"
#include "incontact/learn/demo_csv.hpp"
#include "train_model_file.hpp"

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
  const auto add = [&set, &result](const std::string& name, const std::string& text) {
    learn::DemoDiagnostic diag;
    if (learn::add_demo_csv(*set, name.c_str(), text.data(), text.size(), learn::DemoReadOptions{}, diag) ==
        learn::DemoError::none) {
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

  learn::SequenceList<Set::ObsDim, kTrainMaxDemos> seqs;
  learn::sequences_of(*set, seqs);
  auto trainer = std::make_unique<TrainerT>();
  auto skill = std::make_unique<Skill>();
  auto best = std::make_unique<Skill>();
  rq.options.progress = rq.log && rq.iterations ? &log_iteration : nullptr;
  rq.options.progress_context = &rq;
  const int lo = rq.states ? rq.states : rq.states_min;
  const int hi = rq.states ? rq.states : rq.states_max;
  double best_bic = learn::kInfinity;
  for (int n = lo; n <= hi; ++n) {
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
                     (r.demo >= 0 ? std::string(" in ") + set->name[r.demo].data() : std::string());
      return result;
    }
    log(format("  %s after %d iterations: log-likelihood %.9g, BIC %.9g", r.converged ? "converged" : "stopped",
               r.iterations, r.log_likelihood, r.bic));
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

TrainResult train_model(TrainRequest request) {
  TrainResult result;
  if (!check_train_request(request, "", result.error)) return result;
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
