// Batch planning over many meshes: which files, which shard, what is already done, and one
// plan (and validation) per object, run on threads.
//
// Input: input specs (mesh files, folders searched recursively for the extensions the loader
// reads, glob patterns, or list files: a file of another extension holding one path a line,
// relative to the list file, `#` comments), BatchOptions. Output: per object
// DIR/<name>.plan.json (what `quadgrasp plan --out` writes), with validation
// DIR/<name>.validation.json, and DIR/<name>.result.json (its summary row with the input's
// hash, written last, so its presence means the object is complete); DIR/summary.csv and
// DIR/summary.jsonl (one row per object of the run, in input order). With a shard I/N the
// summaries are summary.shard-I-of-N.{csv,jsonl}, so shards can share one DIR.
//
// Object names: the path relative to the deepest folder holding every input, without the
// extension, '/' -> "__" (ycb/003_cracker_box/nontextured.stl -> 003_cracker_box__nontextured);
// names that still collide keep their extension (..._nontextured_stl). Determinism: inputs
// are sorted and de-duplicated before sharding, every object's files depend only on the
// object, and the summaries are written in input order, so any --jobs gives the same files
// (only the *_s timing fields differ between runs).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadgrasp/gripper/gripper.hpp"
#include "quadgrasp/gripper/hand_frame.hpp"
#include "quadgrasp/mesh/load.hpp"
#include "quadgrasp/plan/plan.hpp"
#include "quadgrasp/simulation/validate.hpp"

namespace quadgrasp {

/// Exit status of `quadgrasp batch` when at least one object failed (the others finished).
inline constexpr int kExitBatchFailures = 7;

/// One mesh of a batch: its path and output name (see the top).
struct BatchInput {
  std::string path;
  std::string name;
};

/// Expands input specs into sorted, de-duplicated meshes with unique names. Throws InputError
/// for a spec that names nothing (a missing path, a glob without matches, an unreadable list).
std::vector<BatchInput> collect_batch_inputs(const std::vector<std::string>& specs);

/// Shard `index` of `count` (0 <= index < count): the inputs at positions i with
/// i % count == index. The shards of one count partition the inputs.
std::vector<BatchInput> shard_inputs(const std::vector<BatchInput>& inputs, int index, int count);

/// Parses "I/N" (0 <= I < N); throws ConfigError otherwise.
std::pair<int, int> parse_shard(const std::string& text);

/// FNV-1a 64-bit hash of a file's bytes and the settings text, as 16 hex digits (change
/// detection for --resume, not a cryptographic digest). Throws InputError if unreadable.
std::string batch_input_hash(const std::string& path, const std::string& settings);

struct BatchOptions {
  std::string out_dir;
  Gripper gripper;
  std::optional<HandFrame> hand_frame;
  LoadOptions load;
  double density = 1000.0;  ///< kg/m^3
  PlanOptions plan;
  bool validate = false;
  int validate_top = 1;  ///< best feasible grasps tested per object
  int directions = 6;    ///< gravity directions per grasp
  ValidationSettings validation;
  double max_output_mb = 0.0;  ///< a larger plan JSON fails its object (WorkLimitError); 0: none
  int jobs = 1;
  bool resume = false;
  int shard_index = 0;
  int shard_count = 1;
};

/// One object's summary row.
struct BatchRow {
  std::string file;
  std::string name;
  std::string status;    ///< "ok" or "failed"
  bool resumed = false;  ///< taken from an earlier run's result (--resume)
  int faces = 0;
  int surfaces = 0;
  int feasible = 0;
  std::string top_kind;             ///< best grasp's kind; "" without a feasible grasp
  std::optional<double> top_width;  ///< m
  std::optional<double> top_score;
  std::string top_class;  ///< "holds" / "does_not_hold" (its weight, every orientation); ""
  std::string verdict;    ///< validation of the best grasp: "held 6/6"; "" without --validate
  double load_s = 0.0, plan_s = 0.0, validate_s = 0.0, total_s = 0.0;
  std::string error;       ///< the message for a failed object
  std::string input_hash;  ///< batch_input_hash of the file and the settings
};

struct BatchResult {
  std::vector<BatchRow> rows;  ///< input order
  int failed = 0;
  int resumed = 0;
};

/// Called after each object (from worker threads, serialised): done so far, total, the row.
using BatchProgress = std::function<void(int done, int total, const BatchRow& row)>;

/// Plans every input (see the top); creates out_dir. An object's failure (bad mesh, no
/// volume, ...) is recorded in its row and the others go on. Throws InputError if out_dir
/// cannot be created or a summary cannot be written.
BatchResult run_batch(const std::vector<BatchInput>& inputs, const BatchOptions& options,
                      const BatchProgress& progress = {});

/// The settings text hashed with each input: everything that changes an object's outputs.
std::string batch_settings_text(const BatchOptions& options);

/// The summary row as JSON (summary.jsonl's lines) and the CSV header and line.
std::string batch_row_json(const BatchRow& row);
std::string batch_csv_header();
std::string batch_csv_line(const BatchRow& row);

}  // namespace quadgrasp
