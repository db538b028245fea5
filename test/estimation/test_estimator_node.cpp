// rostest: the Estimator nodelet, fed synthetic sensor messages consistent with a known pose (the
// H pixel from the geometry headers), converges to that pose, publishes at >= 20 Hz, feeds tf
// N -> L -> B (FrameBroadcaster), takes the bottom camera's model from camera_info, and counts NaN
// inputs without ever publishing a NaN.
#include <cmath>
#include <functional>
#include <string>

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/UInt64MultiArray.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <Eigen/Geometry>

#include "deck_landing/HSignDetection.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/estimation/estimator.h"
#include "deck_landing/estimation/estimator_ros.h"
#include "deck_landing/geometry/bottom_camera.h"
#include "deck_landing/geometry/frames.h"
#include "deck_landing/ros/message_checks.h"

namespace dg = deck_landing::geometry;
namespace de = deck_landing::estimation;

namespace {

constexpr double kGravity = 9.80665;

// The pose: the H centre relative to the drone in L, and the drone's attitude.
const Eigen::Vector3d kHInLocal(0.12, -0.08, 1.0);
dg::EulerAngles pose() {
  dg::EulerAngles a;
  a.roll_rad = 0.03;
  a.pitch_rad = -0.02;
  a.yaw_rad = 0.5;
  return a;
}

// A bottom camera unlike the default (k/f 1/600 instead of 0.00146): the estimate is only right if
// the estimator takes the model from camera_info.
dg::BottomCameraModel camera() {
  dg::BottomCameraModel c;
  c.k_over_f = 1.0 / 600.0;
  c.u0_px = 316.0;
  c.v0_px = 183.0;
  return c;
}

class Feeder {
 public:
  Feeder() {
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 50);
    sonar_pub_ = nh_.advertise<sensor_msgs::Range>("sonar", 10);
    h_pub_ = nh_.advertise<deck_landing::HSignDetection>("h_detection", 10);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("bottom_camera/camera_info", 1, true);
    sensor_msgs::CameraInfo info;
    const dg::BottomCameraModel c = camera();
    info.width = c.width_px;
    info.height = c.height_px;
    info.K = {c.focalLengthPx(), 0, c.u0_px, 0, c.focalLengthPx(), c.v0_px, 0, 0, 1};
    info_pub_.publish(info);
  }

  // One tick of every sensor, stamped now; `poison` puts a NaN in each.
  void publish(bool poison) {
    const ros::Time now = ros::Time::now();
    const dg::EulerAngles a = pose();
    const Eigen::Matrix3d c_bl = dg::rotationBodyToLocal(a);
    // IMU in REP-103 (FLU body in ENU), as the estimator's default parameters expect.
    const Eigen::Matrix3d flu_from_b = Eigen::Vector3d(1, -1, -1).asDiagonal();
    const Eigen::Matrix3d r = dg::rotationLocalToInertial() * c_bl * flu_from_b;
    const Eigen::Quaterniond q(r);
    sensor_msgs::Imu imu;
    imu.header.stamp = now;
    imu.header.frame_id = "imu";
    imu.orientation.w = poison ? NAN : q.w();
    imu.orientation.x = q.x();
    imu.orientation.y = q.y();
    imu.orientation.z = q.z();
    const Eigen::Vector3d f = flu_from_b * (c_bl.transpose() * Eigen::Vector3d(0, 0, -kGravity));
    imu.linear_acceleration.x = f.x();
    imu.linear_acceleration.y = f.y();
    imu.linear_acceleration.z = f.z();
    imu_pub_.publish(imu);

    sensor_msgs::Range sonar;
    sonar.header.stamp = now;
    sonar.min_range = 0.02;
    sonar.max_range = 6.0;
    sonar.range = poison ? NAN : kHInLocal.z() / (std::cos(a.roll_rad) * std::cos(a.pitch_rad));
    sonar_pub_.publish(sonar);

    // The H's pixel and angle through the same pinhole model (Eqs. 7-10).
    const dg::BottomCameraModel cam = camera();
    Eigen::Vector2d uv, uv_probe;
    const Eigen::Vector3d axis_l(std::cos(0.0), std::sin(0.0), 0.0);  // pad set angle delta = 0
    EXPECT_TRUE(cam.project(c_bl.transpose() * kHInLocal, &uv));
    EXPECT_TRUE(cam.project(c_bl.transpose() * (kHInLocal + 0.05 * axis_l), &uv_probe));
    const Eigen::Vector2d d = uv_probe - uv;
    deck_landing::HSignDetection h;
    h.header.stamp = now;
    h.header.frame_id = "bottom_camera_optical";
    h.found = true;
    h.u = poison ? NAN : uv.x();
    h.v = uv.y();
    h.angle = dg::wrapHalfTurn(std::atan2(d.x(), d.y()));
    h_pub_.publish(h);
  }

 private:
  ros::NodeHandle nh_;
  ros::Publisher imu_pub_, sonar_pub_, h_pub_, info_pub_;
};

// Calls `step` every 20 ms until `done` or `timeout_s` of wall time.
bool waitFor(const std::function<void()>& step, const std::function<bool()>& done,
             double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    step();
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

bool converged(const deck_landing::StateEstimate& e) {
  const dg::EulerAngles a = pose();
  return e.stage == deck_landing::StateEstimate::STAGE_LANDING && e.position_valid &&
         e.altitude_valid && e.attitude_valid && e.yaw_valid &&
         std::fabs(e.x_l - kHInLocal.x()) < 0.005 && std::fabs(e.y_l - kHInLocal.y()) < 0.005 &&
         std::fabs(e.z_l - kHInLocal.z()) < 0.005 && std::fabs(e.roll - a.roll_rad) < 0.005 &&
         std::fabs(e.pitch - a.pitch_rad) < 0.005 &&
         std::fabs(dg::wrapAngle(e.yaw - a.yaw_rad)) < 0.01;
}

std::uint64_t nonFinite(const std_msgs::UInt64MultiArray& table, de::InputSource source) {
  const int reasons = static_cast<int>(de::RejectReason::kCount);
  const std::size_t index =
      static_cast<int>(source) * reasons + static_cast<int>(de::RejectReason::kNonFinite);
  return index < table.data.size() ? table.data[index] : 0;
}

}  // namespace

TEST(EstimatorNode, ConvergesToTheTruthAndPublishesTf) {
  ros::NodeHandle nh;
  Feeder feeder;
  deck_landing::StateEstimate last;
  int received = 0;
  ros::Subscriber sub = nh.subscribe<deck_landing::StateEstimate>(
      "state_estimate", 100, [&](const deck_landing::StateEstimate::ConstPtr& msg) {
        last = *msg;
        ++received;
      });
  ASSERT_TRUE(waitFor([&] { feeder.publish(false); },
                      [&] { return received > 0 && converged(last); }, 30.0))
      << "x " << last.x_l << " y " << last.y_l << " z " << last.z_l << " yaw " << last.yaw
      << " stage " << int(last.stage);

  // Rate: at least 20 Hz of state_estimate.
  received = 0;
  const ros::WallTime start = ros::WallTime::now();
  waitFor([&] { feeder.publish(false); }, [] { return false; }, 2.0);
  const double rate = received / (ros::WallTime::now() - start).toSec();
  EXPECT_GE(rate, 20.0 * 0.9);
  EXPECT_TRUE(converged(last));

  // tf N -> L -> B through the FrameBroadcaster: the H (at the origin of N) seen from B.
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitFor([&] { feeder.publish(false); },
                      [&] { return buffer.canTransform("B", "N", ros::Time(0)); }, 10.0));
  const Eigen::Isometry3d b_from_n =
      tf2::transformToEigen(buffer.lookupTransform("B", "N", ros::Time(0)));
  const Eigen::Vector3d h_in_b = b_from_n * Eigen::Vector3d::Zero();
  const Eigen::Vector3d expected = dg::rotationBodyToLocal(pose()).transpose() * kHInLocal;
  EXPECT_LT((h_in_b - expected).norm(), 0.01)
      << h_in_b.transpose() << " vs " << expected.transpose();
}

TEST(EstimatorNode, NanInputsAreCountedAndNeverReachTheOutput) {
  ros::NodeHandle nh;
  Feeder feeder;
  deck_landing::StateEstimate last;
  bool any_non_finite = false;
  int received = 0;
  ros::Subscriber sub = nh.subscribe<deck_landing::StateEstimate>(
      "state_estimate", 100, [&](const deck_landing::StateEstimate::ConstPtr& msg) {
        last = *msg;
        ++received;
        if (!deck_landing::ros_checks::allFinite(*msg) || !std::isfinite(msg->deck_heave))
          any_non_finite = true;
      });
  std_msgs::UInt64MultiArray table;
  bool have_table = false;
  ros::Subscriber count_sub = nh.subscribe<std_msgs::UInt64MultiArray>(
      "estimator/rejected_inputs", 10, [&](const std_msgs::UInt64MultiArray::ConstPtr& msg) {
        table = *msg;
        have_table = true;
      });
  ASSERT_TRUE(
      waitFor([&] { feeder.publish(false); }, [&] { return have_table && converged(last); }, 30.0));
  const std::uint64_t imu0 = nonFinite(table, de::InputSource::kImu);
  const std::uint64_t sonar0 = nonFinite(table, de::InputSource::kSonar);
  const std::uint64_t h0 = nonFinite(table, de::InputSource::kH);
  // Poisoned messages only, until every source's counter has moved by at least 10.
  ASSERT_TRUE(waitFor([&] { feeder.publish(true); },
                      [&] {
                        return nonFinite(table, de::InputSource::kImu) >= imu0 + 10 &&
                               nonFinite(table, de::InputSource::kSonar) >= sonar0 + 10 &&
                               nonFinite(table, de::InputSource::kH) >= h0 + 10;
                      },
                      20.0))
      << "imu " << nonFinite(table, de::InputSource::kImu) << " sonar "
      << nonFinite(table, de::InputSource::kSonar) << " h "
      << nonFinite(table, de::InputSource::kH);
  EXPECT_FALSE(any_non_finite);
  // And good data brings it back (the NaN never entered the filters).
  received = 0;
  EXPECT_TRUE(waitFor([&] { feeder.publish(false); },
                      [&] { return received > 5 && converged(last); }, 10.0));
  EXPECT_FALSE(any_non_finite);
}

TEST(EstimatorRos, ABadParameterStopsStartUpNamingIt) {
  ros::NodeHandle nh;
  ros::NodeHandle bad("~bad_estimator");
  bad.setParam("kf2/gate_nis", -3.0);
  try {
    deck_landing::EstimatorRos estimator(nh, bad);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(bad.resolveName("kf2/gate_nis") + " must be"),
              std::string::npos)
        << error.what();
  }
  bad.deleteParam("kf2/gate_nis");
  bad.setParam("approach_model", "guess");
  EXPECT_THROW(deck_landing::EstimatorRos(nh, bad), std::invalid_argument);
  bad.setParam("approach_model", "paper");
  bad.setParam("publish_rate_hz", 5.0);  // below the 20 Hz the issue asks for
  EXPECT_THROW(deck_landing::EstimatorRos(nh, bad), std::invalid_argument);
  bad.deleteParam("publish_rate_hz");
  EXPECT_NO_THROW(deck_landing::EstimatorRos(nh, bad));
}

// A key no field of the list has, under the namespace or in one of its groups, stops start-up
// naming it: read by nobody, it would leave its field at the default without a word.
TEST(EstimatorRos, AMisspeltKeyStopsStartUpNamingIt) {
  ros::NodeHandle nh;
  ros::NodeHandle ns("~misspelt_estimator");
  for (const std::string key : {"kf1/sonar_sigma", "horizon", "approach/gate", "kf3/gate_nis"}) {
    ns.setParam(key, 0.5);
    try {
      deck_landing::EstimatorRos estimator(nh, ns);
      ADD_FAILURE() << "no exception for " << key;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what())
                    .find(ns.resolveName(key) + " is not a parameter of the estimator"),
                std::string::npos)
          << error.what();
    }
    ns.deleteParam(key);
  }
  // The right spelling of each loads.
  ns.setParam("kf1/sonar_sigma_m", 0.02);
  ns.setParam("horizon_s", 0.4);
  EXPECT_NO_THROW(deck_landing::EstimatorRos(nh, ns));
  ns.deleteParam("kf1/sonar_sigma_m");
  ns.deleteParam("horizon_s");
}

// Every /rosout message seen so far (the nodelets log there through the manager).
std::vector<rosgraph_msgs::Log> g_log;
void onLog(const rosgraph_msgs::Log::ConstPtr& log) {
  g_log.push_back(*log);
}
bool logged(std::uint8_t level, const std::string& text) {
  return std::any_of(g_log.begin(), g_log.end(), [&](const rosgraph_msgs::Log& log) {
    return log.level == level && log.msg.find(text) != std::string::npos;
  });
}

// The same through the nodelet manager of estimator.test: the load fails and the fatal message in
// /rosout names the key.
TEST(EstimatorNodeletLoad, AMisspeltKeyFailsTheLoadNamingIt) {
  ros::NodeHandle nh;
  // Spun by waitFor() below, on this thread; connected to the manager (and to this process).
  const ros::Subscriber log_sub = nh.subscribe("/rosout", 200, onLog);
  ASSERT_TRUE(waitFor([] {}, [&] { return log_sub.getNumPublishers() >= 2; }, 10.0));
  ros::param::set("/misspelt_estimator/kf2/gate_nis_99", 16.27);
  ASSERT_TRUE(ros::service::waitForService("/manager/load_nodelet", 10000));
  nodelet::NodeletLoad load;
  load.request.name = "/misspelt_estimator";
  load.request.type = "deck_landing/Estimator";
  const bool answered = ros::service::call("/manager/load_nodelet", load);
  EXPECT_FALSE(answered && load.response.success);
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto& names = list.response.nodelets;
  EXPECT_EQ(std::find(names.begin(), names.end(), "/misspelt_estimator"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "/estimator"), names.end());
  EXPECT_TRUE(waitFor([] {},
                      [] {
                        return logged(rosgraph_msgs::Log::FATAL,
                                      "estimator: parameter /misspelt_estimator/kf2/gate_nis_99 is "
                                      "not a parameter of the estimator");
                      },
                      5.0));
  ros::param::del("/misspelt_estimator");
}

TEST(EstimatorRos, ImuConventionsGiveTheSameSample) {
  // One attitude, written once as REP-103 (FLU in ENU) and once in the paper's frames (B in L).
  const dg::EulerAngles a = pose();
  const Eigen::Matrix3d c_bl = dg::rotationBodyToLocal(a);
  const Eigen::Matrix3d flu_from_b = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d rates_b(0.1, -0.2, 0.3), force_b(0.5, -0.4, -9.7);
  const auto message = [](const Eigen::Matrix3d& r, const Eigen::Vector3d& w,
                          const Eigen::Vector3d& f) {
    sensor_msgs::Imu m;
    const Eigen::Quaterniond q(r);
    m.orientation.w = q.w();
    m.orientation.x = q.x();
    m.orientation.y = q.y();
    m.orientation.z = q.z();
    m.angular_velocity.x = w.x();
    m.angular_velocity.y = w.y();
    m.angular_velocity.z = w.z();
    m.linear_acceleration.x = f.x();
    m.linear_acceleration.y = f.y();
    m.linear_acceleration.z = f.z();
    return m;
  };
  deck_landing::EstimatorRosParams rep103, paper;
  paper.imu_world_frame = "ned";
  paper.imu_body_frame = "frd";
  de::ImuSample s1, s2;
  ASSERT_TRUE(deck_landing::EstimatorRos::toSample(
      message(dg::rotationLocalToInertial() * c_bl * flu_from_b, flu_from_b * rates_b,
              flu_from_b * force_b),
      rep103, &s1));
  ASSERT_TRUE(deck_landing::EstimatorRos::toSample(message(c_bl, rates_b, force_b), paper, &s2));
  for (const de::ImuSample* s : {&s1, &s2}) {
    EXPECT_NEAR(s->roll_rad, a.roll_rad, 1e-9);
    EXPECT_NEAR(s->pitch_rad, a.pitch_rad, 1e-9);
    EXPECT_NEAR(s->yaw_rad, a.yaw_rad, 1e-9);
    EXPECT_TRUE(s->has_rates && s->has_specific_force);
    EXPECT_LT((s->body_rates_radps - rates_b).norm(), 1e-9);
    EXPECT_LT((s->specific_force_mps2 - force_b).norm(), 1e-9);
  }
  // A message without orientation is refused; one without acceleration says so.
  sensor_msgs::Imu none = message(c_bl, rates_b, Eigen::Vector3d::Zero());
  EXPECT_TRUE(deck_landing::EstimatorRos::toSample(none, paper, &s2));
  EXPECT_FALSE(s2.has_specific_force);
  none.orientation_covariance[0] = -1.0;
  EXPECT_FALSE(deck_landing::EstimatorRos::toSample(none, paper, &s2));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_estimator_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
