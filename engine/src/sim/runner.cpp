#include "aar/sim/runner.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "aar/dynamics/world.hpp"
#include "aar/io/number_text.hpp"
#include "aar/io/output_dir.hpp"
#include "aar/io/output_file.hpp"
#include "aar/output/binary_time_history.hpp"
#include "aar/output/run_table.hpp"
#include "aar/output/timeseries.hpp"
#include "aar/sim/provenance.hpp"
#include "aar/sim/simulation.hpp"

namespace aar {
namespace {

using Clock = std::chrono::steady_clock;

// Samples the time series every `per_row` substeps (physics_rate / output_rate, a whole number:
// the scenario refuses any other rate), so that row k is at t = k / output_rate exactly in
// substeps. Row 0 is the initial state with the derived channels (air data, controls, thrust, wake,
// boom loads and ramps) of the first substep, which the models evaluate on that state: it is
// written once that substep has run, from the state columns held at the start
// (Simulation::hold_state_columns); the run itself is untouched.
class Recorder final : public StepObserver {
 public:
  Recorder(Simulation* sim, std::int64_t per_row) : sim_(sim), per_row_(per_row) {}
  void after_substep(const SubstepContext& ctx) override {
    if (initial_pending_) {
      sample();  // row 0, t = 0
      initial_pending_ = false;
    }
    if (ctx.index + 1 == next_) {
      sample();
      next_ += per_row_;
    }
  }
  void start() {
    sim_->hold_state_columns();
    initial_pending_ = true;
    next_ = per_row_;
  }
  /// After the last substep: a run of no substeps still has its row 0.
  void finish() {
    if (initial_pending_) {
      sample();
      initial_pending_ = false;
    }
  }
  /// Time spent sampling the columns and formatting and streaming the rows [s].
  double sample_s() const { return std::chrono::duration<double>(sample_time_).count(); }

 private:
  void sample() {
    const auto t0 = Clock::now();
    sim_->series().sample();
    sample_time_ += Clock::now() - t0;
  }
  Simulation* sim_;
  std::int64_t per_row_;
  bool initial_pending_ = false;
  std::int64_t next_ = 0;
  Clock::duration sample_time_{};
};

// Wall time between consecutive post-ticks: the full cost of one substep (actions, integration,
// observers).
class SubstepTimer final : public StepObserver {
 public:
  /// Room for `substeps` durations, so that no reallocation lands inside a timed substep.
  void reserve(std::int64_t substeps) {
    durations_.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, substeps)));
  }
  void start() { last_ = Clock::now(); }
  void after_substep(const SubstepContext&) override {
    const auto now = Clock::now();
    durations_.push_back(std::chrono::duration<float, std::micro>(now - last_).count());
    last_ = now;
  }
  /// The q-quantile of the substep durations [us].
  double percentile_us(double q) {
    if (durations_.empty()) {
      return 0.0;
    }
    const std::size_t k =
        std::min(durations_.size() - 1, static_cast<std::size_t>(q * durations_.size()));
    std::nth_element(durations_.begin(), durations_.begin() + k, durations_.end());
    return durations_[k];
  }

 private:
  Clock::time_point last_{};
  std::vector<float> durations_;  // [us]
};

// The progress report on stderr. On a terminal: a bar redrawn in place (after the first second,
// at most four times a second), ended by a newline. Off a terminal (a log, a pipe, CI): one line
// every `interval_s` of wall time, so a long run shows it is alive without flooding the log.
class Progress {
 public:
  Progress(bool quiet, double interval_s, std::string label, double duration_s)
      : on_(!quiet),
        tty_(isatty(fileno(stderr)) != 0),
        interval_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s))),
        label_(std::move(label)),
        duration_s_(duration_s),
        t0_(Clock::now()),
        last_(t0_) {}
  void update(double t_s) {
    if (!on_) {
      return;
    }
    const auto now = Clock::now();
    if (tty_) {
      if (now - t0_ > std::chrono::seconds(1) && now - last_ > std::chrono::milliseconds(250)) {
        std::fprintf(stderr, "\r%s: t = %.1f / %.1f s", label_.c_str(), t_s, duration_s_);
        last_ = now;
        drawn_ = true;
      }
    } else if (now - last_ >= interval_) {
      const double wall = std::chrono::duration<double>(now - t0_).count();
      std::fprintf(stderr, "%s: t = %.1f / %.1f s (%.0f %%), %.0f s wall\n", label_.c_str(), t_s,
                   duration_s_, duration_s_ > 0 ? 100.0 * t_s / duration_s_ : 100.0, wall);
      std::fflush(stderr);
      last_ = now;
    }
  }
  /// Ends a bar drawn in place with its newline (also when the run stops by an exception).
  void finish() {
    if (drawn_) {
      std::fprintf(stderr, "\n");
      drawn_ = false;
    }
  }
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

 private:
  bool on_, tty_;
  Clock::duration interval_;
  std::string label_;
  double duration_s_;
  Clock::time_point t0_, last_;
  bool drawn_ = false;
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Extremes of the main channels, by column name.
nlohmann::ordered_json max_abs_of(const TimeSeries& ts) {
  nlohmann::ordered_json m = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < ts.names().size(); ++c) {
    const std::string& name = ts.names()[c];
    if (name == "t_s" || name == "state") {
      continue;
    }
    const TimeSeries::ColumnStats& st = ts.stats(static_cast<int>(c));
    if (st.any_finite) {
      m[name] = st.max_abs;
    }
  }
  return m;
}

// Scenario outcomes worth a key of their own: the surge excursion (UARRSI along the tanker's x
// from the contact point) and when the boom first disconnected.
void outcome_summary(const TimeSeries& ts, const EventLog& ev, nlohmann::ordered_json& summary) {
  const int dx = ts.index_of("dp_TB_uarrsi_x_m");
  if (dx >= 0) {
    const TimeSeries::ColumnStats& st = ts.stats(dx);
    const bool any = ts.rows() > 0 && !std::isnan(st.min);
    summary["surge_excursion_m"] = any ? std::max(std::abs(st.min), std::abs(st.max)) : 0.0;
    summary["surge_range_m"] = any ? st.max - st.min : 0.0;
  }
  nlohmann::ordered_json first_disconnect = nullptr;
  for (const auto& e : ev.events()) {
    if (e.event == "disconnect") {
      first_disconnect = {{"t_s", e.t_s}, {"cause", e.cause}};
      break;
    }
  }
  summary["first_disconnect"] = first_disconnect;
}

// A blown-up or NaN ownship state ends the run (checked once per chunk of steps, between t0_s and
// t1_s): the exception takes the staging folder with it, so nothing that looks complete is left.
void throw_if_not_finite(const RigidBodyState& s, const std::string& scenario, double t0_s,
                         double t1_s) {
  auto vec = [](const char* what, const Vec3& v) {
    char text[160];
    std::snprintf(text, sizeof text, "%s = (%g, %g, %g)", what, v.x(), v.y(), v.z());
    return std::string(text);
  };
  std::string part;
  if (!s.p_W_m.allFinite()) {
    part = vec("position p_W_m", s.p_W_m);
  } else if (!s.v_W_mps.allFinite()) {
    part = vec("velocity v_W_mps", s.v_W_mps);
  } else if (!s.R_W_OB.allFinite()) {
    part = "attitude R_W_OB (an entry is NaN or infinite)";
  } else if (!s.w_OB_radps.allFinite()) {
    part = vec("body rates w_OB_radps", s.w_OB_radps);
  } else {
    return;
  }
  char when[128];
  std::snprintf(when, sizeof when, "t = %.4f s (finite at t = %.4f s)", t1_s, t0_s);
  throw std::runtime_error(scenario + ": the ownship's state is not finite at " + when + ": " +
                           part + "; the run stops and no output is written");
}

// summary.json of a run of `spec` that has ended (r: its figures so far), up to the output costs
// and the peak memory, which the caller adds last.
nlohmann::ordered_json run_summary(const ScenarioSpec& spec, const Simulation& sim,
                                   const RunResult& r, bool time_substeps) {
  const bool binary = spec.simulation.output_format == SimulationSpec::OutputFormat::kBinary;
  nlohmann::ordered_json summary;
  summary["scenario"] = spec.name;
  summary["source_file"] = spec.source_file;
  summary["provenance"] = provenance_json(spec);
  summary["boom_model"] = nullptr;  // here for the key's place; Simulation::write_summary fills it
  summary["sim_time_s"] = r.sim_time_s;
  summary["steps"] = r.steps;
  summary["physics_rate_hz"] = spec.simulation.physics_rate_hz;
  summary["output_rate_hz"] = spec.simulation.output_rate_hz;
  summary["output_rows"] = sim.series().rows();
  summary["timeseries_file"] = binary ? "timeseries.json" : "timeseries.csv";
  summary["output_digits"] = spec.simulation.output_digits == 0
                                 ? nlohmann::ordered_json("shortest")
                                 : nlohmann::ordered_json(spec.simulation.output_digits);
  {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(sim.series().digest()));
    summary["timeseries_digest"] = hex;  // every sampled value bit for bit (TimeSeries::digest)
  }
  summary["wall_time_s"] = r.wall_time_s;
  summary["real_time_factor"] = r.real_time_factor;
  summary["startup_s"] = r.startup_s;
  if (time_substeps) {
    summary["substep_us_median"] = r.substep_us_median;
    summary["substep_us_p99"] = r.substep_us_p99;
  }
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : sim.events().events()) {
    events.push_back(
        {{"t_s", e.t_s}, {"event", e.event}, {"cause", e.cause}, {"details", e.details}});
  }
  summary["events"] = events;
  sim.write_summary(summary);
  outcome_summary(sim.series(), sim.events(), summary);
  summary["max_abs"] = max_abs_of(sim.series());
  return summary;
}

// v as timeseries.csv reads it back: its text with `digits` significant digits (0: the shortest
// that reads back to the same double), parsed. The shortest text differs from v only for zero,
// written "0" whatever its sign, and a NaN, written "nan".
double as_csv_reads(double v, int digits) {
  if (std::isnan(v)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (v == 0.0) {
    return 0.0;
  }
  if (digits == 0 || std::isinf(v)) {
    return v;
  }
  char text[kNumberTextMaxChars + 1];
  char* const end = write_number(text, v, digits);
  double parsed = 0.0;
  const std::from_chars_result res = std::from_chars(text, end, parsed);
  if (res.ec != std::errc{} || res.ptr != end) {
    *end = '\0';
    parsed = std::strtod(text, nullptr);  // a subnormal result, which from_chars may refuse
  }
  return parsed;
}

// The history the series kept, as its file would hold it (binary: the values as sampled).
void record_history(const TimeSeries& ts, bool binary, RunRecord* record) {
  record->names = ts.names();
  record->columns.assign(ts.names().size(), {});
  record->text.clear();
  for (std::size_t c = 0; c < ts.names().size(); ++c) {
    const int col = static_cast<int>(c);
    std::vector<double>& out = record->columns[c];
    out = ts.values(col);
    if (ts.is_text(col)) {
      record->text[col] = ts.texts(col);
    } else if (!binary) {
      // A value that repeats the one before it (a constant channel) reads back as it did.
      std::uint64_t last_bits = 0;
      double last_read = 0.0;
      bool have_last = false;
      for (double& v : out) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        if (!have_last || b != last_bits) {
          last_bits = b;
          last_read = as_csv_reads(v, ts.digits());
          have_last = true;
        }
        v = last_read;
      }
    }
  }
}

// The history read back from a binary time history, column by column.
void record_history(const RunTable& table, RunRecord* record) {
  record->names = table.names;
  record->columns.assign(table.names.size(), std::vector<double>(table.rows.size()));
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (std::size_t c = 0; c < table.names.size(); ++c) {
      record->columns[c][r] = table.rows[r][c];
    }
  }
  record->text = table.text;
}

}  // namespace

std::int64_t substeps_for(double duration_s, double rate_hz) {
  return static_cast<std::int64_t>(std::llround(duration_s * rate_hz));
}

RunResult run_scenario(const ScenarioSpec& spec, const RunOptions& options, RunRecord* record) {
  const bool write = !options.out_dir.empty();
  if (!write && !record) {
    throw std::invalid_argument("run_scenario: no output folder and no record to hold the run");
  }
  const auto t_start = Clock::now();
  // Build (and so validate) everything before the output folder exists.
  Simulation sim(spec);
  if (!options.quiet) {
    for (const Event& e : sim.events().events()) {
      if (e.event == "warning") {
        std::fprintf(stderr, "boomsim: warning: %s: %s\n", spec.name.c_str(), e.details.c_str());
      }
    }
  }
  std::optional<OutputDir> out;
  if (write) {
    out.emplace(options.out_dir);
  }
  const bool binary = spec.simulation.output_format == SimulationSpec::OutputFormat::kBinary;
  const char* const history_file = binary ? "timeseries.bin" : "timeseries.csv";
  // The rows go to the staging folder as they are sampled, and nothing of the history is kept;
  // unless a record is to hold them: then the CSV text is written from the rows kept, and the
  // binary time history (whose text codes are given as it streams) is read back from its file.
  const bool stream = write && (!record || binary);
  std::optional<OutputFile> history;
  if (stream) {
    history.emplace(out->file(history_file));
    if (binary) {
      sim.series().stream_binary_to(&*history);
    } else {
      sim.series().stream_to(&*history);
    }
  }
  World& world = sim.world();
  Recorder recorder(&sim,
                    std::llround(spec.simulation.physics_rate_hz / spec.simulation.output_rate_hz));
  world.add_observer(&recorder);
  const std::int64_t total =
      substeps_for(spec.simulation.duration_s, spec.simulation.physics_rate_hz);
  SubstepTimer timer;
  if (options.time_substeps) {
    timer.reserve(total);
    world.add_observer(&timer);
  }

  Progress progress(options.quiet, options.progress_interval_s,
                    options.progress_label.empty() ? spec.name : options.progress_label,
                    spec.simulation.duration_s);
  const auto t0 = Clock::now();
  recorder.start();
  timer.start();
  // Step in chunks of about 1/10 s of simulated time so that an interrupt is seen promptly.
  const std::int64_t chunk =
      std::max<std::int64_t>(1, substeps_for(0.1, spec.simulation.physics_rate_hz));
  while (world.substeps() < total) {
    if (options.interrupt && options.interrupt->load()) {
      world.remove_observer(&recorder);
      world.remove_observer(&timer);
      throw RunInterrupted();
    }
    const double t_chunk_s = world.time_s();
    sim.step(std::min(chunk, total - world.substeps()));
    throw_if_not_finite(sim.body().state(), spec.name, t_chunk_s, world.time_s());
    if (t_chunk_s == 0.0) {
      sim.refuse_start_inside_boom();
    }
    progress.update(world.time_s());
  }
  recorder.finish();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double sample_s = recorder.sample_s();
  progress.finish();
  world.remove_observer(&recorder);
  world.remove_observer(&timer);

  RunResult r;
  r.steps = world.substeps();
  r.sim_time_s = world.time_s();
  r.wall_time_s = wall;
  r.real_time_factor = wall > 0 ? r.sim_time_s / wall : 0.0;
  r.startup_s = std::chrono::duration<double>(t0 - t_start).count();
  r.substep_us_median = timer.percentile_us(0.5);
  r.substep_us_p99 = timer.percentile_us(0.99);

  const auto t_write = Clock::now();
  if (write) {
    if (stream) {
      sim.series().finish_stream();
      history->close();
    } else {
      write_text_file(out->file(history_file), sim.series().to_csv());
    }
    if (binary) {
      write_text_file(out->file("timeseries.json"),
                      describe_binary_time_history(sim.series(), history_file).dump(2) + "\n");
    }
    write_text_file(out->file("events.csv"), sim.events().to_csv());
    write_text_file(out->file(kResolvedScenarioFile), resolved_scenario_yaml(spec));
  }
  nlohmann::ordered_json summary = run_summary(spec, sim, r, options.time_substeps);
  r.peak_rss_mb = peak_rss_mb();
  summary["peak_rss_mb"] = r.peak_rss_mb;
  const double after_s = std::chrono::duration<double>(Clock::now() - t_write).count();
  // All the output costs: sampling, formatting and streaming the rows during the run, then the
  // rest of the files; and their share of the whole run (start-up, stepping, writing).
  r.output_s = sample_s + after_s;
  summary["output_write_s"] = r.output_s;
  summary["output_sample_s"] = sample_s;
  summary["output_fraction"] = r.output_s / (r.startup_s + r.wall_time_s + after_s);
  if (write) {
    write_text_file(out->file("summary.json"),
                    summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
  if (record) {
    if (stream) {
      record_history(read_binary_time_history(out->file("timeseries.json")), record);
    } else {
      record_history(sim.series(), binary, record);
    }
    record->events = sim.events().events();
    record->summary = std::move(summary);
  }
  if (write) {
    out->commit();
  }
  return r;
}

}  // namespace aar
