// The camera's matrices against their definitions: no GL needed.

#include "view.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace a3 {
namespace {

TEST(View, OrbitEyeIsAtDistanceFromTheTarget) {
  CameraSpec c;
  c.target = Eigen::Vector3d(0.5, -1, 2);
  c.distance = 3;
  c.yaw = 0;
  c.pitch = 0;
  // yaw 0, pitch 0: on the +z side of the target.
  EXPECT_LT((render::orbitEye(c) - Eigen::Vector3d(0.5, -1, 5)).norm(), 1e-12);
  c.yaw = 90;
  EXPECT_LT((render::orbitEye(c) - Eigen::Vector3d(3.5, -1, 2)).norm(), 1e-12);
  c.pitch = 90;
  EXPECT_LT((render::orbitEye(c) - Eigen::Vector3d(0.5, 2, 2)).norm(), 1e-12);
}

TEST(View, LookAtPutsTheEyeAtTheOriginLookingDownMinusZ) {
  CameraSpec c;
  c.target = Eigen::Vector3d(1, 2, 3);
  c.distance = 4;
  c.yaw = 35;
  c.pitch = 20;
  const render::View v = render::makeView(c, 640, 480);
  const Eigen::Vector4d eye = v.view * v.eye.homogeneous();
  EXPECT_LT(eye.head<3>().norm(), 1e-12);
  const Eigen::Vector4d target = v.view * c.target.homogeneous();
  EXPECT_LT((target.head<3>() - Eigen::Vector3d(0, 0, -4)).norm(), 1e-12);
  // A rigid motion: the rotation block is orthonormal with determinant 1.
  const Eigen::Matrix3d R = v.view.block<3, 3>(0, 0);
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  // World up stays up on screen: +y maps to a vector with positive eye-space y.
  EXPECT_GT((R * Eigen::Vector3d::UnitY()).y(), 0);
}

TEST(View, PerspectiveMapsNearAndFarPlanesToMinusOneAndOne) {
  const double n = 0.1, f = 50;
  const Eigen::Matrix4d P = render::perspective(60, 1.5, n, f);
  const Eigen::Vector4d a = P * Eigen::Vector4d(0, 0, -n, 1), b = P * Eigen::Vector4d(0, 0, -f, 1);
  EXPECT_NEAR(a.z() / a.w(), -1.0, 1e-12);
  EXPECT_NEAR(b.z() / b.w(), 1.0, 1e-12);
  // The top of the field of view at depth d is at y = d tan(fovy / 2): NDC y = 1.
  const double d = 2.0, y = d * std::tan(3.14159265358979323846 / 6);
  const Eigen::Vector4d top = P * Eigen::Vector4d(0, y, -d, 1);
  EXPECT_NEAR(top.y() / top.w(), 1.0, 1e-12);
  const Eigen::Vector4d right = P * Eigen::Vector4d(1.5 * y, 0, -d, 1);
  EXPECT_NEAR(right.x() / right.w(), 1.0, 1e-12);
}

TEST(View, TargetProjectsToThePictureCentre) {
  CameraSpec c;
  c.yaw = -40;
  c.pitch = 25;
  const render::View v = render::makeView(c, 800, 600);
  const auto p = render::projectToPixel(v, c.target);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 400, 1e-9);
  EXPECT_NEAR(p->y(), 300, 1e-9);
  // Above the target is higher on screen (smaller y).
  EXPECT_LT(render::projectToPixel(v, c.target + Eigen::Vector3d(0, 0.1, 0))->y(), 300);
  // Behind the camera: nothing.
  EXPECT_FALSE(render::projectToPixel(v, v.eye + (v.eye - c.target)));
}

TEST(View, RayThroughAProjectedPixelPassesThroughThePoint) {
  CameraSpec c;
  c.target = Eigen::Vector3d(0, 0.3, 0);
  c.yaw = 30;
  c.pitch = 15;
  const render::View v = render::makeView(c, 640, 480);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.7, -0.4, 0.2), Eigen::Vector3d(-1, 1, 0.5)}) {
    const auto p = render::projectToPixel(v, x);
    ASSERT_TRUE(p);
    const Eigen::Vector3d ray = render::rayThroughPixel(v, p->x(), p->y());
    EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
    const Eigen::Vector3d toX = (x - v.eye).normalized();
    EXPECT_LT((ray - toX).norm(), 1e-9);
  }
}

TEST(View, PickingFindsTheParticleUnderTheMouseAndSkipsPinnedOnes) {
  CameraSpec c;
  c.yaw = 30;
  const render::View v = render::makeView(c, 640, 480);
  Eigen::Matrix3Xd x(3, 3);
  x.col(0) = Eigen::Vector3d(-1, 1, 0);
  x.col(1) = Eigen::Vector3d(0.2, -0.3, 0.1);
  x.col(2) = Eigen::Vector3d(1, 1, 0);
  const std::vector<bool> pinned = {true, false, true};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d p = *render::projectToPixel(v, x.col(i));
    // 3 pixels off: still this particle, unless it is pinned.
    const int got = render::pickPoint(v, x, pinned, p.x() + 3, p.y(), 25);
    EXPECT_EQ(got, pinned[i] ? -1 : i) << i;
    EXPECT_EQ(render::pickPoint(v, x, {}, p.x() + 3, p.y(), 25), i);
  }
  const Eigen::Vector2d far = *render::projectToPixel(v, x.col(1)) + Eigen::Vector2d(40, 0);
  EXPECT_EQ(render::pickPoint(v, x, pinned, far.x(), far.y(), 25), -1);
}

TEST(View, TheDragTargetFollowsTheMouseInThePlaneFacingTheCamera) {
  CameraSpec c;
  c.yaw = -20;
  c.pitch = 30;
  const render::View v = render::makeView(c, 800, 600);
  const Eigen::Vector3d p0(0.3, -0.5, 0.2), n = (v.eye - c.target).normalized();
  // The mouse on the particle's own pixel gives the particle back.
  const Eigen::Vector2d at = *render::projectToPixel(v, p0);
  EXPECT_LT((*render::pointOnPlane(v, at.x(), at.y(), p0, n) - p0).norm(), 1e-9);
  // Anywhere else: a point of that plane, which projects back under the mouse.
  const auto q = render::pointOnPlane(v, at.x() + 50, at.y() - 30, p0, n);
  ASSERT_TRUE(q);
  EXPECT_NEAR(n.dot(*q - p0), 0.0, 1e-9);
  const Eigen::Vector2d back = *render::projectToPixel(v, *q);
  EXPECT_LT((back - Eigen::Vector2d(at.x() + 50, at.y() - 30)).norm(), 1e-6);
  // A plane that contains the mouse's ray (seen edge-on) gives no point.
  const Eigen::Vector3d ray = render::rayThroughPixel(v, at.x(), at.y());
  const Eigen::Vector3d edgeOn = ray.cross(Eigen::Vector3d::UnitY()).normalized();
  EXPECT_FALSE(render::pointOnPlane(v, at.x(), at.y(), p0, edgeOn));
  // A plane behind the camera gives none either.
  EXPECT_FALSE(render::pointOnPlane(v, at.x(), at.y(), v.eye + 2 * n, n));
}

}  // namespace
}  // namespace a3
