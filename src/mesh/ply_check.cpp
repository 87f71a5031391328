#include "ply_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <vector>

namespace quadgrasp::detail {
namespace {

std::size_t type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;   // binary: bytes per element, lists counted as empty
  std::uint64_t min_tokens = 0;  // ascii: numbers per element, lists counted as empty
};

std::vector<std::string> words_of(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool is_count(const std::string& word) {
  return !word.empty() && word.size() <= 19 &&
         word.find_first_not_of("0123456789") == std::string::npos;
}

// What is wrong with one header line (its words), by the PLY grammar (Turk, "The PLY
// polygon file format"): nullopt when it is well formed.
std::optional<std::string> line_problem(const std::vector<std::string>& w, bool first) {
  if (first) {
    if (w.size() == 1 && w[0] == "ply") return std::nullopt;
    return std::string("the first line must be 'ply'");
  }
  const std::string& keyword = w[0];
  if (keyword == "comment" || keyword == "obj_info") return std::nullopt;
  if (keyword == "format") {
    const bool known =
        w.size() == 3 &&
        (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian") &&
        w[2] == "1.0";
    if (known) return std::nullopt;
    return std::string(
        "the format must be ascii, binary_little_endian or binary_big_endian, version 1.0");
  }
  if (keyword == "element") {
    if (w.size() == 3 && is_count(w[2])) return std::nullopt;
    return std::string("an element needs a name and a count");
  }
  if (keyword == "property") {
    if (w.size() == 3 && type_size(w[1]) > 0) return std::nullopt;
    if (w.size() == 5 && w[1] == "list" && type_size(w[2]) > 0 && type_size(w[3]) > 0)
      return std::nullopt;
    return std::string("a property needs a known type and a name");
  }
  std::string problem(1, '\'');  // built by appending: GCC 12 warns (-Wrestrict) on "'" + s
  problem.append(keyword, 0, 32).append("' is not a header keyword");
  return problem;
}

// Every header line up to end_header is well formed.
std::optional<std::string> header_problem(std::string_view bytes) {
  std::size_t start = 0;
  bool first = true;
  for (int number = 1; start < bytes.size(); ++number) {
    std::size_t stop = bytes.find('\n', start);
    if (stop == std::string_view::npos) stop = bytes.size();
    const std::string_view line = bytes.substr(start, stop - start);
    start = stop + 1;
    // Assimp splits header lines at spaces only: a vertical tab before end_header hid it
    // (found by fuzz_load_mesh), so control characters are refused outright.
    const auto control = std::find_if(line.begin(), line.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r';
    });
    if (control != line.end())
      return "PLY header line " + std::to_string(number) + ": a control character";
    const std::vector<std::string> words = words_of(line);
    if (words.empty()) continue;
    if (words[0] == "end_header") return std::nullopt;
    if (const auto problem = line_problem(words, first))
      return "PLY header line " + std::to_string(number) + ": " + *problem;
    first = false;
  }
  return "PLY header has no end_header line";
}

std::optional<std::string> body_shortfall(std::string_view bytes) {
  constexpr std::string_view kEnd = "end_header";
  const std::size_t end = bytes.find(kEnd);
  if (bytes.substr(0, 3) != "ply" || end == std::string_view::npos) return std::nullopt;
  std::size_t body = bytes.find('\n', end);
  if (body == std::string_view::npos)
    body = bytes.size();
  else
    ++body;

  std::istringstream header{std::string(bytes.substr(0, end))};
  std::string line;
  std::string format;
  std::vector<Element> elements;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element e;
      words >> e.name >> e.count;
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type;
        words >> count_type;
        elements.back().min_bytes += type_size(count_type);
      } else {
        elements.back().min_bytes += type_size(type);
      }
      elements.back().min_tokens += 1;
    }
  }
  std::uint64_t need_bytes = 0;
  std::uint64_t need_tokens = 0;
  std::ostringstream promised;
  for (const Element& e : elements) {
    need_bytes += e.count * e.min_bytes;
    need_tokens += e.count * e.min_tokens;
    promised << (promised.tellp() > 0 ? ", " : "") << e.count << " " << e.name;
  }
  const std::string_view data = bytes.substr(body);
  bool short_body = false;
  if (format == "ascii") {
    std::uint64_t tokens = 0;
    bool in_token = false;
    for (char c : data) {
      const bool space = c == ' ' || c == '\n' || c == '\r' || c == '\t';
      if (!space && !in_token) ++tokens;
      in_token = !space;
    }
    short_body = tokens < need_tokens;
  } else if (format == "binary_little_endian" || format == "binary_big_endian") {
    short_body = data.size() < need_bytes;
  }
  if (!short_body) return std::nullopt;
  return "PLY header promises " + promised.str() + " but the file is too short to hold them";
}

}  // namespace

bool looks_like_ply(std::string_view bytes) {
  // Assimp takes "ply" in any case as PLY.
  if (bytes.size() < 3) return false;
  for (std::size_t i = 0; i < 3; ++i)
    if (std::tolower(static_cast<unsigned char>(bytes[i])) != "ply"[i]) return false;
  return true;
}

std::optional<std::string> ply_problem(std::string_view bytes) {
  if (!looks_like_ply(bytes)) return std::nullopt;
  if (auto problem = header_problem(bytes)) return problem;
  return body_shortfall(bytes);
}

}  // namespace quadgrasp::detail
