// Piecewise quadric approximation of a mesh (method.md, section 2): hierarchical face
// clustering in which every cluster is fitted by a plane or a quadric.
//
// Every face starts as a cluster; the adjacent pair whose merged fit has the smallest RMS
// distance is merged, until every adjacent pair's error exceeds the tolerance. A merged
// cluster is a plane whenever the plane fits within plane_first_fraction of the tolerance
// (Occam: the quadric is then not even solved); otherwise the better of the plane and the
// normal-constrained quadric (fit.hpp), unless that quadric is degenerate or misleading
// (scale-free normal misfit too large, either part fitted worse than the tolerance, or a
// homogeneous matrix of rank <= 2: plane pairs at creases), in which case the pair can only
// merge as a plane. Costs equal within a thousandth of the tolerance are ties, won by the
// smaller merged cluster, then by the merged cluster's place (its centroid along a fixed
// direction): never by face index, so the result does not depend on the order of the faces
// (up to the rounding of the moments' sums). Merges cost O(1) in cluster size (summed moments),
// the queue O(log n) per update (lazy invalidation, compacted when stale entries dominate).
// The merging runs on past the tolerance until every edge-connected component is one cluster,
// so the merge tree can be cut at any looser tolerance or any surface count without
// refitting the clustering. Final surfaces: a quadric cluster whose cylinder fit along its
// flattest axis is nearly as good is reported as an elliptic cylinder; a nearly flat quadric
// cluster (flat_* options) as its least-squares plane; each ellipsoid and elliptic cylinder
// is then refined by an orthogonal-distance fit to its vertices (segmentation/refine.hpp).
//
// Input: a TriangleMesh (metres) and its Topology (compute_topology). Output: a Segmentation
// value: the surfaces (surface.hpp, all fields filled), each face's surface id and the tree.
// Throws std::invalid_argument for a non-positive tolerance or an inconsistent topology.
#pragma once

#include <vector>

#include "quadgrasp/mesh/mesh.hpp"
#include "quadgrasp/mesh/topology.hpp"
#include "quadgrasp/segmentation/canonical.hpp"
#include "quadgrasp/segmentation/surface.hpp"

namespace quadgrasp {

/// Default approximation tolerance, m: RMS distance of a surface's faces to its fit. Chosen on
/// the YCB scans (docs/measurements.md): at 1.5 mm the soup can is a cylinder and two
/// caps, the tennis ball one ellipsoid, the boxes their large planes.
inline constexpr double kDefaultSegmentationTolerance = 0.0015;
/// The length that weights normals against positions in the quadric fit, m.
inline constexpr double kDefaultNormalWeightLength = 0.002;

struct SegmentationOptions {
  double tolerance = kDefaultSegmentationTolerance;  ///< m, > 0
  /// > 0: cut the merge tree at this many surfaces instead of at the tolerance.
  int surface_count = 0;
  double normal_weight_length = kDefaultNormalWeightLength;  ///< m
  /// A merged cluster whose least-squares plane fits within this fraction of the tolerance is
  /// a plane without a quadric solve; above it the quadric competes. At 1 (plane whenever
  /// within the tolerance) a curved patch grows as a plane until its plane RMS reaches the
  /// tolerance, and such plane patches straddle tangent-continuous seams (a bottle's dome and
  /// side, a flat and the arc beside it), which then merge into one loose quadric. A fraction
  /// well below 1 keeps those patches small (docs/design.md, "How a merge is costed").
  double plane_first_fraction = 0.3;
  /// Two clusters, each of at least tolerance^2 of area, whose area-weighted normals point
  /// into opposite half-spaces never merge as a plane (they may as a quadric): without this
  /// the two faces of a plate up to 3 mm thick are one plane at the default tolerance (their
  /// points are within 1.5 mm of the mid-plane).
  bool refuse_folded_planes = true;
  /// A quadric is degenerate when its scale-free normal misfit (fit.hpp; a plane pair at a
  /// crease has 1/4) exceeds this...
  double max_normal_misfit = 0.1;
  /// ...or when it fits either part worse than this factor times max(tolerance, merged RMS) (RMS
  /// distance or normal misfit): a small badly fitted part must not hide in a well fitted
  /// whole (a thin box's two broad faces bridged by rounded edges are not one cylinder).
  double part_error_ratio = 1.0;
  /// ...or when it fits either part worse than this factor times the part's own fit error
  /// (the cost of the merge that made it)...
  double part_growth_ratio = 10.0;
  /// ...and worse than this fraction of the tolerance: an almost exact piece (a flat, a half
  /// ellipsoid's base) does not dissolve into a loose quadric. The ratio is loose because a
  /// noisy scan's own fit errors vary from part to part; a strict one splits smooth patches.
  double part_growth_floor = 1.0 / 3.0;
  /// Rank test of the 4x4 homogeneous matrix: relative eigenvalue magnitude counted as 0.
  double rank_tolerance = 1e-3;
  /// A quadric surface is reported as a cylinder when the cylinder fit along its flattest
  /// axis has an RMS error within this factor of the quadric's...
  double cylinder_error_ratio = 1.25;
  /// ...or within this fraction of the tolerance...
  double cylinder_tolerance_fraction = 0.5;
  /// ...or within the tolerance when the quadric (an ellipsoid or a hyperboloid of one sheet)
  /// has a semi-axis at least this many times the next longest: over the patch such a quadric
  /// is a cylinder with a slight barrel or waist, and a cylinder to a person (the authors'
  /// soup can side, an ellipsoid 33/33/227 mm, ratio 6.9; the YCB mug's outside, 176/41/41
  /// mm, cylinder RMS 0.77 mm against the ellipsoid's 0.53). The demo bottle's dome (35/35/20,
  /// cylinder RMS 1.40 mm) is not long.
  double cylinder_min_axis_ratio = 3.0;
  /// Each reported ellipsoid and elliptic cylinder is refined by an orthogonal-distance
  /// least-squares fit to its own vertices (segmentation/refine.hpp), started from the
  /// algebraic fit, which minimises |f|, not the distance (an analytic 60/45/30 mm ellipsoid
  /// comes out 59.84/44.89/30.03 mm before, exact after; the YCB soup can's side moves by
  /// 0.03 mm): at most this many Levenberg-Marquardt trials; <= 0 reports the algebraic fit.
  int refinement_iterations = 8;
  /// A quadric surface that is nearly flat is reported as a plane (its least-squares plane,
  /// with that plane's errors): a scanned box face bent by a few mm is a face to a person and
  /// to plane-plane grasps. Nearly flat means all three of: the plane's RMS distance is within
  /// this factor times the tolerance (the YCB cracker box's bent broad face: 1.56)...
  double flat_plane_error_ratio = 2.0;
  /// ...the surface's normal turns by at most this angle across the patch, rad: the patch's
  /// extent (sqrt(12 variance) along its major in-plane axis) times the largest |principal
  /// curvature| of the quadric at its vertices (cracker box face 0.34; every curved YCB patch
  /// with a plane RMS under 4 mm turns by 1.5 or more)...
  double flat_max_bending = 0.5;
  /// ...its sagitta extent^2 curvature / 8 (the same extent and curvature) is at most this
  /// factor times the tolerance: the bend is a few mm, not a large gentle curve (cracker box
  /// face 8.1 mm = 5.4 tolerances; the curved faces of the 1 m CAD fandisk, which turn by
  /// only 0.36 and 0.42 rad, 25.8 and 22.5 mm)...
  double flat_max_sagitta_ratio = 8.0;
  /// ...and the faces' normals agree with the plane's: scale-free normal misfit
  /// 1 - (mean face normal . n)^2 at most this (cracker box face 0.022, curved YCB patches
  /// 0.11 or more; 0.05 is a mean tilt of about 13 degrees).
  double flat_max_normal_misfit = 0.05;
  /// A surface must fit where the pads go: its distance may exceed misfit_error_factor
  /// tolerances on at most misfit_area_fraction of its area. A correct model with noise of
  /// RMS sigma <= tolerance exceeds 3 sigma on 0.27% of its area (Gaussian), 1.4% (Laplace,
  /// heavier tailed), 0% (uniform noise, whose maximum is sqrt(3) sigma; tessellation, whose
  /// chord sagitta is <= 1.37 tolerances when its RMS is within it); an RMS within the
  /// tolerance allows at most 1/9 = 11% beyond 3 tolerances (Chebyshev), so 5% is a wrong
  /// model's misfit concentrated in one region (docs/segmentation.md). A failing quadric falls
  /// back to its least-squares plane, a failing plane to the two clusters its last merge joined.
  double misfit_error_factor = 3.0;
  double misfit_area_fraction = 0.05;
  ClassificationTolerances classification;
};

/// One merge of the clustering. Nodes 0 .. leaf_count-1 are the faces; merge i creates node
/// leaf_count + i.
struct Merge {
  int left = 0;
  int right = 0;
  double cost = 0.0;     ///< m, RMS error of the merged cluster's fit
  bool quadric = false;  ///< the merged cluster is a quadric (else a plane)
};

struct MergeTree {
  int leaf_count = 0;
  std::vector<Merge> merges;  ///< in the order they were made
};

struct Segmentation {
  std::vector<Surface> surfaces;  ///< by decreasing area; Surface::id is the index
  std::vector<int> face_surface;  ///< surface id of each face
  MergeTree tree;
  double tolerance = 0.0;  ///< m, the tolerance the clustering ran with
};

/// Segments the mesh; see the top of this header.
Segmentation segment(const TriangleMesh& mesh, const Topology& topology,
                     const SegmentationOptions& options = {});

/// Number of leading merges that a clustering stopped at `tolerance` would make: the merges
/// before the first one costing more.
int merges_within(const MergeTree& tree, double tolerance);
/// Number of leading merges that leave `surface_count` clusters (or as close as the tree allows).
int merges_for_count(const MergeTree& tree, int surface_count);

/// Cluster of each face after the first `merge_count` merges: the tree node that contains it.
std::vector<int> cut_merge_tree(const MergeTree& tree, int merge_count);

/// Re-reads a segmentation from its tree after `merge_count` merges (see merges_within and
/// merges_for_count): fits each cluster once, O(faces), no re-clustering.
Segmentation cut_segmentation(const TriangleMesh& mesh, const Topology& topology,
                              const MergeTree& tree, int merge_count,
                              const SegmentationOptions& options = {});

}  // namespace quadgrasp
