// The grasp wrench space and its Ferrari-Canny epsilon: hand-derived values, and an
// independent check of the Qhull code by brute-force facet enumeration.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "quadgrasp/quality/pressure.hpp"
#include "quadgrasp/quality/wrench_space.hpp"

using namespace quadgrasp;

namespace {

// Epsilon by enumerating every 6-subset of the points: a subset spans a facet iff all points
// lie on one side of its hyperplane; epsilon is the least distance of such a hyperplane from
// the origin (0 if the origin is outside or on the boundary). Independent of Qhull.
double brute_force_epsilon(const Eigen::MatrixXd& w) {
  const int n = static_cast<int>(w.cols());
  const int d = static_cast<int>(w.rows());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> idx(static_cast<size_t>(d));
  for (int i = 0; i < d; ++i) idx[static_cast<size_t>(i)] = i;
  bool any = false;
  while (true) {
    // Hyperplane through the d points: normal = null vector of [p_i - p_0].
    Eigen::MatrixXd m(d - 1, d);
    for (int i = 1; i < d; ++i)
      m.row(i - 1) = (w.col(idx[static_cast<size_t>(i)]) - w.col(idx[0])).transpose();
    Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
    if (lu.rank() == d - 1) {
      Eigen::VectorXd normal = lu.kernel().col(0).normalized();
      double offset = normal.dot(w.col(idx[0]));
      const Eigen::VectorXd proj = w.transpose() * normal;
      const double scale = proj.cwiseAbs().maxCoeff() + 1.0;
      if (proj.maxCoeff() <= offset + 1e-12 * scale || proj.minCoeff() >= offset - 1e-12 * scale) {
        if (proj.maxCoeff() > offset + 1e-12 * scale) offset = -offset;  // flip to outward
        any = true;
        best = std::min(best, offset);
      }
    }
    int k = d - 1;
    while (k >= 0 && idx[static_cast<size_t>(k)] == n - d + k) --k;
    if (k < 0) break;
    ++idx[static_cast<size_t>(k)];
    for (int j = k + 1; j < d; ++j)
      idx[static_cast<size_t>(j)] = idx[static_cast<size_t>(j - 1)] + 1;
  }
  if (!any) return 0.0;
  return std::max(0.0, best);
}

SoftContact pad_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& outward, double mu,
                        double e) {
  SoftContact c;
  c.position = p;
  c.normal = outward;
  c.tangent_u = outward.unitOrthogonal();
  c.friction = mu;
  c.torsion_radius = e;
  return c;
}

}  // namespace

TEST(LimitSurface, DirectionsAreTheDocumentedUnitSet) {
  const LimitSurfaceSampling s{8, 1};
  const std::vector<Eigen::Vector3d> d = limit_surface_directions(s);
  ASSERT_EQ(static_cast<int>(d.size()), s.count());
  EXPECT_EQ(s.count(), 26);
  EXPECT_EQ(LimitSurfaceSampling{}.count(), 8);
  for (const auto& v : d) EXPECT_NEAR(v.norm(), 1.0, 1e-15);
  EXPECT_EQ(d[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(d[2].x(), 1.0, 1e-15);                              // equator starts along t_u
  EXPECT_NEAR(d[10].z(), std::sin(std::numbers::pi / 4), 1e-15);  // first ring at +45 deg
}

TEST(ConvexHull, HandDerivedPolytopes) {
  Eigen::MatrixXd cube(6, 64);
  for (int i = 0; i < 64; ++i)
    for (int d = 0; d < 6; ++d) cube(d, i) = ((i >> d) & 1) ? 1.0 : -1.0;
  EXPECT_NEAR(inner_distance(convex_hull(cube), Eigen::VectorXd::Zero(6)), 1.0, 1e-12);
  Eigen::MatrixXd cross = Eigen::MatrixXd::Zero(6, 12);
  for (int d = 0; d < 6; ++d) {
    cross(d, 2 * d) = 1.0;
    cross(d, 2 * d + 1) = -1.0;
  }
  const HalfspaceHull h = convex_hull(cross);
  EXPECT_EQ(h.facet_count(), 64);  // the cross-polytope has 2^6 facets
  EXPECT_NEAR(inner_distance(h, Eigen::VectorXd::Zero(6)), 1.0 / std::sqrt(6.0), 1e-12);
  // Shifted so the origin is outside: 0.
  Eigen::MatrixXd shifted = cross;
  shifted.row(0).array() += 1.5;
  EXPECT_EQ(inner_distance(convex_hull(shifted), Eigen::VectorXd::Zero(6)), 0.0);
  // Flat input: no hull.
  Eigen::MatrixXd flat = cross;
  flat.row(5).setZero();
  EXPECT_FALSE(convex_hull(flat).full_dimensional);
}

// A 6-D cube's facets are not simplices: with merging, each of its 12 is kept whole (Qhull's
// triangulation would cut each into many simplices on the same hyperplane), also where its
// faces carry further points. Below 5-D the merged facets stay triangulated: a 3-D box has 12.
TEST(ConvexHull, MergedFacetsAreKeptWholeFromFiveDimensions) {
  // Turned, so its corners' coordinates are rounded and its facets only nearly flat.
  const Eigen::Matrix<double, 6, 6> turn =
      Eigen::HouseholderQR<Eigen::Matrix<double, 6, 6>>(Eigen::Matrix<double, 6, 6>::Identity() +
                                                        0.3 * Eigen::Matrix<double, 6, 6>::Ones())
          .householderQ();
  // The corners, and points on the faces (their centres and the midpoints of their edges).
  Eigen::MatrixXd cube(6, 64 + 12 + 64 * 6);
  int k = 0;
  for (int i = 0; i < 64; ++i) {
    Eigen::Matrix<double, 6, 1> corner;
    for (int d = 0; d < 6; ++d) corner(d) = ((i >> d) & 1) ? 2.0 : -2.0;
    cube.col(k++) = turn * corner;
    for (int d = 0; d < 6; ++d) {
      Eigen::Matrix<double, 6, 1> mid = corner;
      mid(d) = 0.0;
      cube.col(k++) = turn * mid;
    }
  }
  for (int d = 0; d < 6; ++d)
    for (double side : {-2.0, 2.0}) {
      Eigen::Matrix<double, 6, 1> centre = Eigen::Matrix<double, 6, 1>::Zero();
      centre(d) = side;
      cube.col(k++) = turn * centre;
    }
  const HalfspaceHull h = convex_hull_merged(cube);
  ASSERT_EQ(h.facet_count(), 12);
  for (int f = 0; f < 12; ++f) {
    const Eigen::Matrix<double, 6, 1> along = turn.transpose() * h.normals.col(f);
    EXPECT_NEAR(along.cwiseAbs().maxCoeff(), 1.0, 1e-9);  // a face's normal, turned
    EXPECT_NEAR(h.offsets(f), 2.0, 1e-9);
  }
  Eigen::MatrixXd box(3, 8);
  for (int i = 0; i < 8; ++i)
    for (int d = 0; d < 3; ++d) box(d, i) = ((i >> d) & 1) ? 1.0 : -1.0;
  EXPECT_EQ(convex_hull_merged(box).facet_count(), 12);
  EXPECT_NEAR(inner_distance(convex_hull_merged(cube), Eigen::VectorXd::Zero(6)), 2.0, 1e-9);
}

TEST(ConvexHull, EpsilonEqualsBruteForceFacetEnumerationOnRandomWrenchSets) {
  std::mt19937 rng(20261214);
  std::normal_distribution<double> normal;
  int inside = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 12 + trial % 4;
    Eigen::MatrixXd w(6, n);
    for (int i = 0; i < w.size(); ++i) w.data()[i] = normal(rng);
    w.row(trial % 6).array() += 0.1 * (trial % 3);  // some sets exclude the origin
    const double qhull = inner_distance(convex_hull(w), Eigen::VectorXd::Zero(6));
    const double brute = brute_force_epsilon(w);
    EXPECT_NEAR(qhull, brute, 1e-9) << "trial " << trial;
    if (brute > 0) ++inside;
  }
  EXPECT_GE(inside, 3);  // the check is not only about empty hulls
}

TEST(ConvexHull, EpsilonEqualsBruteForceOnASoftContactWrenchSet) {
  // Two soft contacts, a coarse sampling (6 wrenches each) so enumeration stays small.
  const LimitSurfaceSampling s{4, 0};
  const Eigen::Vector3d com(0.002, -0.001, 0.003);
  const auto a =
      contact_wrenches(pad_contact({-0.03, 0.004, 0}, {-1, 0.1, 0}, 0.5, 0.004), com, 0.05, s);
  const auto b =
      contact_wrenches(pad_contact({0.03, 0, 0.002}, {1, 0, -0.05}, 0.5, 0.003), com, 0.05, s);
  Eigen::MatrixXd w(6, a.cols() + b.cols());
  w << a, b;
  const double qhull = inner_distance(convex_hull(w), Eigen::VectorXd::Zero(6));
  EXPECT_GT(qhull, 0.0);
  EXPECT_NEAR(qhull, brute_force_epsilon(w), 1e-10);
}

TEST(GraspWrenchSpace, TwoPointContactsWithoutTorsionHaveEpsilonZero) {
  // Across a 60 mm box: no resistance to torsion about the grasp line.
  const std::vector<SoftContact> c{pad_contact({-0.03, 0, 0}, {-1, 0, 0}, 0.5, 0.0),
                                   pad_contact({0.03, 0, 0}, {1, 0, 0}, 0.5, 0.0)};
  const WrenchSpace ws = grasp_wrench_space(c, Eigen::Vector3d::Zero(), 0.052);
  EXPECT_EQ(ws.epsilon, 0.0);
  EXPECT_FALSE(ws.hull.full_dimensional);
  // Also off the centre of mass.
  EXPECT_EQ(grasp_wrench_space(c, Eigen::Vector3d(0.0, 0.01, 0.02), 0.06).epsilon, 0.0);
}

TEST(GraspWrenchSpace, TwoOpposingFlatPadsOnABoxMatchTheHandDerivation) {
  // Box 60 x 60 x 60 mm, pads 20 x 20 mm centred on the +-x faces, CoM at the centre.
  // Uniform pressure: e = rectangle formula with a = b = 10 mm. rho = half the diagonal.
  const double d = 0.03, mu = 0.5, rho = std::sqrt(3.0) * 0.03;
  const double e = torsion_radius_uniform_rectangle(0.01, 0.01);
  // Hand derivation (continuous limit surface): the support function is
  //   h(D) = max_s [s D1 + mu |alpha_s|],  alpha_s = (D2 - s d D6/rho, D3 + s d D5/rho, e D4/rho),
  // and with M = max(|(D2,D3)|, d |(D5,D6)| / rho), Minkowski gives
  //   h >= mu sqrt(M^2 + (e D4/rho)^2),  |D|^2 <= (1 + mu^2 + rho^2/d^2) M^2 + D4^2,
  // so h / |D| >= mu e / rho whenever rho^2/e^2 >= 1 + mu^2 + rho^2/d^2; pure torsion about
  // the grasp line attains it. Epsilon = mu e / rho.
  ASSERT_GE(rho * rho / (e * e), 1 + mu * mu + rho * rho / (d * d));
  const double exact = mu * e / rho;
  // The sampled limit surface is inscribed in the ellipsoid and contains it shrunk by the
  // sample polytope's inradius r_S (bipyramid over an n-gon: cos(pi/n) / sqrt(1 + cos^2(pi/n))),
  // and the same derivation at mu r_S bounds epsilon from below.
  const std::vector<SoftContact> c{pad_contact({-d, 0, 0}, {-1, 0, 0}, mu, e),
                                   pad_contact({d, 0, 0}, {1, 0, 0}, mu, e)};
  const double eps = grasp_wrench_space(c, Eigen::Vector3d::Zero(), rho).epsilon;
  const double ci = std::cos(std::numbers::pi / 6);  // the default hexagon
  const double r_s = ci / std::sqrt(1 + ci * ci);
  EXPECT_LE(eps, exact * (1 + 1e-12));
  EXPECT_GE(eps, r_s * exact * (1 - 1e-12));
  // The documented accuracy of the default sampling: within 6 % here (4.2 % measured).
  EXPECT_GT(eps, 0.94 * exact);
  // Finer sampling converges on the hand-derived value from below.
  const double fine = grasp_wrench_space(c, Eigen::Vector3d::Zero(), rho, {16, 2}).epsilon;
  EXPECT_GE(fine, eps - 1e-12);
  EXPECT_GT(fine, 0.97 * exact);
  EXPECT_LE(fine, exact * (1 + 1e-12));
}

TEST(GraspWrenchSpace, DefaultSamplingIsCloseToAFinerOne) {
  const std::vector<SoftContact> c{pad_contact({-0.03, 0.004, 0.002}, {-1, 0, 0}, 0.5, 0.004),
                                   pad_contact({0.03, 0.004, 0.002}, {1, 0, 0}, 0.5, 0.0035)};
  const double coarse = grasp_wrench_space(c, Eigen::Vector3d::Zero(), 0.05).epsilon;
  const double fine = grasp_wrench_space(c, Eigen::Vector3d::Zero(), 0.05, {12, 1}).epsilon;
  EXPECT_GT(coarse, 0.0);
  EXPECT_LE(coarse, fine * (1 + 1e-12));
  EXPECT_GT(coarse, 0.9 * fine);  // documented: 4-10 % low
}

TEST(GraspWrenchSpace, MovingTheCentreOfMassOffTheGraspLineLowersEpsilon) {
  const double e = 0.004;
  const std::vector<SoftContact> c{pad_contact({-0.03, 0, 0}, {-1, 0, 0}, 0.5, e),
                                   pad_contact({0.03, 0, 0}, {1, 0, 0}, 0.5, e)};
  const double centred = grasp_wrench_space(c, Eigen::Vector3d::Zero(), 0.06).epsilon;
  const double off = grasp_wrench_space(c, Eigen::Vector3d(0, 0.02, 0), 0.06).epsilon;
  EXPECT_GT(centred, off);
  EXPECT_GT(off, 0.0);
}
