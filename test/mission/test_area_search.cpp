// The area search's pattern (area_search.h) flown by a drone that follows its commands exactly:
// the spiral widens ring by ring to the area's radius with the nose outward, leaves no part of the
// area unseen, waits for a drone that lags, and comes home; the flow odometry integrates in L.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deck_landing/geometry/frames.h"
#include "deck_landing/mission/area_search.h"

namespace dm = deck_landing::mission;

namespace {

constexpr double kDt = 0.05;
constexpr double kYawRate = 0.35;  // the search's turn [rad/s]

// A drone that flies the pattern's velocity (at most max_speed_mps) and yaw rate.
struct Follower {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0.3;
  double max_speed_mps = 1e9;

  void step(const dm::AreaSearchCommand& command) {
    Eigen::Vector2d velocity = command.velocity_local_mps;
    if (velocity.norm() > max_speed_mps)
      velocity *= max_speed_mps / velocity.norm();
    position += velocity * kDt;
    yaw = deck_landing::geometry::wrapAngle(yaw + command.yaw_rate_radps * kDt);
  }
};

// Flies a whole pattern; every position and heading on the way; the last command.
struct Flight {
  std::vector<Eigen::Vector2d> positions;
  std::vector<double> yaws;
  dm::AreaSearchCommand last;
  double duration_s = 0.0;
};

Flight fly(dm::AreaSearch* search, Follower* drone, double timeout_s) {
  Flight flight;
  search->begin(drone->position, drone->yaw);
  for (double t = 0.0; t < timeout_s && search->active(); t += kDt) {
    flight.last = search->update(kDt, drone->position, drone->yaw);
    drone->step(flight.last);
    flight.positions.push_back(drone->position);
    flight.yaws.push_back(drone->yaw);
    flight.duration_s = t;
  }
  return flight;
}

// True when the ground point lies in the front camera's footprint from the pose: between
// `near_m` and `far_m` ahead of the drone, within `half_width_rad` of its nose.
bool seen(const Eigen::Vector2d& point, const Eigen::Vector2d& position, double yaw, double near_m,
          double far_m, double half_width_rad) {
  const Eigen::Vector2d offset = point - position;
  const double distance = offset.norm();
  if (distance < near_m || distance > far_m)
    return false;
  const double bearing = std::atan2(offset.y(), offset.x());
  return std::fabs(deck_landing::geometry::wrapAngle(bearing - yaw)) < half_width_rad;
}

}  // namespace

TEST(AreaSearch, WidensToTheAreasRadiusAndComesHome) {
  dm::AreaSearchParams params;
  params.radius_m = 5.0;
  params.ring_spacing_m = 2.0;
  dm::AreaSearch search(params, kYawRate);
  Follower drone;
  drone.position = Eigen::Vector2d(3.0, -1.0);
  const Eigen::Vector2d home = drone.position;
  const Flight flight = fly(&search, &drone, 600.0);
  ASSERT_TRUE(flight.last.exhausted) << "not home after " << flight.duration_s << " s";
  EXPECT_FALSE(search.active());
  EXPECT_LE((drone.position - home).norm(), params.home_tolerance_m);
  double farthest_m = 0.0;
  for (const Eigen::Vector2d& p : flight.positions)
    farthest_m = std::max(farthest_m, (p - home).norm());
  EXPECT_NEAR(farthest_m, params.radius_m, 0.3);
  // Along the spiral the ground speed stays at or below 1.5 times the pattern's speed.
  for (std::size_t i = 1; i < flight.positions.size(); ++i) {
    EXPECT_LE((flight.positions[i] - flight.positions[i - 1]).norm() / kDt,
              1.5 * params.speed_mps + 1e-9);
  }
}

TEST(AreaSearch, LooksOutwardSoThatNoPartOfTheAreaGoesUnseen) {
  dm::AreaSearchParams params;
  params.radius_m = 6.0;
  params.ring_spacing_m = 2.0;
  dm::AreaSearch search(params, kYawRate);
  Follower drone;
  const Flight flight = fly(&search, &drone, 600.0);
  ASSERT_TRUE(flight.last.exhausted);
  // The front camera from the search's 3 m ceiling: the ground 0.5-3 m ahead, +-30 degrees.
  // Every point of the area, and of the camera's reach beyond the last ring (3 m less the
  // spacing), is seen at some moment; only the blind spot under the centre is not.
  constexpr double kNearM = 0.5, kFarM = 3.0;
  const double reach_m = params.radius_m + kFarM - params.ring_spacing_m;
  int unseen = 0, points = 0;
  for (double x = -reach_m; x <= reach_m; x += 0.5) {
    for (double y = -reach_m; y <= reach_m; y += 0.5) {
      const Eigen::Vector2d point(x, y);
      if (point.norm() > reach_m || point.norm() <= kNearM)
        continue;
      ++points;
      bool any = false;
      for (std::size_t i = 0; i < flight.positions.size() && !any; ++i)
        any = seen(point, flight.positions[i], flight.yaws[i], kNearM, kFarM, M_PI / 6.0);
      unseen += !any;
    }
  }
  EXPECT_EQ(unseen, 0) << "of " << points << " points";
}

TEST(AreaSearch, ThePatternWaitsForADroneThatLags) {
  dm::AreaSearchParams params;
  params.radius_m = 4.0;
  params.speed_mps = 0.6;
  dm::AreaSearch search(params, kYawRate);
  Follower slow;
  slow.max_speed_mps = 0.2;  // a third of the pattern's speed (a headwind)
  const Flight flight = fly(&search, &slow, 1200.0);
  ASSERT_TRUE(flight.last.exhausted);
  double farthest_m = 0.0;
  for (const Eigen::Vector2d& p : flight.positions)
    farthest_m = std::max(farthest_m, p.norm());
  EXPECT_GT(farthest_m, params.radius_m - params.ring_spacing_m / 2.0);  // it got out there
}

TEST(AreaSearch, TurnsTheWayTheSearchTurns) {
  dm::AreaSearchParams params;
  for (const double rate : {kYawRate, -kYawRate}) {
    dm::AreaSearch search(params, rate);
    search.begin(Eigen::Vector2d::Zero(), 0.0);
    const dm::AreaSearchCommand first = search.update(kDt, Eigen::Vector2d::Zero(), 0.0);
    EXPECT_GT(first.yaw_rate_radps * rate, 0.0);
    EXPECT_FALSE(first.returning);
  }
}

TEST(AreaSearch, NonFiniteInputAsksForNothing) {
  dm::AreaSearch search(dm::AreaSearchParams(), kYawRate);
  search.begin(Eigen::Vector2d::Zero(), 0.0);
  const dm::AreaSearchCommand nan_position =
      search.update(kDt, Eigen::Vector2d(std::nan(""), 0.0), 0.0);
  EXPECT_TRUE(nan_position.velocity_local_mps.isZero());
  EXPECT_EQ(nan_position.yaw_rate_radps, 0.0);
  const dm::AreaSearchCommand inf_yaw = search.update(kDt, Eigen::Vector2d::Zero(), INFINITY);
  EXPECT_EQ(inf_yaw.yaw_rate_radps, 0.0);
  EXPECT_TRUE(search.active());
  // A pattern begun at a non-finite point never starts.
  search.begin(Eigen::Vector2d(INFINITY, 0.0), 0.0);
  EXPECT_FALSE(search.active());
}

TEST(AreaSearch, ARadiusOfZeroIsNoPattern) {
  dm::AreaSearchParams params;
  params.radius_m = 0.0;
  dm::AreaSearch search(params, kYawRate);
  search.begin(Eigen::Vector2d::Zero(), 0.0);
  EXPECT_FALSE(search.active());
}

TEST(AreaSearch, ParametersAreValidatedByTheirNames) {
  const auto why_invalid = [](const dm::AreaSearchParams& p) {
    std::string why;
    EXPECT_FALSE(p.isValid(&why));
    return why;
  };
  dm::AreaSearchParams p;
  std::string why;
  EXPECT_TRUE(p.isValid(&why)) << why;
  p.ring_spacing_m = 0.0;
  EXPECT_EQ(why_invalid(p).rfind("ring_spacing_m", 0), 0u);
  p = dm::AreaSearchParams();
  p.radius_m = std::nan("");
  EXPECT_EQ(why_invalid(p).rfind("radius_m", 0), 0u);
  p = dm::AreaSearchParams();
  p.speed_mps = -1.0;
  EXPECT_EQ(why_invalid(p).rfind("speed_mps", 0), 0u);
  p = dm::AreaSearchParams();
  p.home_tolerance_m = 0.0;
  EXPECT_EQ(why_invalid(p).rfind("home_tolerance_m", 0), 0u);
  EXPECT_THROW(dm::AreaSearch(p, kYawRate), std::invalid_argument);
  EXPECT_THROW(dm::AreaSearch(dm::AreaSearchParams(), 0.0), std::invalid_argument);
}

TEST(FlowOdometry, IntegratesTheFlowInLocalAtTheHeading) {
  dm::FlowOdometry odometry;
  EXPECT_FALSE(odometry.valid());
  // Facing east (yaw pi/2), 1 m/s forward for 2 s: 2 m east.
  for (int i = 0; i <= 40; ++i)
    odometry.update(i * kDt, Eigen::Vector2d(1.0, 0.0), M_PI_2, 0.3);
  EXPECT_TRUE(odometry.valid());
  EXPECT_NEAR(odometry.positionInLocal().x(), 0.0, 1e-9);
  EXPECT_NEAR(odometry.positionInLocal().y(), 2.0, 1e-9);
  // The same stamp again, one from the past and non-finite values are not integrated.
  odometry.update(2.0, Eigen::Vector2d(5.0, 0.0), 0.0, 0.3);
  odometry.update(1.0, Eigen::Vector2d(5.0, 0.0), 0.0, 0.3);
  odometry.update(2.1, Eigen::Vector2d(std::nan(""), 0.0), 0.0, 0.3);
  EXPECT_NEAR(odometry.positionInLocal().y(), 2.0, 1e-9);
  // A gap longer than max_gap_s (the flow lost): nothing is made up across it.
  odometry.update(10.0, Eigen::Vector2d(0.0, 1.0), 0.0, 0.3);
  EXPECT_NEAR(odometry.positionInLocal().norm(), 2.0, 1e-9);
  odometry.reset();
  EXPECT_FALSE(odometry.valid());
  EXPECT_TRUE(odometry.positionInLocal().isZero());
}
