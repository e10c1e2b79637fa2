#include "profile/zoom_view.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "geometry/primitive_shapes.h"
#include "profile/profile_grid.h"

namespace supple {
namespace {

TEST(ZoomView, AViewAboutASpheresCentreKeepsItWholeInTheViewsFrame) {
  const Vec3 centre(0.2, -0.1, 0.05);
  const Mesh sphere = make_icosphere(3, centre, 0.5);
  const ZoomView v = zoom_view(sphere, centre, 0.6);
  EXPECT_EQ(v.mesh.num_faces(), sphere.num_faces());
  EXPECT_EQ(v.mesh.num_vertices(), sphere.num_vertices());
  for (const Vec3& p : v.mesh.vertices) {
    EXPECT_NEAR(p.norm(), 0.5 / 0.6, 1e-12);
    EXPECT_LT((v.to_canonical(p) - centre).norm(), 0.5 + 1e-12);
  }
  const Vec3 q(0.3, 0.4, -0.2);
  EXPECT_LT((v.to_canonical(v.to_view(q)) - q).norm(), 1e-15);
}

TEST(ZoomView, KeepsExactlyTheFacesWhoseCornersLieInItsBall) {
  const Mesh sphere = make_icosphere(4, Vec3::Zero(), 0.5);
  const Vec3 centre(0.5, 0, 0);  // on the surface
  const double radius = 0.1;
  const ZoomView v = zoom_view(sphere, centre, radius);
  std::size_t inside = 0;
  for (std::size_t f = 0; f < sphere.num_faces(); ++f) {
    bool all = true;
    for (const Vec3& p : sphere.corners(f)) all = all && (p - centre).norm() < radius;
    inside += all;
  }
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, sphere.num_faces());
  EXPECT_EQ(v.mesh.num_faces(), inside);
  for (std::size_t f = 0; f < v.mesh.num_faces(); ++f)
    for (const Vec3& p : v.mesh.corners(f)) {
      EXPECT_LT(p.norm(), 1.0);
      EXPECT_NEAR(v.to_canonical(p).norm(), 0.5, 1e-12);  // still on the sphere
    }
}

TEST(ZoomView, ACentredSpheresRayProfileIsItsRadiusInTheView) {
  const Vec3 centre(0.1, 0.2, 0.3);
  const ZoomView v = zoom_view(make_icosphere(4, centre, 0.2), centre, 0.25);
  ZoomOptions o;
  o.radius = 0.25;
  const ImageStack image = zoom_profile(v, o);
  ASSERT_EQ(image.channels, 3);
  ASSERT_EQ(image.rows, o.heatmap_size);
  ASSERT_EQ(image.cols, o.heatmap_size);
  // P_r: the largest rho on every ray is the sphere's, 0.8 (to the facets' depth at level 4)
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c) EXPECT_NEAR(image.at(0, r, c), 0.8, 0.004) << r << " " << c;
  // P_s: a semicircle well inside the sphere meets nothing
  for (int r = 0; r < image.rows; ++r) {
    if (pixel_center(r, image.rows, 1.0) >= 0.75) continue;
    for (int c = 0; c < image.cols; ++c) EXPECT_EQ(image.at(1, r, c), 0.f);
  }
}

TEST(ZoomView, RejectsABadRadiusAndSizes) {
  const Mesh sphere = make_icosphere(1);
  EXPECT_THROW(zoom_view(sphere, Vec3::Zero(), 0), InvalidArgument);
  EXPECT_THROW(zoom_view(sphere, Vec3::Zero(), -1), InvalidArgument);
  ZoomOptions o;
  o.profile_size = 100;
  EXPECT_THROW(zoom_profile(zoom_view(sphere, Vec3::Zero(), 2), o), InvalidArgument);
}

}  // namespace
}  // namespace supple
