#include "quadgrasp/mesh/weld.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <utility>

namespace quadgrasp {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    // Large odd multipliers (Teschner et al. 2003, spatial hashing).
    return static_cast<size_t>(k.x * 73856093LL) ^ static_cast<size_t>(k.y * 19349663LL) ^
           static_cast<size_t>(k.z * 83492791LL);
  }
};

// A position by its bits: vertices repeated exactly (an STL file's corners) are found by one
// lookup instead of the 27-cell search.
struct ExactKey {
  std::array<std::uint64_t, 3> bits;
  bool operator==(const ExactKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

struct ExactHash {
  size_t operator()(const ExactKey& k) const {
    return static_cast<size_t>(k.bits[0] * 0x9E3779B97F4A7C15ULL ^
                               k.bits[1] * 0xC2B2AE3D27D4EB4FULL ^
                               k.bits[2] * 0x165667B19E3779F9ULL);
  }
};

ExactKey exact_key(const Eigen::Vector3d& p) {
  ExactKey key{};
  for (int k = 0; k < 3; ++k) std::memcpy(&key.bits[static_cast<size_t>(k)], &p[k], sizeof(double));
  return key;
}

// Corners of a closed triangle mesh per vertex, about: 2 faces a vertex (Euler's formula),
// 3 corners a face. A triangle soup's corners over this are its distinct positions.
constexpr std::size_t kCornersPerVertex = 6;

// An open-addressing hash map (linear probing, power-of-two capacity, grown at half full):
// the weld's lookups, one or two per input vertex, without a heap node per key (an STL file
// of 1M faces has 3M corners). Only lookups and insertions: what a map gives here, so the
// weld's result does not depend on the table.
template <typename Key, typename Value, typename Hash>
class FlatMap {
 public:
  explicit FlatMap(std::size_t expected) {
    rehash(std::bit_ceil(std::max<std::size_t>(kMinCapacity, 2 * expected)));
  }

  /// The value at key, inserted as `value` when absent; second: whether it was inserted.
  std::pair<Value*, bool> try_emplace(const Key& key, const Value& value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    Slot& s = slots_[slot(key)];
    if (s.used) return {&s.value, false};
    s.used = true;
    s.key = key;
    s.value = value;
    ++size_;
    return {&s.value, true};
  }
  /// The value at key, or nullptr.
  Value* find(const Key& key) {
    Slot& s = slots_[slot(key)];
    return s.used ? &s.value : nullptr;
  }

 private:
  static constexpr std::size_t kMinCapacity = 16;
  // Fibonacci hashing (Knuth, TAOCP 3, 6.4): the product's high bits pick the slot, so keys
  // whose hashes differ only in high bits spread too.
  static constexpr std::uint64_t kGoldenRatio64 = 0x9E3779B97F4A7C15ULL;

  // Key, value and flag side by side: a probe touches one cache line, not three arrays.
  struct Slot {
    Key key{};
    Value value{};
    bool used = false;
  };

  // The slot holding key, or the empty slot where it would go.
  std::size_t slot(const Key& key) const {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = static_cast<std::size_t>(
        (static_cast<std::uint64_t>(Hash{}(key)) * kGoldenRatio64) >> shift_);
    while (slots_[i].used && !(slots_[i].key == key)) i = (i + 1) & mask;
    return i;
  }
  void rehash(std::size_t capacity) {
    shift_ = 64 - std::countr_zero(capacity);
    std::vector<Slot> slots(capacity);
    slots.swap(slots_);
    for (const Slot& s : slots)
      if (s.used) slots_[slot(s.key)] = s;
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 64;
};

// A set of grid cells that may hold a vertex, as one bit per hashed cell: no false negatives
// (a cell inserted is always reported), some false positives. The weld asks it about the
// coarse cells around a position before looking up the 27 fine cells one by one: most new
// vertices have no neighbour, and a few bits in cache answer that.
class CellBits {
 public:
  explicit CellBits(std::size_t bits)
      : words_(std::bit_ceil(std::max<std::size_t>(bits, kWordBits)) / kWordBits),
        mask_(words_.size() * kWordBits - 1) {}
  void insert(const CellKey& k) {
    const std::size_t b = index(k);
    words_[b / kWordBits] |= std::uint64_t{1} << (b % kWordBits);
  }
  bool may_contain(const CellKey& k) const {
    const std::size_t b = index(k);
    return (words_[b / kWordBits] >> (b % kWordBits)) & 1u;
  }

 private:
  static constexpr std::size_t kWordBits = 64;
  static constexpr std::uint64_t kGoldenRatio64 = 0x9E3779B97F4A7C15ULL;
  std::size_t index(const CellKey& k) const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(CellHash{}(k)) * kGoldenRatio64) >>
                                    32) &
           mask_;
  }
  std::vector<std::uint64_t> words_;
  std::size_t mask_;
};

// The coarse cells are kCoarseCellShift binary orders bigger than the weld's cells (the
// tolerance): the 3 x 3 x 3 fine cells around a position lie in at most 2 x 2 x 2 of them,
// usually 1 or 2. Bits of the coarse-cell set per input corner: at 1M faces (3M corners,
// 0.5M vertices) 16M bits, 2 MB, about 3% set.
constexpr int kCoarseCellShift = 3;
constexpr std::size_t kCoarseBitsPerCorner = 4;

CellKey coarse(const CellKey& k) {
  // Arithmetic shifts: the floor of the division, negative cells included.
  return {k.x >> kCoarseCellShift, k.y >> kCoarseCellShift, k.z >> kCoarseCellShift};
}

// Whether any fine cell within one of key (in each axis) may hold a vertex.
bool neighbourhood_may_be_occupied(const CellBits& occupied, const CellKey& key) {
  const CellKey lo = coarse({key.x - 1, key.y - 1, key.z - 1});
  const CellKey hi = coarse({key.x + 1, key.y + 1, key.z + 1});
  for (std::int64_t x = lo.x; x <= hi.x; ++x)
    for (std::int64_t y = lo.y; y <= hi.y; ++y)
      for (std::int64_t z = lo.z; z <= hi.z; ++z)
        if (occupied.may_contain({x, y, z})) return true;
  return false;
}

}  // namespace

WeldResult weld_vertices(const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<Eigen::Vector3i>& faces, double relative_tolerance) {
  WeldResult result;
  const int n = static_cast<int>(positions.size());
  std::vector<char> used(static_cast<size_t>(n), 0);
  for (const Eigen::Vector3i& t : faces) {
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(t[k])] = 1;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
  for (int v = 0; v < n; ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    lo = lo.cwiseMin(positions[static_cast<size_t>(v)]);
    hi = hi.cwiseMax(positions[static_cast<size_t>(v)]);
  }
  const double diagonal = (hi - lo).allFinite() ? (hi - lo).norm() : 0.0;
  const double tolerance = relative_tolerance * diagonal;
  const double cell = tolerance > 0.0 ? tolerance : 1.0;

  // The output vertices of each cell, in order of insertion: the first and last of a list
  // chained through next_in_cell.
  struct CellList {
    int first = -1, last = -1;
  };
  FlatMap<CellKey, CellList, CellHash> grid(static_cast<size_t>(n) / kCornersPerVertex);
  CellBits occupied(static_cast<size_t>(n) * kCoarseBitsPerCorner);
  std::vector<int> next_in_cell;
  // At most one output vertex a corner: reserved (address space; only the pages written are
  // touched), the arrays are not copied as they grow.
  result.mesh.vertices.reserve(static_cast<size_t>(n));
  next_in_cell.reserve(static_cast<size_t>(n));
  std::vector<int> remap(static_cast<size_t>(n), -1);
  FlatMap<ExactKey, int, ExactHash> exact_vertex(static_cast<size_t>(n) / kCornersPerVertex);
  auto key_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = (p - lo) / cell;
    return CellKey{static_cast<std::int64_t>(std::floor(q.x())),
                   static_cast<std::int64_t>(std::floor(q.y())),
                   static_cast<std::int64_t>(std::floor(q.z()))};
  };
  // Visit vertices in face order, so the output numbering follows the faces.
  for (const Eigen::Vector3i& t : faces) {
    for (int k = 0; k < 3; ++k) {
      const int v = t[k];
      if (remap[static_cast<size_t>(v)] >= 0) continue;
      const Eigen::Vector3d& p = positions[static_cast<size_t>(v)];
      // Output vertices lie more than the tolerance apart, so one at exactly p is the only
      // one within the tolerance of p: the search below would return it.
      const auto [exact, is_new] = exact_vertex.try_emplace(exact_key(p), -1);
      if (!is_new && *exact >= 0) {
        remap[static_cast<size_t>(v)] = *exact;
        ++result.welded_vertices;
        continue;
      }
      const CellKey key = key_of(p);
      int found = -1;
      // Skipping an empty neighbourhood skips only lookups that would find nothing.
      const bool search = neighbourhood_may_be_occupied(occupied, key);
      for (std::int64_t dx = -1; search && dx <= 1 && found < 0; ++dx) {
        for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
          for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
            const CellList* cell = grid.find({key.x + dx, key.y + dy, key.z + dz});
            if (cell == nullptr) continue;
            for (int w = cell->first; w >= 0; w = next_in_cell[static_cast<size_t>(w)]) {
              if ((result.mesh.vertices[static_cast<size_t>(w)] - p).norm() <= tolerance) {
                found = w;
                break;
              }
            }
          }
        }
      }
      if (found < 0) {
        found = result.mesh.vertex_count();
        result.mesh.vertices.push_back(p);
        next_in_cell.push_back(-1);
        CellList& cell = *grid.try_emplace(key, CellList{}).first;
        occupied.insert(coarse(key));
        if (cell.last >= 0)
          next_in_cell[static_cast<size_t>(cell.last)] = found;
        else
          cell.first = found;
        cell.last = found;
        *exact = found;
      } else {
        ++result.welded_vertices;
      }
      remap[static_cast<size_t>(v)] = found;
    }
  }
  result.unused_vertices = static_cast<int>(std::count(used.begin(), used.end(), 0));
  result.mesh.faces.reserve(faces.size());
  for (const Eigen::Vector3i& t : faces) {
    result.mesh.faces.emplace_back(remap[static_cast<size_t>(t[0])],
                                   remap[static_cast<size_t>(t[1])],
                                   remap[static_cast<size_t>(t[2])]);
  }
  return result;
}

CleanFacesResult drop_bad_faces(const TriangleMesh& mesh) {
  CleanFacesResult result;
  // First occurrence of each vertex set, and whether a copy with the opposite winding exists:
  // a face and its reverse are a zero-volume fin (scans have them) and both go. The faces
  // are grouped by their lowest vertex (a counting sort, in face order) and each group sorted
  // by the other two and the face: copies of a vertex set are then adjacent, the first the
  // earliest face, without a hash table over all faces (a cache miss a face at 1M).
  auto parity = [](const Eigen::Vector3i& t) {
    // Winding relative to sorted order: even (0) or odd (1) permutation.
    int inversions = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
    return inversions % 2;
  };
  auto sorted_of = [](const Eigen::Vector3i& t) {
    std::array<int, 3> sorted = {t[0], t[1], t[2]};
    std::sort(sorted.begin(), sorted.end());
    return sorted;
  };
  auto degenerate = [](const Eigen::Vector3i& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  };
  struct Entry {
    int mid, hi, face;
  };
  std::vector<int> start(mesh.vertices.size() + 1, 0);
  for (const Eigen::Vector3i& t : mesh.faces) {
    if (degenerate(t)) {
      ++result.degenerate_faces;
      continue;
    }
    ++start[static_cast<size_t>(std::min({t[0], t[1], t[2]})) + 1];
  }
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<Entry> entries(static_cast<size_t>(start.back()));
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (int f = 0; f < mesh.face_count(); ++f) {
      const Eigen::Vector3i& t = mesh.faces[static_cast<size_t>(f)];
      if (degenerate(t)) continue;
      const std::array<int, 3> sorted = sorted_of(t);
      entries[static_cast<size_t>(next[static_cast<size_t>(sorted[0])]++)] = {sorted[1], sorted[2],
                                                                              f};
    }
  }
  std::vector<char> keep(mesh.faces.size(), 0);
  std::vector<char> fin(mesh.faces.size(), 0);
  for (size_t v = 0; v + 1 < start.size(); ++v) {
    const auto begin = entries.begin() + start[v], end = entries.begin() + start[v + 1];
    std::sort(begin, end, [](const Entry& a, const Entry& b) {
      return std::tie(a.mid, a.hi, a.face) < std::tie(b.mid, b.hi, b.face);
    });
    for (auto first = begin; first != end;) {
      auto copy = first + 1;
      keep[static_cast<size_t>(first->face)] = 1;
      const int g = first->face;
      for (; copy != end && copy->mid == first->mid && copy->hi == first->hi; ++copy) {
        ++result.duplicate_faces;
        if (parity(mesh.faces[static_cast<size_t>(copy->face)]) !=
            parity(mesh.faces[static_cast<size_t>(g)]))
          fin[static_cast<size_t>(g)] = 1;
      }
      first = copy;
    }
  }
  result.mesh.faces.reserve(mesh.faces.size());  // no copies as it grows
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    if (fin[static_cast<size_t>(f)]) {
      ++result.duplicate_faces;
      continue;
    }
    if (face_area_vector(mesh, f).squaredNorm() == 0.0) ++result.zero_area_faces;
    result.mesh.faces.push_back(mesh.faces[static_cast<size_t>(f)]);
  }
  // Vertices only dropped faces used are dropped too, keeping the order.
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(mesh.vertices.size());
  for (Eigen::Vector3i& t : result.mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      int& r = remap[static_cast<size_t>(t[k])];
      if (r < 0) {
        r = static_cast<int>(kept.size());
        kept.push_back(mesh.vertices[static_cast<size_t>(t[k])]);
      }
      t[k] = r;
    }
  }
  result.mesh.vertices = std::move(kept);
  return result;
}

}  // namespace quadgrasp
