// `quadgrasp batch INPUT... --out DIR [--jobs N] [--resume] [--shard I/N] [--validate]`:
// plans many meshes (library: quadgrasp/batch/batch.hpp), with progress on stderr.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "common.hpp"
#include "quadgrasp/batch/batch.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/load.hpp"

namespace quadgrasp::cli {
namespace {

constexpr int kProgressBarWidth = 30;

// A bar with rate and ETA on a terminal (redrawn in place), one plain line per object
// otherwise (logs, CI).
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}

  void operator()(int done, int total, const BatchRow& row) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double eta = rate > 0.0 ? (total - done) / rate : 0.0;
    std::ostringstream s;
    s << std::fixed << std::setprecision(2);
    if (tty_) {
      const int filled = total > 0 ? kProgressBarWidth * done / total : kProgressBarWidth;
      s << "\rbatch [" << std::string(static_cast<size_t>(filled), '#')
        << std::string(static_cast<size_t>(kProgressBarWidth - filled), '.') << "] " << done << "/"
        << total << "  " << rate << " obj/s  ETA " << std::setprecision(0) << eta << " s  "
        << (row.status == "ok" ? "" : "(" + row.name + " failed) ") << "\033[K";
      if (done == total) s << "\n";
    } else {
      s << "batch: " << done << "/" << total << " " << row.name << ": " << row.status
        << (row.resumed ? " (resumed)" : "") << ", " << row.total_s << " s, " << rate
        << " obj/s, ETA " << std::setprecision(0) << eta << " s";
      if (!row.error.empty()) s << ": " << row.error;
      s << "\n";
    }
    std::cerr << s.str() << std::flush;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool tty_;
  Clock::time_point start_;
};

}  // namespace

void register_batch_command(CLI::App& app, std::vector<CommandRunner>& runners) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out;
    std::string unit;
    double scale = 1.0;
    double density = kDefaultDensity;
    long max_faces = kDefaultMaxFaces;
    std::string gripper = kDefaultGripperPreset;
    std::string hand_frame;
    double tolerance = kDefaultSegmentationTolerance;
    bool validate = false;
    int validate_top = 1;
    int directions = 6;
    double grip_force = -1.0;
    int jobs = 1;
    bool resume = false;
    std::string shard;
    WorkLimits limits;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "Plan many meshes (folders, globs, list files): per object the plan JSON in --out, "
      "summary.csv and summary.jsonl");
  command
      ->add_option("inputs", o->inputs,
                   "Mesh files, folders (searched recursively), globs "
                   "or list files (.txt/.lst/.list: one path a line)")
      ->required();
  command->add_option("--out,-o", o->out, "Output folder (created)")->required();
  command
      ->add_option("--unit", o->unit, "Length unit of every mesh file: m, cm, mm or in (default m)")
      ->check(CLI::IsMember({"m", "cm", "mm", "in"}));
  command->add_option("--scale", o->scale, "Extra scale factor after the unit")
      ->check(positive_finite());
  command->add_option("--density", o->density, "Object density, kg/m^3 (default 1000)")
      ->check(positive_finite());
  command
      ->add_option("--max-faces", o->max_faces,
                   "Refuse meshes with more triangles; 0: no "
                   "limit (default 5000000)")
      ->check(non_negative_finite());
  add_gripper_option(*command, o->gripper);
  add_hand_frame_option(*command, o->hand_frame);
  add_tolerance_option(*command, o->tolerance);
  add_work_limit_options(*command, o->limits);
  command->add_flag("--validate", o->validate,
                    "Also validate the best grasps in MuJoCo (<name>.validation.json)");
  command->add_option("--validate-top", o->validate_top, "Grasps validated per object (default 1)")
      ->check(positive_finite());
  command->add_option("--directions", o->directions, "Gravity directions per grasp (default 6)")
      ->check(positive_finite());
  command
      ->add_option("--grip-force", o->grip_force,
                   "Validation grip force per finger, N "
                   "(default: the gripper's)")
      ->check(positive_finite());
  command->add_option("--jobs,-j", o->jobs, "Objects planned at once, threads (default 1)")
      ->check(positive_finite());
  command->add_flag("--resume", o->resume,
                    "Skip objects whose result in --out matches the input's hash and settings");
  command->add_option("--shard", o->shard,
                      "Plan only shard I of N (I/N, 0-based): objects at positions i with "
                      "i mod N = I of the sorted inputs");
  runners.push_back([command, o]() {
    if (!command->parsed()) return -1;
    BatchOptions options;
    options.out_dir = o->out;
    options.gripper = load_gripper(o->gripper);
    if (!o->hand_frame.empty()) options.hand_frame = hand_frame(o->hand_frame, options.gripper);
    if (!o->unit.empty()) options.load.unit = parse_length_unit(o->unit);
    options.load.scale = o->scale;
    options.load.max_faces = o->max_faces;
    options.density = o->density;
    options.plan.segmentation.tolerance = o->tolerance;
    options.plan.candidates = o->limits.candidate_options();  // a hit fails that object only
    options.validate = o->validate;
    options.validate_top = o->validate_top;
    options.directions = o->directions;
    options.validation.grip_force = o->grip_force;
    options.max_output_mb = o->limits.max_output_mb;
    options.jobs = o->jobs;
    options.resume = o->resume;
    if (!o->shard.empty()) {
      try {
        std::tie(options.shard_index, options.shard_count) = parse_shard(o->shard);
      } catch (const ConfigError& e) {
        std::cerr << "quadgrasp: error: " << e.what() << "\n";
        return static_cast<int>(kExitUsage);
      }
    }
    const std::vector<BatchInput> all = collect_batch_inputs(o->inputs);
    const std::vector<BatchInput> inputs =
        shard_inputs(all, options.shard_index, options.shard_count);
    std::cerr << "batch: " << inputs.size() << " objects";
    if (options.shard_count > 1)
      std::cerr << " (shard " << options.shard_index << "/" << options.shard_count << " of "
                << all.size() << ")";
    std::cerr << ", " << options.jobs << " job(s), output in " << options.out_dir << "\n";
    ProgressPrinter printer;
    const BatchResult result = run_batch(inputs, options, std::ref(printer));
    std::cerr << "batch: " << inputs.size() - static_cast<size_t>(result.failed) << " of "
              << inputs.size() << " objects planned (" << result.resumed
              << " from an earlier run)\n";
    if (result.failed > 0) {
      std::cerr << "quadgrasp: error: batch: " << result.failed << " of " << inputs.size()
                << " objects failed (their errors are in the summary)\n";
      return kExitBatchFailures;
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace quadgrasp::cli
