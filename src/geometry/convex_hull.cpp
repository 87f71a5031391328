#include "quadgrasp/geometry/convex_hull.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace quadgrasp {
namespace {

// Qhull options, tried in turn: "Q0" (no facet merging: simplicial facets, and in 6-D several
// times faster than the default pre-merging, which a grasp's wrenches, lying on two 3-D
// slices, trigger a lot); if that meets a precision problem, merged facets; last "QJ"
// (joggled input, never merges). Merged facets are triangulated ("Qt") below 5-D; from 5-D on
// they are kept whole ("Qx", Qhull's own default there): the triangulation only repeats each
// merged facet's hyperplane, which is all the callers read, and in 6-D it multiplies the
// facets about tenfold and the time about twofold (a per-finger wrench set of 169 points:
// 810 facets in 26 ms, against 8,768 in 55 ms, the same hyperplanes).
constexpr const char* kQhullOptions = "qhull Q0";
constexpr const char* kQhullTriangulatedMergeOptions = "qhull Qt";
constexpr const char* kQhullMergeOptions = "qhull Qx";
constexpr int kMergedFacetsKeptFromDimension = 5;
constexpr const char* kQhullJoggleOptions = "qhull QJ";

// Owns one Qhull run: the qhT state and the in-memory stream its messages go to.
class QhullRun {
 public:
  QhullRun() : qh_(std::make_unique<qhT>()) {
    messages_ = open_memstream(&buffer_, &size_);
    qh_zero(qh_.get(), messages_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;
  ~QhullRun() {
    qh_freeqhull(qh_.get(), !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh_.get(), &curlong, &totlong);
    if (messages_) std::fclose(messages_);
    std::free(buffer_);
  }

  int run(int dim, int count, double* coordinates, const char* options) {
    std::vector<char> command(options, options + std::char_traits<char>::length(options) + 1);
    // outfile = nullptr: Qhull prepares the facets but prints nothing.
    return qh_new_qhull(qh_.get(), dim, count, coordinates, False, command.data(), nullptr,
                        messages_);
  }

  std::string messages() {
    if (!messages_) return {};
    std::fflush(messages_);
    return buffer_ ? std::string(buffer_, size_) : std::string();
  }

  qhT* get() { return qh_.get(); }

 private:
  std::unique_ptr<qhT> qh_;
  FILE* messages_ = nullptr;
  char* buffer_ = nullptr;
  size_t size_ = 0;
};

bool is_flat(const Eigen::MatrixXd& points) {
  const Eigen::VectorXd mean = points.rowwise().mean();
  const Eigen::MatrixXd centred = points.colwise() - mean;
  // Rank of the centred points, from a pivoted QR of their transpose (n x dim).
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(centred.transpose());
  qr.setThreshold(kHullFlatRelative);
  return qr.rank() < points.rows();
}

// Runs Qhull; returns false (with the message) on a Qhull error.
bool run_qhull(const Eigen::MatrixXd& points, const char* options, bool with_volume,
               HalfspaceHull& hull, std::string& message) {
  const int dim = static_cast<int>(points.rows());
  const int count = static_cast<int>(points.cols());
  // Column-major dim x n: each point's coordinates are contiguous, as Qhull wants.
  std::vector<double> coordinates(points.data(), points.data() + points.size());
  QhullRun run;
  if (run.run(dim, count, coordinates.data(), options) != 0) {
    message = run.messages();
    return false;
  }
  qhT* qh = run.get();
  if (with_volume) {
    qh_getarea(qh, qh->facet_list);
    hull.volume = qh->totvol;
  }
  std::vector<double> normals;
  std::vector<double> offsets;
  for (facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next) {
    normals.insert(normals.end(), facet->normal, facet->normal + dim);
    // Qhull's hyperplane: n . x + offset = 0 on the facet, < 0 inside.
    offsets.push_back(-facet->offset);
  }
  hull.dimension = dim;
  hull.full_dimensional = true;
  hull.normals = Eigen::Map<const Eigen::MatrixXd>(normals.data(), dim,
                                                   static_cast<Eigen::Index>(offsets.size()));
  hull.offsets =
      Eigen::Map<const Eigen::VectorXd>(offsets.data(), static_cast<Eigen::Index>(offsets.size()));
  return true;
}

const char* merge_options(const Eigen::MatrixXd& points) {
  return points.rows() >= kMergedFacetsKeptFromDimension ? kQhullMergeOptions
                                                         : kQhullTriangulatedMergeOptions;
}

// The checks both entry points make; true when the points span no full-dimensional hull.
bool spans_no_hull(const Eigen::MatrixXd& points) {
  if (points.rows() < 2) throw std::invalid_argument("convex hull needs at least two dimensions");
  if (!points.allFinite()) throw std::invalid_argument("convex hull of non-finite points");
  return points.cols() <= points.rows() || is_flat(points);
}

}  // namespace

HalfspaceHull convex_hull_merged(const Eigen::MatrixXd& points, bool with_volume) {
  HalfspaceHull hull;
  hull.dimension = static_cast<int>(points.rows());
  if (spans_no_hull(points)) return hull;
  std::string message;
  if (run_qhull(points, merge_options(points), with_volume, hull, message)) return hull;
  throw HullError("qhull failed: " + message);
}

HalfspaceHull convex_hull(const Eigen::MatrixXd& points, bool with_volume) {
  HalfspaceHull hull;
  hull.dimension = static_cast<int>(points.rows());
  if (spans_no_hull(points)) return hull;
  std::string message;
  if (run_qhull(points, kQhullOptions, with_volume, hull, message)) return hull;
  if (run_qhull(points, merge_options(points), with_volume, hull, message)) return hull;
  if (run_qhull(points, kQhullJoggleOptions, with_volume, hull, message)) {
    hull.joggled = true;
    return hull;
  }
  throw HullError("qhull failed: " + message);
}

double inner_distance(const HalfspaceHull& hull, const Eigen::VectorXd& point) {
  if (!hull.full_dimensional || hull.facet_count() == 0) return 0.0;
  const Eigen::VectorXd slack = hull.offsets - hull.normals.transpose() * point;
  return std::max(0.0, slack.minCoeff());
}

}  // namespace quadgrasp
