// Pinhole depth camera: intrinsics (ASUS Xtion Pro defaults), poses in the OpenCV camera
// convention (+x right, +y down, +z forward) and the default rig of views around a pile.
//
// Pixel coordinates (u, v) are OpenCV's: integer values are pixel centres, u to the right,
// v down; a point p_C in the camera frame projects to u = fx x/z + cx, v = fy y/z + cy.
// Depth is the distance along the optical axis (p_C.z), in metres unless a name says mm.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/enum_names.h"
#include "core/geometry.h"
#include "core/name_value.h"

namespace supportbench {

// Intrinsics and working range of the depth camera (defaults: ASUS Xtion Pro, VGA).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 570.3;
  double fy = 570.3;
  double cx = 319.5;
  double cy = 239.5;
  double min_depth_m = 0.4;  // readings nearer than this are missing
  double max_depth_m = 4.0;  // readings farther than this are missing

  // The 3x3 camera matrix [fx 0 cx; 0 fy cy; 0 0 1].
  Eigen::Matrix3d K() const;
  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;
};

// One view: intrinsics and the pose of the camera frame C in the world W.
struct CameraView {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  Eigen::Isometry3d X_CW() const { return X_WC.inverse(); }
};

// A rig's distance rule by name (ViewRig::fit_to_scene true or false).
inline constexpr EnumNames<bool, 2> kRigDistanceNames{
    "rig distance", {{{true, "fitted to the pile"}, {false, "fixed"}}}};

// Default rig: `num_views` cameras on a circle around the pile, looking at its centre.
// With `fit_to_scene` the distance is fitted to the pile instead: the bounding sphere of the
// dynamic objects' box, times fit_margin, fills the narrower field of view, within
// [min_distance_m, max_distance_m]. 55 degrees of elevation at about a metre is where a
// humanoid's head camera (ARMAR-III: some 0.8 m above the table top, 0.5 m back) sees a
// table-top pile from.
struct ViewRig {
  int num_views = 3;
  double distance_m = 1.1;         // from the pile centre to each camera (unless fitted)
  double elevation_deg = 55;       // above the horizontal plane (horizontal = normal to gravity)
  double azimuth_offset_deg = 30;  // azimuth of the first camera; the others follow at 360/K
  bool fit_to_scene = false;
  double fit_margin = 1.15;
  double min_distance_m = 0.7;
  double max_distance_m = 1.6;
  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;

  // Every field, under the names a set's manifest records them in "render"
  // (scenes/json_archive.h): num_views as "views", fit_to_scene as "distance"
  // (kRigDistanceNames).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(NameValue<int>{"views", &num_views});
    a->Visit(SB_NVP(distance_m));
    a->Visit(SB_NVP(elevation_deg));
    a->Visit(SB_NVP(azimuth_offset_deg));
    a->Visit(NamedEnum<bool, decltype(kRigDistanceNames)>{"distance", &fit_to_scene,
                                                          &kRigDistanceNames});
    a->Visit(SB_NVP(fit_margin));
    a->Visit(SB_NVP(min_distance_m));
    a->Visit(SB_NVP(max_distance_m));
  }
};

// The rig of a generated set (`generate --views K`, the default set): K views fitted to each
// pile.
ViewRig GeneratedSetRig(int num_views);

// Pose X_WC (OpenCV convention) of a camera at p_WEye looking at p_WTarget; the image's
// up direction (-y_C) is as close to `up_W` as possible. Throws if eye == target or the
// view direction is parallel to up_W.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_WEye, const Eigen::Vector3d& p_WTarget,
                         const Eigen::Vector3d& up_W);

// World-frame bounding box of the dynamic objects (all objects if none is dynamic; empty
// for an empty scene), and its centre (the origin for an empty scene): where the default rig
// looks.
Eigen::AlignedBox3d PileBounds(const Scene& scene);
Eigen::Vector3d PileCentre(const Scene& scene);

// The distance of the rig's cameras from the pile centre: rig.distance_m, or fitted.
double RigDistance(const Scene& scene, const ViewRig& rig, const CameraIntrinsics& intrinsics);

// The default rig's views of a scene. "Up" is -gravity (world +z if gravity is zero).
std::vector<CameraView> DefaultViews(const Scene& scene, const ViewRig& rig,
                                     const CameraIntrinsics& intrinsics = {});

// Projects a world point: returns (u, v) and writes its depth p_C.z (m) to `depth_m`.
Eigen::Vector2d ProjectToPixel(const CameraView& view, const Eigen::Vector3d& p_W,
                               double* depth_m = nullptr);

// The world point seen at pixel (u, v) with depth `depth_m` (along the optical axis).
Eigen::Vector3d BackProjectToWorld(const CameraView& view, double u, double v, double depth_m);

}  // namespace supportbench
