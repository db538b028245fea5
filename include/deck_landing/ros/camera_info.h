// sensor_msgs/CameraInfo <-> the cameras' models, in one place: the simulator publishes the
// models as camera_info, the estimator takes its models back from camera_info (a real driver's
// or the simulator's). The models are distortion-free pinholes: camera_info carries plumb_bob
// with D = 0, R = I and P = [K | 0]. What camera_info cannot say (the front camera's mounting,
// axis_depression_rad) comes from the model already in use.
#pragma once

#include <cmath>
#include <string>

#include <sensor_msgs/CameraInfo.h>
#include <Eigen/Core>

#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/front_camera.h"

namespace deck_landing {
namespace camera_info {

/// A distortion-free pinhole of intrinsic matrix `k` and size `width_px` x `height_px`, in
/// `frame_id` (the header's stamp left zero).
inline sensor_msgs::CameraInfo fromIntrinsics(const Eigen::Matrix3d& k, int width_px, int height_px,
                                              const std::string& frame_id) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame_id;
  info.width = static_cast<std::uint32_t>(width_px);
  info.height = static_cast<std::uint32_t>(height_px);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      info.K[3 * r + c] = k(r, c);
      info.P[4 * r + c] = k(r, c);
    }
  }
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return info;
}

inline sensor_msgs::CameraInfo toCameraInfo(const geometry::FrontCameraModel& camera,
                                            const std::string& frame_id) {
  return fromIntrinsics(camera.intrinsicMatrix(), camera.width_px, camera.height_px, frame_id);
}

inline sensor_msgs::CameraInfo toCameraInfo(const geometry::BottomCameraModel& camera,
                                            const std::string& frame_id) {
  return fromIntrinsics(camera.intrinsicMatrix(), camera.width_px, camera.height_px, frame_id);
}

/// The front camera of `info`: its size, fields of view from fx and fy, principal point; the
/// mounting (axis_depression_rad) from `mounted`. False (and `out` unchanged) when a focal length
/// is not positive or the model is not valid; `why` then says which.
inline bool toFrontCameraModel(const sensor_msgs::CameraInfo& info,
                               const geometry::FrontCameraModel& mounted,
                               geometry::FrontCameraModel* out, std::string* why = nullptr) {
  const double fx = info.K[0], fy = info.K[4];
  if (!(fx > 0.0) || !(fy > 0.0)) {
    if (why)
      *why = "focal length not positive";
    return false;
  }
  geometry::FrontCameraModel camera = mounted;
  camera.width_px = static_cast<int>(info.width);
  camera.height_px = static_cast<int>(info.height);
  camera.fov_u_rad = 2.0 * std::atan(0.5 * info.width / fx);
  camera.fov_v_rad = 2.0 * std::atan(0.5 * info.height / fy);
  camera.u0_px = info.K[2];
  camera.v0_px = info.K[5];
  if (!camera.isValid(why))
    return false;
  *out = camera;
  return true;
}

/// The bottom camera of `info`: its size, k/f = 1/fx (Eqs. 9-12 have one focal length; fy is not
/// used), principal point. False (and `out` unchanged) when fx is not positive or the model is
/// not valid; `why` then says which.
inline bool toBottomCameraModel(const sensor_msgs::CameraInfo& info,
                                geometry::BottomCameraModel* out, std::string* why = nullptr) {
  const double fx = info.K[0];
  if (!(fx > 0.0)) {
    if (why)
      *why = "focal length not positive";
    return false;
  }
  geometry::BottomCameraModel camera;
  camera.width_px = static_cast<int>(info.width);
  camera.height_px = static_cast<int>(info.height);
  camera.k_over_f = 1.0 / fx;
  camera.u0_px = info.K[2];
  camera.v0_px = info.K[5];
  if (!camera.isValid(why))
    return false;
  *out = camera;
  return true;
}

}  // namespace camera_info
}  // namespace deck_landing
