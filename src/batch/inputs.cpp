// Which meshes a batch plans: expanding folders, globs and list files; shards; input hashes.
#include <glob.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "quadgrasp/batch/batch.hpp"
#include "quadgrasp/core/error.hpp"

namespace quadgrasp {
namespace {

namespace fs = std::filesystem;

// Extensions that make an explicitly named file a list of paths rather than a mesh.
constexpr std::array<const char*, 3> kListExtensions = {"txt", "lst", "list"};

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_glob(const std::string& spec) { return spec.find_first_of("*?[") != std::string::npos; }

void add_folder(const fs::path& dir, const std::set<std::string>& mesh_exts,
                std::vector<fs::path>& out) {
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && mesh_exts.count(lower_extension(e.path())))
      found.push_back(e.path());
  }
  out.insert(out.end(), found.begin(), found.end());
}

void add_spec(const std::string& spec, const fs::path& base, const std::set<std::string>& mesh_exts,
              std::vector<fs::path>& out, int depth);

void add_list_file(const fs::path& list, const std::set<std::string>& mesh_exts,
                   std::vector<fs::path>& out, int depth) {
  std::ifstream in(list);
  if (!in) throw InputError(list.string(), "cannot open the list file");
  std::string line;
  while (std::getline(in, line)) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const size_t last = line.find_last_not_of(" \t\r");
    add_spec(line.substr(first, last - first + 1), list.parent_path(), mesh_exts, out, depth + 1);
  }
}

void add_spec(const std::string& spec, const fs::path& base, const std::set<std::string>& mesh_exts,
              std::vector<fs::path>& out, int depth) {
  // A list naming itself (or a cycle) would recurse forever; lists of lists are rare.
  constexpr int kMaxListDepth = 8;
  if (depth > kMaxListDepth) throw InputError(spec, "list files nested too deeply");
  fs::path p(spec);
  if (p.is_relative() && !base.empty()) p = base / p;
  if (is_glob(spec)) {
    glob_t g{};
    const int rc = ::glob(p.string().c_str(), 0, nullptr, &g);
    std::vector<fs::path> matches;
    if (rc == 0)
      for (size_t i = 0; i < g.gl_pathc; ++i) matches.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (matches.empty()) throw InputError(spec, "the pattern matches no file");
    for (const fs::path& m : matches) {
      if (fs::is_directory(m))
        add_folder(m, mesh_exts, out);
      else
        out.push_back(m);
    }
    return;
  }
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    add_folder(p, mesh_exts, out);
    return;
  }
  if (!fs::exists(p, ec)) throw InputError(p.string(), "no such file or folder");
  const std::string ext = lower_extension(p);
  if (std::find(kListExtensions.begin(), kListExtensions.end(), ext) != kListExtensions.end())
    add_list_file(p, mesh_exts, out, depth);
  else
    out.push_back(p);  // a mesh; an unknown format fails when it is loaded, in its row
}

// '/' -> "__": the object's name as one file name.
std::string flatten_path(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '/' ? std::string("__") : std::string(1, c);
  return out;
}

}  // namespace

std::vector<BatchInput> collect_batch_inputs(const std::vector<std::string>& specs) {
  const std::vector<std::string> exts = supported_mesh_extensions();
  const std::set<std::string> mesh_exts(exts.begin(), exts.end());
  std::vector<fs::path> paths;
  for (const std::string& spec : specs) add_spec(spec, {}, mesh_exts, paths, 0);

  // Sorted by absolute path, each file once.
  std::map<std::string, fs::path> unique;
  for (const fs::path& p : paths) unique.emplace(fs::absolute(p).lexically_normal().string(), p);
  if (unique.empty()) return {};

  // The deepest folder holding every input.
  fs::path common = fs::path(unique.begin()->first).parent_path();
  for (const auto& [abs, p] : unique) {
    while (!common.empty() && fs::path(abs).lexically_relative(common).string().rfind("..", 0) == 0)
      common = common.parent_path();
  }
  std::vector<BatchInput> inputs;
  std::map<std::string, int> name_count;
  for (const auto& [abs, p] : unique) {
    const fs::path rel = fs::path(abs).lexically_relative(common);
    BatchInput in{p.string(), flatten_path((rel.parent_path() / rel.stem()).string())};
    ++name_count[in.name];
    inputs.push_back(in);
  }
  for (BatchInput& in : inputs) {
    if (name_count[in.name] > 1) in.name.append(1, '_').append(lower_extension(in.path));
  }
  return inputs;
}

std::vector<BatchInput> shard_inputs(const std::vector<BatchInput>& inputs, int index, int count) {
  std::vector<BatchInput> shard;
  for (size_t i = 0; i < inputs.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(count)) == index) shard.push_back(inputs[i]);
  return shard;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  int index = -1, count = 0;
  try {
    size_t used = 0;
    if (slash != std::string::npos) {
      index = std::stoi(text.substr(0, slash), &used);
      if (used != slash) index = -1;
      count = std::stoi(text.substr(slash + 1), &used);
      if (used != text.size() - slash - 1) count = 0;
    }
  } catch (const std::exception&) {
    index = -1;
  }
  if (index < 0 || count <= 0 || index >= count)
    throw ConfigError("--shard: '" + text + "' is not I/N with 0 <= I < N (e.g. 0/4)");
  return {index, count};
}

std::string batch_input_hash(const std::string& path, const std::string& settings) {
  // FNV-1a, 64 bit (Fowler, Noll, Vo): offset basis and prime from the reference.
  constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
  constexpr std::uint64_t kFnvPrime = 1099511628211ull;
  std::uint64_t h = kFnvOffset;
  auto add = [&h](const char* data, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(data[i]);
      h *= kFnvPrime;
    }
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    add(buffer.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path, "reading the file failed");
  add(settings.data(), settings.size());
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

}  // namespace quadgrasp
