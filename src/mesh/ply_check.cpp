#include "ply_check.hpp"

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

bool is_header_keyword(const std::string& word) {
  return word == "ply" || word == "format" || word == "comment" || word == "obj_info" ||
         word == "element" || word == "property";
}

// The header's lines, up to end_header, each begin with a keyword.
std::optional<std::string> header_problem(std::string_view bytes) {
  std::size_t start = 0;
  for (int number = 1; start < bytes.size(); ++number) {
    std::size_t stop = bytes.find('\n', start);
    if (stop == std::string_view::npos) stop = bytes.size();
    std::istringstream words{std::string(bytes.substr(start, stop - start))};
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") return std::nullopt;
    if (!keyword.empty() && !is_header_keyword(keyword)) {
      return "PLY header line " + std::to_string(number) + " starts with '" +
             keyword.substr(0, 32) + "', which is not a header keyword";
    }
    start = stop + 1;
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

std::optional<std::string> ply_problem(std::string_view bytes) {
  if (bytes.substr(0, 3) != "ply") return std::nullopt;
  if (auto problem = header_problem(bytes)) return problem;
  return body_shortfall(bytes);
}

}  // namespace quadgrasp::detail
