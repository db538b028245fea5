// rostest: the whole loop in the simulator (sim_landing.launch), judged against its ground truth.
//   ~mode: "land"  - the mission lands; the landing error (the body-frame centre to the H centre,
//                    horizontal) must be at most ~max_landing_error_m and the drone must rest on
//                    the plate as config/landing_success.yaml defines it (the campaign's
//                    definition: scripts/deck_landing_metrics.py reads the same file).
//          "hover" - the mission hovers over the H (the launch file keeps it from landing); over
//                    ~hover_s of simulated time the estimation errors of x_l, y_l, z_l, roll,
//                    pitch and yaw are printed beside the paper's Table 1 or 2 (~table) and each
//                    standard deviation and maximum must be at least as good as the paper's.
//          "reach" - the mission goes through ~expect_transitions (in order) before the deadline:
//                    for a capability judged by where the mission gets to, not how it ends.
//          "abort" - the mission ends aborted (never landed), and a simulated second later the
//                    drone still flies, its height in N at least ~min_safe_altitude_m (a safe end).
//   ~deadline_wall_s: wall-clock limit of the wait.
//   ~expect_transitions (optional, list of strings): transitions the mission must have gone
//                    through, in this order (others may come between): "phase" or "phase:reason",
//                    e.g. ["approach", "search:leds_lost", "approach", "landed"]; checked once the
//                    mission has landed (land) or hovered ~hover_s (hover).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include "deck_landing/MissionStatus.h"
#include "deck_landing/StateEstimate.h"
#include "deck_landing/geometry/frames.h"

namespace dg = deck_landing::geometry;

namespace {

// What counts as a landing on the plate (config/landing_success.yaml).
struct LandingSuccessLimits {
  double plate_half_size_m;  ///< the drone's centre within this of the plate's, horizontally
  double resting_height_m;   ///< and less than this above it
};

LandingSuccessLimits landingSuccessLimits() {
  const YAML::Node file = YAML::LoadFile(DECK_LANDING_CONFIG_DIR "/landing_success.yaml");
  return {file["plate_half_size_m"].as<double>(), file["resting_height_m"].as<double>()};
}

// The sample of `history` (stamp [s], value) nearest to `t_s`; the estimate is compared with the
// truth at its own stamp, since the streams arrive on different threads and, in lockstep, in
// bursts.
template <typename T>
const T& nearest(const std::deque<std::pair<double, T>>& history, double t_s) {
  auto best = history.begin();
  for (auto it = history.begin(); it != history.end(); ++it) {
    if (std::fabs(it->first - t_s) < std::fabs(best->first - t_s))
      best = it;
  }
  return best->second;
}

struct Truth {
  bool valid = false;
  Eigen::Vector3d drone_n = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_b_n = Eigen::Matrix3d::Identity();
  Eigen::Vector3d deck_n = Eigen::Vector3d::Zero();
  bool deck_valid = false;
};

class ClosedLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    mode_ = pnh.param<std::string>("mode", "land");
    deadline_wall_s_ = pnh.param("deadline_wall_s", 240.0);
    status_sub_ = nh_.subscribe("mission_status", 100, &ClosedLoop::onStatus, this);
    drone_sub_ = nh_.subscribe("ground_truth/drone", 100, &ClosedLoop::onDrone, this);
    deck_sub_ = nh_.subscribe("ground_truth/deck", 100, &ClosedLoop::onDeck, this);
    estimate_sub_ = nh_.subscribe("state_estimate", 100, &ClosedLoop::onEstimate, this);
  }

  void onStatus(const deck_landing::MissionStatus::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->phase != phase_) {
      ROS_INFO("closed loop: %.2f s %s (%s)", msg->header.stamp.toSec(), msg->phase_name.c_str(),
               msg->reason.c_str());
      transitions_.push_back({msg->phase_name, msg->reason});
    }
    phase_ = msg->phase;
    go_arounds_ = msg->go_arounds;
    if (phase_ == deck_landing::MissionStatus::PHASE_HOVER && hover_since_s_ < 0.0)
      hover_since_s_ = msg->header.stamp.toSec();
  }
  void onDrone(const nav_msgs::Odometry::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& p = msg->pose.pose.position;
    const auto& q = msg->pose.pose.orientation;
    truth_.drone_n = Eigen::Vector3d(p.x, p.y, p.z);
    truth_.rotation_b_n = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    truth_.valid = true;
    drone_history_.emplace_back(msg->header.stamp.toSec(),
                                std::make_pair(truth_.drone_n, truth_.rotation_b_n));
    if (drone_history_.size() > 400)
      drone_history_.pop_front();
  }
  void onDeck(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    truth_.deck_n =
        Eigen::Vector3d(msg->pose.position.x, msg->pose.position.y, msg->pose.position.z);
    truth_.deck_valid = true;
    deck_history_.emplace_back(msg->header.stamp.toSec(), truth_.deck_n);
    if (deck_history_.size() > 400)
      deck_history_.pop_front();
  }
  void onEstimate(const deck_landing::StateEstimate::ConstPtr& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (mode_ != "hover" || !truth_.valid || !truth_.deck_valid || hover_since_s_ < 0.0)
      return;
    const double t = e->header.stamp.toSec();
    if (t < hover_since_s_ + settle_s_ || !e->position_valid || !e->yaw_valid)
      return;
    // Truth in the estimator's terms: the H centre relative to the drone in L, angles of Eq. 6.
    const auto& drone = nearest(drone_history_, t);
    const Eigen::Vector3d& deck = nearest(deck_history_, t);
    const Eigen::Matrix3d c_l_n = dg::rotationLocalToInertial();
    const Eigen::Vector3d rel_l = c_l_n.transpose() * (deck - drone.first);
    const dg::EulerAngles angles = dg::eulerAnglesFromRotation(c_l_n.transpose() * drone.second);
    const double errors[6] = {e->x_l - rel_l.x(),
                              e->y_l - rel_l.y(),
                              e->z_l - rel_l.z(),
                              dg::wrapAngle(e->roll - angles.roll_rad),
                              dg::wrapAngle(e->pitch - angles.pitch_rad),
                              dg::wrapAngle(e->yaw - angles.yaw_rad)};
    for (int i = 0; i < 6; ++i)
      errors_[i].push_back(errors[i]);
    last_sample_s_ = t;
    if (first_sample_s_ < 0.0)
      first_sample_s_ = t;
  }

  // Spins until `done` or the wall deadline.
  template <typename Done>
  bool waitFor(Done done) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(deadline_wall_s_);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (done())
          return true;
      }
      ros::WallDuration(0.02).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return done();
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::string mode_;
  double deadline_wall_s_ = 240.0;
  std::uint8_t phase_ = 255;
  std::uint32_t go_arounds_ = 0;
  std::vector<std::pair<std::string, std::string>> transitions_;  // (phase name, reason)
  Truth truth_;
  double hover_since_s_ = -1.0;
  double settle_s_ = 5.0;
  double first_sample_s_ = -1.0, last_sample_s_ = -1.0;
  std::vector<double> errors_[6];
  std::deque<std::pair<double, std::pair<Eigen::Vector3d, Eigen::Matrix3d>>> drone_history_;
  std::deque<std::pair<double, Eigen::Vector3d>> deck_history_;
  // Last, so that they are destroyed first: the spinner's callbacks write the members above.
  ros::Subscriber status_sub_, drone_sub_, deck_sub_, estimate_sub_;
};

struct Stat {
  double mean, std, max_abs;
};

Stat statOf(const std::vector<double>& v, double scale) {
  double sum = 0.0, sq = 0.0, max_abs = 0.0;
  for (double x : v) {
    sum += x * scale;
    max_abs = std::max(max_abs, std::fabs(x * scale));
  }
  const double mean = sum / v.size();
  for (double x : v)
    sq += (x * scale - mean) * (x * scale - mean);
  return {mean, std::sqrt(sq / v.size()), max_abs};
}

// Whether `expected` ("phase" or "phase:reason" entries) is an ordered subsequence of `seen`;
// `why` names the first entry not found.
bool containsInOrder(const std::vector<std::pair<std::string, std::string>>& seen,
                     const std::vector<std::string>& expected, std::string* why) {
  size_t next = 0;
  for (const std::string& entry : expected) {
    const size_t colon = entry.find(':');
    const std::string phase = entry.substr(0, colon);
    const std::string reason = colon == std::string::npos ? "" : entry.substr(colon + 1);
    while (next < seen.size() &&
           !(seen[next].first == phase && (reason.empty() || seen[next].second == reason)))
      ++next;
    if (next == seen.size()) {
      *why = "no transition '" + entry + "' in order";
      return false;
    }
    ++next;
  }
  return true;
}

std::string describe(const std::vector<std::pair<std::string, std::string>>& seen) {
  std::string text;
  for (const auto& t : seen)
    text += (text.empty() ? "" : " -> ") + t.first + " (" + t.second + ")";
  return text;
}

}  // namespace

TEST_F(ClosedLoop, Mission) {
  ros::NodeHandle pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  std::vector<std::string> expected;
  if (pnh.hasParam("expect_transitions"))
    ASSERT_TRUE(pnh.getParam("expect_transitions", expected))
        << "~expect_transitions: not a list of strings";
  const auto checkTransitions = [&] {
    std::string why;
    EXPECT_TRUE(containsInOrder(transitions_, expected, &why))
        << why << "; the mission went " << describe(transitions_);
  };
  if (mode_ == "reach") {
    ASSERT_FALSE(expected.empty()) << "mode reach needs ~expect_transitions";
    std::string why;
    const bool reached = waitFor([&] { return containsInOrder(transitions_, expected, &why); });
    std::lock_guard<std::mutex> lock(mutex_);
    std::printf("closed loop: the mission went %s\n", describe(transitions_).c_str());
    EXPECT_TRUE(reached) << why << "; the mission went " << describe(transitions_);
  } else if (mode_ == "abort") {
    const double min_safe_altitude_m = pnh.param("min_safe_altitude_m", 1.0);
    ASSERT_TRUE(waitFor([&] {
      return phase_ == deck_landing::MissionStatus::PHASE_LANDED ||
             phase_ == deck_landing::MissionStatus::PHASE_ABORTED;
    })) << "the mission neither landed nor aborted in time";
    ASSERT_EQ(phase_, deck_landing::MissionStatus::PHASE_ABORTED) << "the mission landed";
    const ros::Time aborted = ros::Time::now();
    ASSERT_TRUE(waitFor([&] { return (ros::Time::now() - aborted).toSec() > 1.0; }));
    std::lock_guard<std::mutex> lock(mutex_);
    std::printf("closed loop: aborted, at %.2f m in N a second later\n", truth_.drone_n.z());
    EXPECT_GE(truth_.drone_n.z(), min_safe_altitude_m) << "no safe end";
    checkTransitions();
  } else if (mode_ == "land") {
    const double max_error_m = pnh.param("max_landing_error_m", 0.10);
    ASSERT_TRUE(waitFor([&] {
      return phase_ == deck_landing::MissionStatus::PHASE_LANDED ||
             phase_ == deck_landing::MissionStatus::PHASE_ABORTED;
    })) << "the mission neither landed nor aborted in time";
    ASSERT_EQ(phase_, deck_landing::MissionStatus::PHASE_LANDED) << "the mission aborted";
    // Let the drone settle on the plate for a second of simulated time.
    const ros::Time landed = ros::Time::now();
    ASSERT_TRUE(waitFor([&] { return (ros::Time::now() - landed).toSec() > 1.0; }));
    std::lock_guard<std::mutex> lock(mutex_);
    const Eigen::Vector3d offset = truth_.drone_n - truth_.deck_n;
    const double error_m = std::hypot(offset.x(), offset.y());
    std::printf("closed loop: landed %.1f cm from the H centre, %.1f cm above it, %u go-arounds\n",
                100.0 * error_m, 100.0 * offset.z(), go_arounds_);
    EXPECT_LE(error_m, max_error_m);
    const LandingSuccessLimits success = landingSuccessLimits();
    EXPECT_LT(error_m, success.plate_half_size_m) << "the drone is not on the plate";
    EXPECT_LT(std::fabs(offset.z()), success.resting_height_m)
        << "the drone does not rest on the plate";
    checkTransitions();
  } else {
    const double hover_s = pnh.param("hover_s", 60.0);
    const std::string table = pnh.param<std::string>("table", "stationary");
    ASSERT_TRUE(waitFor([&] { return last_sample_s_ - first_sample_s_ >= hover_s; }))
        << "no " << hover_s << " s of hover (phase " << int(phase_) << ")";
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(phase_, deck_landing::MissionStatus::PHASE_HOVER);
    checkTransitions();
    // The paper's Tables 1 (stationary) and 2 (moving): mean, std, max abs; cm and degrees.
    const double paper_stationary[3][6] = {{-0.05, -0.44, 1.07, 0.13, -0.02, -0.28},
                                           {0.95, 1.01, 0.82, 0.22, 0.24, 0.63},
                                           {2.44, 2.95, 4.21, 1.12, 0.99, 2.05}};
    const double paper_moving[3][6] = {{2.75, -1.30, -1.74, -0.14, 0.15, -2.14},
                                       {1.34, 1.21, 3.15, 0.23, 0.35, 1.82},
                                       {7.43, 4.72, 8.55, 1.73, 1.56, 2.73}};
    const auto& paper = table == "moving" ? paper_moving : paper_stationary;
    const char* names[6] = {"x_l (cm)",  "y_l (cm)",    "z_l (cm)",
                            "phi (deg)", "theta (deg)", "psi (deg)"};
    std::printf("\nhover %.0f s, %s deck (paper's Table %s): ours | paper\n", hover_s,
                table.c_str(), table == "moving" ? "2" : "1");
    std::printf("%-12s %18s %18s %18s\n", "", "mean error", "std", "max abs error");
    for (int i = 0; i < 6; ++i) {
      const Stat s = statOf(errors_[i], i < 3 ? 100.0 : 180.0 / M_PI);
      std::printf("%-12s %8.2f | %7.2f %8.2f | %7.2f %8.2f | %7.2f\n", names[i], s.mean,
                  paper[0][i], s.std, paper[1][i], s.max_abs, paper[2][i]);
      EXPECT_LE(s.std, paper[1][i]) << names[i] << ": std worse than the paper's";
      EXPECT_LE(s.max_abs, paper[2][i]) << names[i] << ": max error worse than the paper's";
    }
    std::printf("(%zu samples)\n", errors_[0].size());
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "closed_loop_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
