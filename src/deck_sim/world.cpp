#include "deck_sim/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "deck_landing/params/validation.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::fail;
using dp::FieldList;

namespace dg = deck_landing::geometry;

namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d toEigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

btTransform toBt(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(pose.translation()));
}

Eigen::Isometry3d toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  pose.translation() = toEigen(t.getOrigin());
  return pose;
}

// Collision groups: the drone's own, so that the sonar's ray can skip it.
constexpr int kDroneGroup = 1 << 6;
constexpr int kAllGroups = -1;

// Below these speeds relative to the surface it touches, a drone with its rotors off rests.
constexpr double kRestSpeedMps = 0.005;
constexpr double kRestTurnRadps = 0.05;

// A contact closer than this counts as touching [m].
constexpr double kContactDistanceM = 0.003;

// The ray test skips the drone's own hull.
struct RayIgnoringBody : public btCollisionWorld::ClosestRayResultCallback {
  RayIgnoringBody(const btVector3& from, const btVector3& to, const btCollisionObject* ignored)
      : ClosestRayResultCallback(from, to), ignored_(ignored) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (proxy->m_clientObject == ignored_)
      return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* ignored_;
};

double firstOrderGain(double dt_s, double tau_s) {
  return 1.0 - std::exp(-dt_s / tau_s);
}

}  // namespace

const char* flightModeName(FlightMode mode) {
  switch (mode) {
    case FlightMode::kLanded:
      return "landed";
    case FlightMode::kTakingOff:
      return "taking_off";
    case FlightMode::kFlying:
      return "flying";
    case FlightMode::kLanding:
      return "landing";
    case FlightMode::kEmergency:
      return "emergency";
  }
  return "unknown";
}

Eigen::Matrix3d bodyToInertial(const dg::EulerAngles& angles) {
  return dg::rotationLocalToInertial() * dg::rotationBodyToLocal(angles);
}

dg::EulerAngles eulerFromBodyToInertial(const Eigen::Matrix3d& body_to_inertial) {
  return dg::eulerAnglesFromRotation(dg::rotationLocalToInertial().transpose() * body_to_inertial);
}

FieldList fieldList(DroneParams& p, const std::string& prefix) {
  const auto tc = [&](const char* key, double& value, const char* doc) {
    return dp::real(prefix + key, value, "s", Bounds::positive(), doc);
  };
  return {
      dp::real(prefix + "mass_kg", p.mass_kg, "kg", Bounds::positive(), "the drone's mass"),
      dp::vector(prefix + "body_size_m", p.body_size_m.data(), 3, "m", Bounds::positive(),
                 "collision box along x_B, y_B, z_B"),
      dp::real(prefix + "lens_above_bottom_m", p.lens_above_bottom_m, "m", Bounds::nonNegative(),
               "bottom lens above the box's bottom face, below body_size_m[2]"),
      tc("attitude_time_constant_s", p.attitude_time_constant_s, "first-order roll/pitch response"),
      tc("yaw_rate_time_constant_s", p.yaw_rate_time_constant_s, "first-order yaw-rate response"),
      tc("vertical_speed_time_constant_s", p.vertical_speed_time_constant_s,
         "first-order vertical-speed response"),
      dp::real(prefix + "max_tilt_rad", p.max_tilt_rad, "rad", Bounds::aboveUpTo(0.0, 0.6),
               "saturation of u1, u2"),
      dp::real(prefix + "max_yaw_rate_radps", p.max_yaw_rate_radps, "rad/s", Bounds::positive(),
               "saturation of u3"),
      dp::real(prefix + "max_vertical_speed_mps", p.max_vertical_speed_mps, "m/s",
               Bounds::positive(), "saturation of u4"),
      dp::real(prefix + "max_vertical_accel_mps2", p.max_vertical_accel_mps2, "m/s^2",
               Bounds::positive(), "vertical acceleration limit"),
      dp::real(prefix + "max_thrust_to_weight", p.max_thrust_to_weight, "-",
               Bounds{1.0, INFINITY, true}, "thrust limit over weight, above 1"),
      dp::real(prefix + "horizontal_drag_n_s_per_m", p.horizontal_drag_n_s_per_m, "N s/m",
               Bounds::nonNegative(), "linear drag on the air-relative velocity"),
      dp::real(prefix + "vertical_drag_n_s_per_m", p.vertical_drag_n_s_per_m, "N s/m",
               Bounds::nonNegative(), "linear vertical drag"),
      dp::real(prefix + "takeoff_height_m", p.takeoff_height_m, "m", Bounds::positive(),
               "takeoff climbs to this height above the surface"),
      dp::real(prefix + "takeoff_speed_mps", p.takeoff_speed_mps, "m/s", Bounds::positive(),
               "climb speed of the takeoff"),
      dp::real(prefix + "land_speed_mps", p.land_speed_mps, "m/s", Bounds::positive(),
               "descent speed of the landing"),
      tc("command_timeout_s", p.command_timeout_s, "no command for this long: hover"),
      dp::real(prefix + "friction", p.friction, "-", Bounds::nonNegative(), "contact friction"),
      dp::real(prefix + "restitution", p.restitution, "-", Bounds::within(0.0, 1.0),
               "contact restitution"),
      dp::boolean(prefix + "hover_mode", p.hover_mode,
                  "firmware hover: an all-zero command holds the optical-flow velocity at zero"),
      dp::real(prefix + "hover_velocity_time_constant_s", p.hover_velocity_time_constant_s, "s",
               Bounds::aboveUpTo(0.0, 10.0), "the hover loop's velocity response"),
      dp::real(prefix + "hover_integral_time_s", p.hover_integral_time_s, "s",
               Bounds::aboveUpTo(0.0, 100.0), "the hover loop's integral time"),
  };
}

bool DroneParams::isValid(std::string* why) const {
  DroneParams copy = *this;
  if (!dp::checkFields(fieldList(copy), why))
    return false;
  if (lens_above_bottom_m >= body_size_m.z())
    return fail(why, "lens_above_bottom_m must lie in [0, body_size_m[2])");
  return true;
}

bool WorldParams::isValid(std::string* why) const {
  if (!std::isfinite(floor_height_m) || floor_height_m > 0.0)
    return fail(why, "floor_height_m must be finite and not above the deck (<= 0)");
  if (!dp::positiveFinite(gravity_mps2))
    return fail(why, "gravity_mps2 must be positive");
  if (!dp::positiveFinite(deck_size_m.x()) || !dp::positiveFinite(deck_size_m.y()))
    return fail(why, "deck_size_m must be two positive sizes");
  if (!dp::positiveFinite(deck_thickness_m))
    return fail(why, "deck_thickness_m must be positive");
  if (!std::isfinite(deck_friction) || deck_friction < 0.0)
    return fail(why, "deck_friction must not be negative");
  return true;
}

World::World(const WorldParams& world, const DroneParams& drone,
             std::shared_ptr<const DeckMotionModel> deck, const DroneStart& start)
    : world_params_(world), drone_params_(drone), deck_(std::move(deck)) {
  std::string why;
  if (!world_params_.isValid(&why))
    throw std::invalid_argument("world: " + why);
  if (!drone_params_.isValid(&why))
    throw std::invalid_argument("drone: " + why);
  if (!deck_)
    throw std::invalid_argument("world: no deck motion model");
  if (!start.position_m.allFinite() || !std::isfinite(start.yaw_rad))
    throw std::invalid_argument("initial: position and yaw must be finite");

  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                        solver_.get(), collision_config_.get());
  dynamics_->setGravity(btVector3(0, 0, -world_params_.gravity_mps2));

  addFloor();
  addDeck();
  addDrone(start);

  yaw_target_rad_ = start.yaw_rad;
  if (start.flying) {
    mode_ = FlightMode::kFlying;  // hovering: the watchdog holds zero set-points
  }
}

void World::addFloor() {
  // The floor: a static plane.
  floor_shape_ =
      std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), world_params_.floor_height_m);
  floor_motion_ = std::make_unique<btDefaultMotionState>(btTransform::getIdentity());
  floor_body_ = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(0.0, floor_motion_.get(), floor_shape_.get()));
  floor_body_->setFriction(world_params_.deck_friction);
  dynamics_->addRigidBody(floor_body_.get());
}

void World::addDeck() {
  // The deck: a kinematic box whose top face is the deck frame's z = 0 plane. The deck frame's x is
  // the pad's y and its y the pad's x (deck_motion.h).
  deck_shape_ = std::make_unique<btBoxShape>(btVector3(0.5 * world_params_.deck_size_m.y(),
                                                       0.5 * world_params_.deck_size_m.x(),
                                                       0.5 * world_params_.deck_thickness_m));
  Eigen::Isometry3d deck_box = deck_->poseAt(0.0);
  deck_box.translate(Eigen::Vector3d(0, 0, -0.5 * world_params_.deck_thickness_m));
  deck_motion_ = std::make_unique<btDefaultMotionState>(toBt(deck_box));
  deck_body_ = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(0.0, deck_motion_.get(), deck_shape_.get()));
  deck_body_->setCollisionFlags(deck_body_->getCollisionFlags() |
                                btCollisionObject::CF_KINEMATIC_OBJECT);
  deck_body_->setActivationState(DISABLE_DEACTIVATION);
  deck_body_->setFriction(world_params_.deck_friction);
  dynamics_->addRigidBody(deck_body_.get());
}

void World::addDrone(const DroneStart& start) {
  // The drone: a box whose bottom face is lens_above_bottom_m below B's origin (z_B is down).
  const Eigen::Vector3d half = 0.5 * drone_params_.body_size_m;
  drone_box_ = std::make_unique<btBoxShape>(toBt(half));
  auto compound = std::make_unique<btCompoundShape>();
  compound->addChildShape(
      btTransform(btQuaternion::getIdentity(),
                  btVector3(0, 0, -(half.z() - drone_params_.lens_above_bottom_m))),
      drone_box_.get());
  drone_shape_ = std::move(compound);
  btVector3 inertia(0, 0, 0);
  drone_box_->calculateLocalInertia(drone_params_.mass_kg, inertia);

  dg::EulerAngles attitude;
  attitude.yaw_rad = start.yaw_rad;
  Eigen::Isometry3d drone_pose = Eigen::Isometry3d::Identity();
  drone_pose.linear() = bodyToInertial(attitude);
  drone_pose.translation() = start.position_m;
  if (!start.flying) {
    // Rest on whatever is below the start position (the floor or the deck), 1 mm above it.
    double distance = 0.0;
    const Eigen::Vector3d above(start.position_m.x(), start.position_m.y(), 50.0);
    if (!rayTest(above, -Eigen::Vector3d::UnitZ(), 100.0, &distance))
      throw std::invalid_argument("initial: nothing below the start position to rest on");
    drone_pose.translation().z() = above.z() - distance + drone_params_.lens_above_bottom_m + 1e-3;
  }
  drone_motion_ = std::make_unique<btDefaultMotionState>(toBt(drone_pose));
  btRigidBody::btRigidBodyConstructionInfo info(drone_params_.mass_kg, drone_motion_.get(),
                                                drone_shape_.get(), inertia);
  info.m_friction = drone_params_.friction;
  info.m_restitution = drone_params_.restitution;
  drone_body_ = std::make_unique<btRigidBody>(info);
  drone_body_->setActivationState(DISABLE_DEACTIVATION);
  dynamics_->addRigidBody(drone_body_.get(), kDroneGroup, kAllGroups);
}

World::~World() {
  if (dynamics_) {
    dynamics_->removeRigidBody(drone_body_.get());
    dynamics_->removeRigidBody(deck_body_.get());
    dynamics_->removeRigidBody(floor_body_.get());
  }
}

bool World::rotorsOn() const {
  return mode_ == FlightMode::kTakingOff || mode_ == FlightMode::kFlying ||
         mode_ == FlightMode::kLanding;
}

namespace {
bool finiteCommand(const AttitudeSetpoint& sp) {
  return std::isfinite(sp.roll_rad) && std::isfinite(sp.pitch_rad) &&
         std::isfinite(sp.yaw_rate_radps) && std::isfinite(sp.vertical_speed_mps);
}
AttitudeSetpoint clampCommand(const AttitudeSetpoint& sp, const DroneParams& p) {
  AttitudeSetpoint clamped;
  clamped.roll_rad = std::clamp(sp.roll_rad, -p.max_tilt_rad, p.max_tilt_rad);
  clamped.pitch_rad = std::clamp(sp.pitch_rad, -p.max_tilt_rad, p.max_tilt_rad);
  clamped.yaw_rate_radps =
      std::clamp(sp.yaw_rate_radps, -p.max_yaw_rate_radps, p.max_yaw_rate_radps);
  clamped.vertical_speed_mps =
      std::clamp(sp.vertical_speed_mps, -p.max_vertical_speed_mps, p.max_vertical_speed_mps);
  return clamped;
}
bool sameCommand(const AttitudeSetpoint& a, const AttitudeSetpoint& b) {
  return a.roll_rad == b.roll_rad && a.pitch_rad == b.pitch_rad &&
         a.yaw_rate_radps == b.yaw_rate_radps && a.vertical_speed_mps == b.vertical_speed_mps;
}
}  // namespace

CommandResult World::checkCommand(const AttitudeSetpoint& sp) const {
  if (!finiteCommand(sp))
    return CommandResult::kRejected;
  if (mode_ != FlightMode::kFlying)
    return CommandResult::kNotFlying;
  return sameCommand(clampCommand(sp, drone_params_), sp) ? CommandResult::kAccepted
                                                          : CommandResult::kClamped;
}

CommandResult World::setCommand(const AttitudeSetpoint& sp) {
  const CommandResult result = checkCommand(sp);
  // A NaN or inf: the safe answer to a broken controller is to hover now rather than keep its
  // last command.
  command_ =
      result == CommandResult::kRejected ? AttitudeSetpoint() : clampCommand(sp, drone_params_);
  command_time_s_ = time_s_;
  return result;
}

bool World::takeoff() {
  if (mode_ != FlightMode::kLanded)
    return false;
  // The inner loops start from the attitude the drone rests in (a tilted deck) and level out.
  const DroneState s = droneState();
  roll_state_rad_ = s.attitude.roll_rad;
  pitch_state_rad_ = s.attitude.pitch_rad;
  yaw_rate_state_radps_ = 0.0;
  yaw_target_rad_ = s.attitude.yaw_rad;
  mode_ = FlightMode::kTakingOff;
  return true;
}

bool World::land() {
  if (mode_ != FlightMode::kFlying && mode_ != FlightMode::kTakingOff)
    return false;
  mode_ = FlightMode::kLanding;
  return true;
}

void World::toggleEmergency() {
  mode_ = mode_ == FlightMode::kEmergency ? FlightMode::kLanded : FlightMode::kEmergency;
}

double World::heightAboveSurface() const {
  double distance = 0.0;
  const Eigen::Vector3d origin = toEigen(drone_body_->getWorldTransform().getOrigin());
  if (!rayTest(origin, -Eigen::Vector3d::UnitZ(), 100.0, &distance))
    return 100.0;
  return distance;
}

void World::applyInnerLoops(double dt_s) {
  const DroneParams& p = drone_params_;
  AttitudeSetpoint sp;  // zero: hover
  watchdog_active_ = false;
  switch (mode_) {
    case FlightMode::kTakingOff:
      sp.vertical_speed_mps = p.takeoff_speed_mps;
      // Level off early by the vertical loop's lag so that the climb ends at the takeoff height.
      if (heightAboveSurface() >=
          p.takeoff_height_m - p.takeoff_speed_mps * p.vertical_speed_time_constant_s) {
        mode_ = FlightMode::kFlying;
        command_ = AttitudeSetpoint();
        command_time_s_ = time_s_;  // hover until the first command
        sp.vertical_speed_mps = 0.0;
      }
      break;
    case FlightMode::kLanding:
      sp.vertical_speed_mps = -p.land_speed_mps;
      break;
    case FlightMode::kFlying:
      // The real drone's watchdog: without a fresh command it hovers in place.
      if (time_s_ - command_time_s_ > p.command_timeout_s) {
        watchdog_active_ = true;
      } else {
        sp = command_;
      }
      break;
    default:
      hover_engaged_ = false;
      return;  // rotors off
  }
  // The firmware's hover: an all-zero command (or none: the watchdog, takeoff, landing) holds the
  // flow's velocity at zero instead of flying level.
  const bool hover_now = p.hover_mode && sp.roll_rad == 0.0 && sp.pitch_rad == 0.0 &&
                         sp.yaw_rate_radps == 0.0 &&
                         (mode_ != FlightMode::kFlying || sp.vertical_speed_mps == 0.0);
  if (hover_now) {
    if (!hover_engaged_)
      hover_integral_m_.setZero();  // the hold starts where the drone is
    hoverSetpoint(dt_s, &sp);
  }
  hover_engaged_ = hover_now;

  // First-order responses of the attitude and yaw-rate loops to their set-points.
  const double a_att = firstOrderGain(dt_s, p.attitude_time_constant_s);
  const double a_yaw = firstOrderGain(dt_s, p.yaw_rate_time_constant_s);
  roll_state_rad_ += a_att * (sp.roll_rad - roll_state_rad_);
  pitch_state_rad_ += a_att * (sp.pitch_rad - pitch_state_rad_);
  yaw_rate_state_radps_ += a_yaw * (sp.yaw_rate_radps - yaw_rate_state_radps_);
  yaw_target_rad_ = dg::wrapAngle(yaw_target_rad_ + yaw_rate_state_radps_ * dt_s);

  // The attitude loop is stiff: the body turns to the loop's attitude within the step. Driving the
  // body rate (rather than setting the pose) keeps Bullet's contacts consistent.
  dg::EulerAngles target;
  target.roll_rad = roll_state_rad_;
  target.pitch_rad = pitch_state_rad_;
  target.yaw_rad = yaw_target_rad_;
  const Eigen::Matrix3d r_target = bodyToInertial(target);
  const Eigen::Matrix3d r_now = toEigen(drone_body_->getWorldTransform()).linear();
  const Eigen::AngleAxisd turn(r_target * r_now.transpose());
  drone_body_->setAngularVelocity(toBt(turn.axis() * (turn.angle() / dt_s)));

  // Vertical-speed loop: the thrust's vertical part gives the acceleration toward the set-point
  // and cancels gravity and the vertical drag; the thrust then tilts with the body.
  const double g = world_params_.gravity_mps2;
  const Eigen::Vector3d v = toEigen(drone_body_->getLinearVelocity());
  const Eigen::Vector3d v_air = v - wind_mps_;
  const double a_z = std::clamp((sp.vertical_speed_mps - v.z()) / p.vertical_speed_time_constant_s,
                                -p.max_vertical_accel_mps2, p.max_vertical_accel_mps2);
  const Eigen::Vector3d up = -r_target.col(2);  // thrust along -z_B
  const double vertical_force = p.mass_kg * (g + a_z) + p.vertical_drag_n_s_per_m * v_air.z();
  const double thrust = std::clamp(vertical_force / std::max(up.z(), 0.2), 0.0,
                                   p.max_thrust_to_weight * p.mass_kg * g);
  Eigen::Vector3d force = thrust * up;
  force.x() -= p.horizontal_drag_n_s_per_m * v_air.x();
  force.y() -= p.horizontal_drag_n_s_per_m * v_air.y();
  force.z() -= p.vertical_drag_n_s_per_m * v_air.z();
  drone_body_->applyCentralForce(toBt(force));
}

Eigen::Vector2d World::surfaceVelocityBelow() const {
  double distance = 0.0;
  Surface surface = Surface::kNone;
  const Eigen::Vector3d origin = toEigen(drone_body_->getWorldTransform().getOrigin());
  if (rayTest(origin, -Eigen::Vector3d::UnitZ(), 100.0, &distance, &surface) &&
      surface == Surface::kDeck) {
    return deck_->stateAt(time_s_).linear_velocity_mps.head<2>();
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d World::flowVelocityEstimate() const {
  // The flow camera sees the velocity over the surface below, in the level body frame (x along
  // the heading, y to the right): N's east-north components turned by the Eq. 6 yaw.
  const double yaw = yaw_target_rad_;
  const Eigen::Vector2d v_n =
      toEigen(drone_body_->getLinearVelocity()).head<2>() - surfaceVelocityBelow();
  const Eigen::Vector2d north_east(v_n.y(), v_n.x());
  const Eigen::Vector2d v_level(std::cos(yaw) * north_east.x() + std::sin(yaw) * north_east.y(),
                                -std::sin(yaw) * north_east.x() + std::cos(yaw) * north_east.y());
  return v_level + flow_error_mps_;
}

void World::hoverSetpoint(double dt_s, AttitudeSetpoint* sp) {
  const DroneParams& p = drone_params_;
  const Eigen::Vector2d v_est = flowVelocityEstimate();
  // A PI velocity loop: the acceleration that brings the estimate (and its integral) to zero.
  const double g = world_params_.gravity_mps2;
  const double max_accel = g * std::tan(p.max_tilt_rad);
  hover_integral_m_ += v_est * dt_s;
  // Anti-windup: the integral alone never asks more than the tilt limit.
  const double max_integral =
      max_accel * p.hover_velocity_time_constant_s * p.hover_integral_time_s;
  for (int i = 0; i < 2; ++i)
    hover_integral_m_[i] = std::clamp(hover_integral_m_[i], -max_integral, max_integral);
  const Eigen::Vector2d accel =
      -(v_est + hover_integral_m_ / p.hover_integral_time_s) / p.hover_velocity_time_constant_s;
  // Roll right (positive) accelerates toward +y_B, pitch up (positive) toward -x_B.
  sp->roll_rad = std::clamp(std::atan(accel.y() / g), -p.max_tilt_rad, p.max_tilt_rad);
  sp->pitch_rad = std::clamp(-std::atan(accel.x() / g), -p.max_tilt_rad, p.max_tilt_rad);
}

void World::updateContact() {
  contact_ = Surface::kNone;
  const int manifolds = dispatcher_->getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btCollisionObject* other = nullptr;
    if (a == drone_body_.get())
      other = b;
    if (b == drone_body_.get())
      other = a;
    if (!other)
      continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      if (m->getContactPoint(j).getDistance() < kContactDistanceM) {
        // The deck wins over the floor: touching the deck is what matters for landing.
        if (other == deck_body_.get()) {
          contact_ = Surface::kDeck;
        } else if (contact_ == Surface::kNone) {
          contact_ = Surface::kFloor;
        }
        break;
      }
    }
  }
}

void World::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("World::step: dt must be positive");
  applyInnerLoops(dt_s);

  // The deck moves to its pose at the end of the step; Bullet takes the kinematic body's velocity
  // from the two poses, so contacts carry a resting drone along.
  Eigen::Isometry3d deck_box = deck_->poseAt(time_s_ + dt_s);
  deck_box.translate(Eigen::Vector3d(0, 0, -0.5 * world_params_.deck_thickness_m));
  deck_motion_->setWorldTransform(toBt(deck_box));

  last_velocity_mps_ = toEigen(drone_body_->getLinearVelocity());
  dynamics_->stepSimulation(dt_s, 1, dt_s);
  time_s_ += dt_s;
  acceleration_mps2_ = (toEigen(drone_body_->getLinearVelocity()) - last_velocity_mps_) / dt_s;

  updateContact();
  if (mode_ == FlightMode::kLanding && contact_ != Surface::kNone) {
    mode_ = FlightMode::kLanded;  // ardrone's land: the rotors stop on touchdown
  }
  if (!rotorsOn() && contact_ != Surface::kNone)
    holdAtRest();
}

void World::holdAtRest() {
  // Bullet's friction leaves a resting body creeping at about 0.1 mm/s (and sleeping is off, since
  // the deck moves): once the drone rests, it moves exactly with the surface under it.
  btVector3 surface_v(0, 0, 0), surface_w(0, 0, 0);
  if (contact_ == Surface::kDeck) {
    surface_w = deck_body_->getAngularVelocity();
    surface_v = deck_body_->getVelocityInLocalPoint(drone_body_->getWorldTransform().getOrigin() -
                                                    deck_body_->getWorldTransform().getOrigin());
  }
  const btVector3 relative_v = drone_body_->getLinearVelocity() - surface_v;
  const btVector3 relative_w = drone_body_->getAngularVelocity() - surface_w;
  if (relative_v.length() < kRestSpeedMps && relative_w.length() < kRestTurnRadps) {
    drone_body_->setLinearVelocity(surface_v);
    drone_body_->setAngularVelocity(surface_w);
  }
}

DroneState World::droneState() const {
  DroneState s;
  s.pose = toEigen(drone_body_->getWorldTransform());
  s.velocity_mps = toEigen(drone_body_->getLinearVelocity());
  s.acceleration_mps2 = acceleration_mps2_;
  s.angular_velocity_body_radps =
      s.pose.linear().transpose() * toEigen(drone_body_->getAngularVelocity());
  s.attitude = eulerFromBodyToInertial(s.pose.linear());
  return s;
}

bool World::rayTest(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                    double max_range_m, double* distance_m, Surface* surface) const {
  const Eigen::Vector3d to = origin_m + direction.normalized() * max_range_m;
  RayIgnoringBody callback(toBt(origin_m), toBt(to), drone_body_.get());
  dynamics_->rayTest(toBt(origin_m), toBt(to), callback);
  if (!callback.hasHit())
    return false;
  *distance_m = callback.m_closestHitFraction * max_range_m;
  if (surface) {
    *surface = callback.m_collisionObject == deck_body_.get() ? Surface::kDeck : Surface::kFloor;
  }
  return true;
}

}  // namespace deck_sim
