// One plan (and validation) per object on threads, the per-object files and the summaries.
#include "quadgrasp/batch/batch.hpp"
#include "quadgrasp/mesh/hash.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "quadgrasp/core/error.hpp"
#include "quadgrasp/mesh/report.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/output/candidates_json.hpp"
#include "quadgrasp/output/json.hpp"
#include "quadgrasp/output/plan_json.hpp"
#include "quadgrasp/output/validation_context.hpp"
#include "quadgrasp/simulation/from_plan.hpp"

// std::optional<double> as a number or null (nlohmann 3.11 has no serializer for it).
template <>
struct nlohmann::adl_serializer<std::optional<double>> {
  static void to_json(json& j, const std::optional<double>& v) { j = v ? json(*v) : json(nullptr); }
  static void from_json(const json& j, std::optional<double>& v) {
    v = j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
  }
};

namespace quadgrasp {

// The summary row's JSON (summary.jsonl, <name>.result.json): the fields by their names.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BatchRow, file, name, status, resumed, faces, surfaces, feasible,
                                   top_kind, top_width, top_score, top_class, verdict, load_s,
                                   plan_s, validate_s, total_s, error, input_hash)

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Written to a temporary name and renamed, so an interrupted run never leaves a half file
// that --resume would trust.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(tmp.string(), "cannot open output file for writing");
    out << text;
    if (!out) throw InputError(tmp.string(), "writing the output file failed");
  }
  fs::rename(tmp, path);
}

// An earlier run's result file, or nothing when it is missing or unreadable (then the object
// is planned again).
std::optional<BatchRow> read_result(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in).get<BatchRow>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

struct ValidationOutput {
  std::string json;
  std::string verdict;  ///< the best grasp's: "held K/N"
};

ValidationOutput validate_object(const ObjectModel& object, const MeshReport& report,
                                 const Plan& plan, const BatchOptions& o) {
  const std::vector<GraspPose> grasps = grasp_poses(plan, o.validate_top);
  if (grasps.empty()) return {"", ""};
  const ValidationScene scene = build_validation_scene(object, o.gripper, o.validation);
  const std::vector<GraspValidation> results = validate_grasps(scene, grasps, o.directions, 1);
  const ValidationContext context =
      make_validation_context(report, o.gripper, scene, o.validation, "plan");
  ValidationOutput out;
  out.json = dump_json(validation_to_json(results, context));
  const GraspValidation& best = results.front();
  int held = 0;
  for (const DirectionResult& d : best.directions) held += d.result == ValidationOutcome::kHeld;
  out.verdict = "held " + std::to_string(held) + "/" + std::to_string(best.directions.size());
  return out;
}

// Plans one object and writes its files; a failure is recorded in the row.
BatchRow run_object(const BatchInput& in, const BatchOptions& o, const std::string& settings) {
  const auto start = Clock::now();
  const fs::path dir(o.out_dir);
  BatchRow row;
  row.file = in.path;
  row.name = in.name;
  row.status = "ok";
  try {
    row.input_hash = batch_input_hash(in.path, settings);
    if (o.resume) {
      std::optional<BatchRow> done = read_result(dir / (in.name + ".result.json"));
      if (done && done->status == "ok" && done->input_hash == row.input_hash &&
          fs::exists(dir / (in.name + ".plan.json"))) {
        done->resumed = true;
        return *done;
      }
    }
    const LoadedMesh loaded = load_mesh(in.path, o.load);
    const Topology topology = compute_topology(loaded.mesh);
    const MeshReport report = describe_mesh(loaded, topology, o.density);
    row.faces = report.faces;
    row.load_s = seconds_since(start);
    if (!(report.mass.mass > 0.0) && !o.plan.mass)
      throw InputError(report.load.file,
                       "the mesh encloses no volume, so its mass is unknown: give --mass");
    const auto plan_start = Clock::now();
    // Built once: planning and validation read the same model.
    ObjectModelOptions model_options;
    model_options.density = o.density;
    model_options.mass = o.plan.mass;
    model_options.with_hull = o.validate;
    const ObjectModel object =
        build_object_model(loaded.mesh, topology, report.mass, model_options);
    Plan plan = plan_grasps(object, o.gripper, o.plan);
    row.plan_s = seconds_since(plan_start);
    plan.timing.load_s = row.load_s;
    plan.timing.total_s = seconds_since(start);
    row.surfaces = static_cast<int>(plan.segmentation.surfaces.size());
    row.feasible = plan.feasible_count();
    if (!plan.grasps.empty() && plan.grasps.front().candidate.feasible()) {
      const PlannedGrasp& best = plan.grasps.front();
      row.top_kind = to_string(best.candidate.kind);
      row.top_width = best.candidate.width;
      row.top_score = best.score();
      if (best.rating) row.top_class = best.rating->holds_weight ? "holds" : "does_not_hold";
    }
    PlanJsonOptions json_options;
    json_options.hand_frame = o.hand_frame;
    json_options.mesh_hash = mesh_hash(loaded.mesh);
    const std::string plan_text = dump_json(to_json(plan, report, o.gripper, json_options));
    constexpr double kBytesPerMegabyte = 1e6;
    if (o.max_output_mb > 0.0 &&
        static_cast<double>(plan_text.size()) > o.max_output_mb * kBytesPerMegabyte)
      throw WorkLimitError(
          in.path + ": the plan JSON would be " +
          std::to_string(static_cast<long long>(plan_text.size() / kBytesPerMegabyte)) +
          " MB, more than --max-output-mb");
    write_atomically(dir / (in.name + ".plan.json"), plan_text);
    if (o.validate) {
      const auto validate_start = Clock::now();
      const ValidationOutput v = validate_object(object, report, plan, o);
      row.validate_s = seconds_since(validate_start);
      row.verdict = v.verdict;
      if (!v.json.empty()) write_atomically(dir / (in.name + ".validation.json"), v.json);
    }
  } catch (const std::exception& e) {
    row.status = "failed";
    row.error = e.what();
  }
  row.total_s = seconds_since(start);
  try {
    write_atomically(dir / (in.name + ".result.json"), batch_row_json(row) + "\n");
  } catch (const std::exception& e) {
    row.status = "failed";
    row.error = e.what();
  }
  return row;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v).dump() : std::string();
}

}  // namespace

std::string batch_row_json(const BatchRow& row) { return nlohmann::json(row).dump(); }

std::string batch_csv_header() {
  return "file,name,status,resumed,faces,surfaces,feasible,top_kind,top_width,top_score,"
         "top_class,verdict,load_s,plan_s,validate_s,total_s,error,input_hash";
}

std::string batch_csv_line(const BatchRow& r) {
  std::ostringstream s;
  s << csv_field(r.file) << ',' << csv_field(r.name) << ',' << r.status << ','
    << (r.resumed ? "true" : "false") << ',' << r.faces << ',' << r.surfaces << ',' << r.feasible
    << ',' << r.top_kind << ',' << csv_number(r.top_width) << ',' << csv_number(r.top_score) << ','
    << r.top_class << ',' << r.verdict << ',' << csv_number(r.load_s) << ',' << csv_number(r.plan_s)
    << ',' << csv_number(r.validate_s) << ',' << csv_number(r.total_s) << ',' << csv_field(r.error)
    << ',' << r.input_hash;
  return s.str();
}

std::string batch_settings_text(const BatchOptions& o) {
  nlohmann::json j;
  j["schema_version"] = kPlanSchemaVersion;
  j["gripper"] = to_json(o.gripper);
  j["hand_frame"] = o.hand_frame ? o.hand_frame->name : "";
  j["unit"] = o.load.unit ? to_string(*o.load.unit) : "";
  j["scale"] = o.load.scale;
  j["max_faces"] = o.load.max_faces;
  j["density"] = o.density;
  j["tolerance"] = o.plan.segmentation.tolerance;
  j["validate"] = o.validate;
  if (o.validate) {
    j["validate_top"] = o.validate_top;
    j["directions"] = o.directions;
    j["validation"] = to_json(o.validation);
  }
  return j.dump();
}

BatchResult run_batch(const std::vector<BatchInput>& inputs, const BatchOptions& options,
                      const BatchProgress& progress) {
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir))
    throw InputError(options.out_dir, "cannot create the output folder");
  const std::string settings = batch_settings_text(options);
  BatchResult result;
  result.rows.resize(inputs.size());
  std::atomic<size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  auto worker = [&]() {
    for (size_t i = next++; i < inputs.size(); i = next++) {
      BatchRow row = run_object(inputs[i], options, settings);
      const std::lock_guard<std::mutex> lock(report_mutex);
      result.rows[i] = std::move(row);
      ++done;
      if (progress) progress(done, static_cast<int>(inputs.size()), result.rows[i]);
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(inputs.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();

  std::string csv = batch_csv_header() + "\n", jsonl;
  for (const BatchRow& r : result.rows) {
    csv += batch_csv_line(r) + "\n";
    jsonl += batch_row_json(r) + "\n";
    result.failed += r.status != "ok";
    result.resumed += r.resumed;
  }
  const std::string stem = options.shard_count > 1
                               ? "summary.shard-" + std::to_string(options.shard_index) + "-of-" +
                                     std::to_string(options.shard_count)
                               : std::string("summary");
  write_atomically(fs::path(options.out_dir) / (stem + ".csv"), csv);
  write_atomically(fs::path(options.out_dir) / (stem + ".jsonl"), jsonl);
  return result;
}

}  // namespace quadgrasp
