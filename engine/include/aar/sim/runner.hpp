#pragma once
/// @file runner.hpp
/// Runs a scenario end to end: builds the world, steps it at the physics rate, records at the
/// output rate, and writes timeseries.csv and summary.json atomically into the output folder, or
/// hands them back in memory (RunRecord), or both.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "aar/output/events.hpp"
#include "aar/scenario/scenario.hpp"

namespace aar {

struct RunOptions {
  /// Where the outputs go. Empty: nowhere (only with a RunRecord, which then holds them).
  std::filesystem::path out_dir;
  bool quiet = false;  ///< no progress line
  /// Progress on stderr: on a terminal a bar redrawn in place; otherwise (a log, a pipe) one line
  /// every progress_interval_s of wall time [s], > 0.
  double progress_interval_s = 5.0;
  std::string progress_label;  ///< names the run in the progress lines (default: the scenario)
  const std::atomic<bool>* interrupt = nullptr;  ///< set asynchronously to stop the run
  bool time_substeps = false;  ///< time each substep (median and p99 in the summary)
};

struct RunResult {
  std::int64_t steps = 0;  ///< internal physics substeps taken
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;   ///< sim_time / wall_time
  double startup_s = 0.0;          ///< wall time from the start of the run to the first step
  double substep_us_median = 0.0;  ///< with RunOptions::time_substeps
  double substep_us_p99 = 0.0;
  double peak_rss_mb = 0.0;  ///< the process's peak resident memory
  /// Wall time spent on outputs: sampling, formatting and streaming the rows during the run
  /// (also part of wall_time_s), and writing the other files after it.
  double output_s = 0.0;
};

/// Thrown when RunOptions::interrupt was set; nothing is left in the output folder.
struct RunInterrupted : std::runtime_error {
  RunInterrupted() : std::runtime_error("run interrupted; no output written") {}
};

/// A run's outputs held in memory: what its folder's files hold (the Python module's run).
struct RunRecord {
  /// The time history's column names, in order, and each column's values as its file holds them:
  /// as timeseries.csv reads back (the CSV text's number of digits; zero of either sign as +0) or,
  /// with the binary time history, as they were sampled. A text column is NaN here.
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  /// The texts of the text columns (the latch state `state`), by column index.
  std::map<int, std::vector<std::string>> text;
  std::vector<Event> events;       ///< events.csv
  nlohmann::ordered_json summary;  ///< summary.json
};

/// Number of internal substeps for a duration at a rate (rounded to the nearest whole step).
std::int64_t substeps_for(double duration_s, double rate_hz);

/// Runs the scenario and writes its folder into options.out_dir (when not empty); with `record`,
/// also returns everything the folder holds in it (and then out_dir may be empty: nothing is
/// written). std::invalid_argument with neither.
RunResult run_scenario(const ScenarioSpec& spec, const RunOptions& options,
                       RunRecord* record = nullptr);

}  // namespace aar
