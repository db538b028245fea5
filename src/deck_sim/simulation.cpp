#include "deck_sim/simulation.h"

#include <algorithm>
#include <cmath>

namespace deck_sim {

namespace {

// One generator per subsystem, all from the scenario's seed.
std::mt19937_64 stream(std::uint64_t seed, std::uint32_t id) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), id};
  return std::mt19937_64(seq);
}

// Stream ids 0-2, 5-10 and 13 are the subsystems'; a camera frame's generator is keyed by its camera and
// sequence number, so that it does not depend on which frames were rendered before.
std::mt19937_64 frameStream(std::uint64_t seed, Camera camera, std::uint64_t sequence) {
  const std::uint32_t id = camera == Camera::kFront ? 3 : 4;
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), id,
                    static_cast<std::uint32_t>(sequence),
                    static_cast<std::uint32_t>(sequence >> 32)};
  return std::mt19937_64(seq);
}

// A frame's timing draws (its capture jitter and its extra delay), keyed like frameStream.
std::mt19937_64 timingStream(std::uint64_t seed, Camera camera, std::uint64_t sequence) {
  const std::uint32_t id = camera == Camera::kFront ? 11 : 12;
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), id,
                    static_cast<std::uint32_t>(sequence),
                    static_cast<std::uint32_t>(sequence >> 32)};
  return std::mt19937_64(seq);
}

// The drone's pose `dt_s` from `truth`'s moment, at its current velocity and body rates.
Eigen::Isometry3d extrapolate(const DroneState& truth, double dt_s) {
  Eigen::Isometry3d pose = truth.pose;
  pose.translation() += truth.velocity_mps * dt_s;
  const Eigen::Vector3d turn = truth.angular_velocity_body_radps * dt_s;
  if (turn.norm() > 0.0)
    pose.linear() = pose.linear() * Eigen::AngleAxisd(turn.norm(), turn.normalized()).matrix();
  return pose;
}

int divider(double physics_hz, double rate_hz) {
  return static_cast<int>(std::lround(physics_hz / rate_hz));
}

double uniform(std::mt19937_64* rng, double half_width) {
  if (half_width <= 0.0)
    return 0.0;
  return std::uniform_real_distribution<double>(-half_width, half_width)(*rng);
}

}  // namespace

void SensorOutputs::clear() {
  imu.clear();
  sonar.clear();
  flow.clear();
  frames.clear();
  idle_frames.clear();
  truth.clear();
}

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      rng_initial_(stream(scenario.seed, 0)),
      rng_imu_(stream(scenario.seed, 1)),
      rng_sonar_(stream(scenario.seed, 2)),
      rng_faults_(stream(scenario.seed, 5)),
      rng_wind_(stream(scenario.seed, 6)),
      rng_link_(stream(scenario.seed, 7)),
      rng_flow_(stream(scenario.seed, 8)),
      rng_turbulence_(stream(scenario.seed, 9)),
      rng_imu_bias_(stream(scenario.seed, 10)),
      fault_injector_(scenario.faults.sensor_faults, scenario.faults.link_cuts, scenario.seed) {
  scenario_.validate();
  physics_step_s_ = 1.0 / scenario_.physics_rate_hz;
  camera_divider_ = divider(scenario_.physics_rate_hz, scenario_.camera_rate_hz);
  imu_divider_ = divider(scenario_.physics_rate_hz, scenario_.imu.rate_hz);
  sonar_divider_ = divider(scenario_.physics_rate_hz, scenario_.sonar.rate_hz);
  latency_steps_ = std::llround(scenario_.faults.latency_s * scenario_.physics_rate_hz);

  const InitialConditions& init = scenario_.initial;
  start_.position_m = init.position_m;
  for (int i = 0; i < 3; ++i)
    start_.position_m[i] += uniform(&rng_initial_, init.position_spread_m[i]);
  start_.yaw_rad =
      deck_landing::geometry::wrapAngle(init.yaw_rad + uniform(&rng_initial_, init.yaw_spread_rad));
  start_.flying = init.flying;

  const DeckConfig& d = scenario_.deck;
  switch (d.model) {
    case DeckModelType::kStationary:
      deck_ = std::make_shared<StationaryDeck>(d.position_m, d.pad_angle_rad);
      break;
    case DeckModelType::kEmulator:
      deck_ = std::make_shared<EmulatorDeck>(d.emulator, d.position_m, d.pad_angle_rad);
      break;
    case DeckModelType::kShip: {
      ShipParams ship = d.ship;
      std::mt19937_64 sea_rng = stream(scenario_.seed, 13);
      addSeaStateMotion(d.sea, ship.forward_speed_mps, &sea_rng, &ship);
      deck_ = std::make_shared<ShipDeck>(ship, d.position_m, d.pad_angle_rad);
      break;
    }
  }
  WorldParams world;
  world.floor_height_m = d.floor_height_m;
  world.deck_size_m = d.model == DeckModelType::kShip
                          ? Eigen::Vector2d(d.ship.deck_length_m, d.ship.deck_width_m)
                          : Eigen::Vector2d(scenario_.pad.plate_size_m, scenario_.pad.plate_size_m);
  world_ = std::make_unique<World>(world, scenario_.drone, deck_, start_);
  imu_ = std::make_unique<ImuModel>(scenario_.imu, world.gravity_mps2, &rng_imu_, &rng_imu_bias_);
  sonar_ = std::make_unique<SonarModel>(scenario_.sonar, &rng_sonar_);
  flow_ = std::make_unique<OpticalFlowErrorModel>(scenario_.optical_flow, &rng_flow_);
  if (scenario_.wind.turbulence == TurbulenceModel::kDryden) {
    turbulence_ = std::make_unique<DrydenTurbulence>(scenario_.wind.turbulenceW20(),
                                                     scenario_.wind.steady_mps, &rng_turbulence_);
  }
  const CommandLinkConfig& link = scenario_.command_link;
  immediate_commands_ =
      link.latency_s == 0.0 && link.latency_jitter_s == 0.0 && link.rate_hz == 0.0;
  textures_ = std::make_shared<SceneTextures>(scenario_.sceneParams());
  front_renderer_ = std::make_unique<CameraRenderer>(
      textures_, scenario_.front_camera_model.width_px, scenario_.front_camera_model.height_px,
      scenario_.seed * 2 + 1);
  bottom_renderer_ = std::make_unique<CameraRenderer>(
      textures_, scenario_.bottom_camera_model.width_px, scenario_.bottom_camera_model.height_px,
      scenario_.seed * 2 + 2);
  if (latency_steps_ >= camera_divider_) {
    // Room for every frame of both cameras inside the latency, and the one being captured.
    const int in_flight = 2 * static_cast<int>(latency_steps_ / camera_divider_ + 1);
    render_queue_ = std::make_unique<RenderQueue>(in_flight);
  }
  for (int i = 0; i < kPoolSize; ++i) {
    front_pool_.emplace_back(scenario_.front_camera_model.height_px,
                             scenario_.front_camera_model.width_px, CV_8UC3);
    bottom_pool_.emplace_back(scenario_.bottom_camera_model.height_px,
                              scenario_.bottom_camera_model.width_px, CV_8UC3);
  }
}

bool Simulation::commandLost() {
  if (!linkCutAt(scenario_.faults.link_cuts, timeS()))
    return false;
  ++counters_.commands_lost;
  return true;
}

CommandResult Simulation::command(const AttitudeSetpoint& setpoint) {
  if (commandLost())
    return CommandResult::kLost;
  CommandResult result;
  if (immediate_commands_) {
    result = setDroneCommand(setpoint);
  } else {
    result = world_->checkCommand(setpoint);
    const CommandLinkConfig& link = scenario_.command_link;
    double delay_s = link.latency_s;
    if (link.latency_jitter_s > 0.0)
      delay_s = std::max(0.0, delay_s + std::normal_distribution<double>(
                                            0.0, link.latency_jitter_s)(rng_link_));
    // One link, in order: a command never overtakes the one sent before it.
    const std::int64_t arrival =
        std::max<std::int64_t>(last_arrival_step_,
                                    step_ + std::llround(delay_s * scenario_.physics_rate_hz));
    last_arrival_step_ = arrival;
    commands_in_flight_.push_back({arrival, setpoint});
  }
  if (result == CommandResult::kRejected)
    ++counters_.commands_rejected;
  if (result == CommandResult::kClamped)
    ++counters_.commands_clamped;
  return result;
}

void Simulation::setCameraEnabled(Camera camera, bool enabled) {
  (camera == Camera::kFront ? front_enabled_ : bottom_enabled_) = enabled;
}

CameraView Simulation::frontView() const {
  return frontCameraView(scenario_.front_camera_model, world_->droneState().pose,
                         scenario_.front_camera_lens_in_body_m);
}

CameraView Simulation::bottomView() const {
  return bottomCameraView(scenario_.bottom_camera_model, world_->droneState().pose);
}

void Simulation::deliverCommands() {
  while (!commands_in_flight_.empty() && commands_in_flight_.front().arrival_step <= step_) {
    arrived_command_ = commands_in_flight_.front().setpoint;
    command_arrived_ = true;
    commands_in_flight_.pop_front();
  }
  if (!command_arrived_)
    return;
  const double rate_hz = scenario_.command_link.rate_hz;
  if (rate_hz > 0.0) {
    // The firmware's command tick: only the newest command at each tick counts.
    const auto tick = static_cast<std::int64_t>(std::floor(timeS() * rate_hz + 1e-9));
    if (tick == last_command_tick_)
      return;
    last_command_tick_ = tick;
  }
  setDroneCommand(arrived_command_);
  command_arrived_ = false;
}

CommandResult Simulation::setDroneCommand(const AttitudeSetpoint& setpoint) {
  last_command_reached_step_ = step_;
  link_loss_hovering_ = false;
  return world_->setCommand(setpoint);
}

void Simulation::watchCommandLink() {
  const double timeout_s = scenario_.command_link.loss_hover_s;
  if (timeout_s <= 0.0 || link_loss_hovering_ ||
      static_cast<double>(step_ - last_command_reached_step_) * physics_step_s_ < timeout_s)
    return;
  world_->setCommand(AttitudeSetpoint());  // all zero: the firmware's hover
  link_loss_hovering_ = true;
  ++counters_.link_loss_hovers;
}

void Simulation::updateWind() {
  const WindConfig& w = scenario_.wind;
  const double t = timeS();
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
  if (w.gust_rate_per_s > 0.0) {
    if (gust_start_s_ >= 0.0 && t - gust_start_s_ >= w.gust_duration_s)
      gust_start_s_ = -1.0;
    if (gust_start_s_ < 0.0 && std::bernoulli_distribution(
                                   std::min(1.0, w.gust_rate_per_s * physics_step_s_))(rng_wind_)) {
      gust_start_s_ = t;
      const double heading = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_wind_);
      gust_direction_ = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
      ++counters_.gusts;
    }
    if (gust_start_s_ >= 0.0) {
      const double s = std::sin(M_PI * (t - gust_start_s_) / w.gust_duration_s);
      gust = gust_direction_ * (w.gust_speed_mps * s * s);
    }
  }
  wind_mps_ = w.steady_mps + gust;
  if (turbulence_) {
    const double height_m =
        world_->droneState().pose.translation().z() - scenario_.deck.floor_height_m;
    wind_mps_ += turbulence_->step(physics_step_s_, height_m);
  }
  world_->setWind(wind_mps_);
}

void Simulation::captureFrame(Camera camera, bool dropped, SensorOutputs* out) {
  const bool front = camera == Camera::kFront;
  std::uint64_t& sequence = front ? front_sequence_ : bottom_sequence_;
  ++sequence;
  if (dropped) {
    ++counters_.frames_dropped;
    return;
  }
  CameraFrame frame;
  frame.camera = camera;
  frame.stamp_s = timeS();
  frame.sequence = sequence;
  std::uint64_t render_ticket = 0;
  if (front ? front_enabled_ : bottom_enabled_) {
    std::vector<cv::Mat>& pool = front ? front_pool_ : bottom_pool_;
    int& slot = front ? front_slot_ : bottom_slot_;
    cv::Mat& buffer = pool[slot];
    slot = (slot + 1) % kPoolSize;
    // A buffer still held by a consumer (or a delayed frame) is left to it; render into a new one.
    if (buffer.u && buffer.u->refcount > 1)
      buffer = cv::Mat();
    CameraRenderer& renderer = front ? *front_renderer_ : *bottom_renderer_;
    const double t = frame.stamp_s;
    const bool occluded =
        std::any_of(scenario_.faults.occlusions.begin(), scenario_.faults.occlusions.end(),
                    [&](const OcclusionWindow& w) { return w.covers(camera, t); });
    const ImageEffects& effects = front ? scenario_.front_camera : scenario_.bottom_camera;
    CameraView view;
    Eigen::Isometry3d deck_pose;
    trueView(camera, effects, &view, &deck_pose);
    const int rows =
        front ? scenario_.front_camera_model.height_px : scenario_.bottom_camera_model.height_px;
    const int cols =
        front ? scenario_.front_camera_model.width_px : scenario_.bottom_camera_model.width_px;
    buffer.create(rows, cols, CV_8UC3);  // before the job: the frame and the job share the pixels
    if (render_queue_ && render_ahead_) {
      RenderJob job;
      job.renderer = &renderer;
      job.view = view;
      job.deck_pose = deck_pose;
      job.distractors = &scenario_.faults.distractor_lights;
      job.effects = &effects;
      job.rng = frameStream(scenario_.seed, camera, sequence);
      job.target = buffer;
      job.pad_visible = !occluded;
      render_ticket = render_queue_->submit(std::move(job));
    } else {
      if (render_queue_)
        render_queue_->wait(last_render_ticket_);  // the renderer's scratch: one job at a time
      std::mt19937_64 rng = frameStream(scenario_.seed, camera, sequence);
      renderer.render(view, deck_pose, scenario_.faults.distractor_lights, effects, &rng, &buffer,
                      !occluded);
    }
    ++counters_.frames_rendered;
    if (occluded)
      ++counters_.frames_occluded;
    frame.image = buffer;
  } else {
    ++counters_.frames_idle;
  }
  if (render_ticket != 0)
    last_render_ticket_ = render_ticket;
  const double jitter_s = scenario_.faults.latency_jitter_s;
  if (latency_steps_ == 0 && jitter_s == 0.0) {
    emit(std::move(frame), out);
  } else {
    std::int64_t release = step_ + latency_steps_;
    if (jitter_s > 0.0) {
      std::mt19937_64 rng = timingStream(scenario_.seed, camera, sequence);
      rng.discard(1);  // the first draw is the capture jitter's
      release += std::llround(std::exponential_distribution<double>(1.0 / jitter_s)(rng) *
                              scenario_.physics_rate_hz);
      release = std::max(release, last_release_step_);  // one video link: frames keep their order
      last_release_step_ = release;
    }
    pending_.push_back({release, std::move(frame), render_ticket});
  }
}

void Simulation::trueView(Camera camera, const ImageEffects& effects, CameraView* view,
                          Eigen::Isometry3d* deck_pose) const {
  const bool front = camera == Camera::kFront;
  auto modelView = [&](const Eigen::Isometry3d& body) {
    return front ? frontCameraView(scenario_.front_camera_model, body,
                                   scenario_.front_camera_lens_in_body_m)
                 : bottomCameraView(scenario_.bottom_camera_model, body);
  };
  const FaultConfig& faults = scenario_.faults;
  if (faults.frame_time_jitter_s == 0.0 && effects.exposure_s == 0.0) {
    *view = trueCameraView(modelView(world_->droneState().pose), effects);
    *deck_pose = world_->deckState().pose;
    return;
  }
  // The scene at the moment the frame really shows (its stamp plus the clock's jitter), the drone
  // carried there at its velocity and rates.
  const DroneState truth = world_->droneState();
  double shown_offset_s = 0.0;
  if (faults.frame_time_jitter_s > 0.0) {
    std::mt19937_64 rng = timingStream(scenario_.seed, camera, camera == Camera::kFront
                                                                   ? front_sequence_
                                                                   : bottom_sequence_);
    shown_offset_s = std::normal_distribution<double>(0.0, faults.frame_time_jitter_s)(rng);
  }
  const double t = timeS();
  *view = trueCameraView(modelView(extrapolate(truth, shown_offset_s)), effects);
  *deck_pose = shown_offset_s == 0.0 ? world_->deckState().pose : deck_->poseAt(t + shown_offset_s);
  if (effects.exposure_s > 0.0) {
    // Motion blur: how far the scene point on the optical axis moved in the image during the
    // exposure (a point of the deck moves with the deck; of the floor, not at all).
    const double start_s = shown_offset_s - effects.exposure_s;
    const CameraView start = trueCameraView(modelView(extrapolate(truth, start_s)), effects);
    const Eigen::Isometry3d deck_start = deck_->poseAt(t + start_s);
    const Eigen::Vector3d c = view->optical_in_n.translation();
    const Eigen::Vector3d axis = view->optical_in_n.linear().col(2);
    const Eigen::Vector3d n = deck_pose->linear().col(2);
    const double along = n.dot(axis);
    double reach = along != 0.0 ? n.dot(deck_pose->translation() - c) / along : -1.0;
    Eigen::Vector3d point_start;
    if (reach > 0.0 && (deck_pose->inverse() * (c + reach * axis)).head<2>().cwiseAbs().maxCoeff() <
                           0.5 * std::max(world_->worldParams().deck_size_m.maxCoeff(), 0.0)) {
      point_start = deck_start * (deck_pose->inverse() * (c + reach * axis));
    } else if (axis.z() < 0.0) {
      reach = (scenario_.deck.floor_height_m - c.z()) / axis.z();
      point_start = c + reach * axis;
    } else {
      return;  // looking at the sky: nothing to smear
    }
    Eigen::Vector2d uv_end, uv_start;
    if (CameraRenderer::project(*view, c + reach * axis, &uv_end) &&
        CameraRenderer::project(start, point_start, &uv_start))
      view->motion_blur_px = uv_end - uv_start;
  }
}

void Simulation::emit(CameraFrame frame, SensorOutputs* out) {
  (frame.image.empty() ? out->idle_frames : out->frames).push_back(std::move(frame));
}

void Simulation::advanceSteps(std::int64_t steps, SensorOutputs* out) {
  if (!fault_injector_.active()) {
    stepInto(steps, out);
    return;
  }
  stepInto(steps, &unfaulted_);
  fault_injector_.apply(timeS(), &unfaulted_, out);
}

void Simulation::stepInto(std::int64_t steps, SensorOutputs* out) {
  for (std::int64_t i = 0; i < steps; ++i) {
    updateWind();
    if (!immediate_commands_)
      deliverCommands();
    watchCommandLink();
    world_->setFlowVelocityError(flow_->errorAt(timeS()));
    world_->step(physics_step_s_);
    ++step_;
    ++counters_.physics_steps;
    const double t = timeS();
    if (step_ % imu_divider_ == 0) {
      const DroneState truth = world_->droneState();
      out->imu.push_back(imu_->sample(truth, world_->rotorsOn(), t));
      TruthSample sample;
      sample.stamp_s = t;
      sample.drone = truth;
      sample.deck = world_->deckState();
      sample.mode = world_->mode();
      sample.contact = world_->contact();
      out->truth.push_back(sample);
    }
    if (step_ % sonar_divider_ == 0) {
      out->sonar.push_back(sonar_->sample(*world_, t));
      if (world_->rotorsOn())
        out->flow.push_back(FlowSample{t, world_->flowVelocityEstimate()});
    }
    if (step_ % camera_divider_ == 0) {
      // One drop decision for both cameras: the drone's video link loses a tick, so that a
      // controller answering either camera in lockstep is never left waiting for a lost frame.
      const bool dropped =
          scenario_.faults.frame_drop_probability > 0.0 &&
          std::bernoulli_distribution(scenario_.faults.frame_drop_probability)(rng_faults_);
      captureFrame(Camera::kFront, dropped, out);
      captureFrame(Camera::kBottom, dropped, out);
    }
    while (!pending_.empty() && pending_.front().release_step <= step_) {
      if (pending_.front().render_ticket != 0)
        render_queue_->wait(pending_.front().render_ticket);
      emit(std::move(pending_.front().frame), out);
      pending_.pop_front();
    }
  }
}

void Simulation::advance(double duration_s, SensorOutputs* out) {
  advanceSteps(std::llround(duration_s / physics_step_s_), out);
}

}  // namespace deck_sim
