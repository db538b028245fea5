#include "deck_sim/scenario_fields.h"

#include <cmath>
#include <utility>

#include "deck_landing/geometry/frames.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using dp::Bounds;
using dp::FieldList;

namespace {

const Bounds kFinite = Bounds::finite();
const Bounds kPositive = Bounds::positive();
const Bounds kNonNegative = Bounds::nonNegative();

// A choice among the names of an array indexed by the enum's value (kFaultSensorNames, ...).
template <typename Enum, std::size_t N>
std::vector<std::pair<std::string, Enum>> enumChoices(const char* const (&names)[N]) {
  std::vector<std::pair<std::string, Enum>> choices;
  for (std::size_t i = 0; i < N; ++i)
    choices.emplace_back(names[i], static_cast<Enum>(i));
  return choices;
}

ScenarioEntry entry(dp::Field field) {
  ScenarioEntry e;
  e.field = std::move(field);
  return e;
}

void appendFields(ScenarioFields* all, const FieldList& fields) {
  for (const dp::Field& field : fields)
    all->push_back(entry(field));
}

// The list `name` of the items in `items` (a std::vector or std::array), each item's fields from
// `fields(item)`.
template <typename Items, typename Fields>
void appendList(ScenarioFields* all, const std::string& name, Items* items, Fields fields,
                std::vector<std::string> required = {}, std::size_t fixed_size = 0) {
  using Item = typename Items::value_type;
  auto list = std::make_shared<ItemList>();
  list->name = name;
  list->fixed_size = fixed_size;
  list->required = std::move(required);
  list->size = [items] { return items->size(); };
  list->reset = [items](std::size_t count) {
    if constexpr (std::is_same_v<Items, std::vector<Item>>) {
      items->assign(count, Item());
    } else {
      items->fill(Item());  // a fixed-size array: the reader has checked the count
    }
  };
  list->item = [items, fields](std::size_t index) { return fields((*items)[index]); };
  ScenarioEntry e;
  e.list = std::move(list);
  all->push_back(std::move(e));
}

FieldList sinusoidFields(Sinusoid& s, const char* amplitude_key, const char* unit) {
  return fieldList(s, amplitude_key, unit);
}

void appendTop(Scenario& s, ScenarioFields* all) {
  all->push_back(entry(dp::unsignedInteger("seed", s.seed, "seeds every random draw of the run")));
  all->push_back(entry(dp::real("physics_rate_hz", s.physics_rate_hz, "Hz",
                                Bounds::within(200.0, 5000.0), "Bullet steps per second")));
  all->push_back(entry(dp::real("camera_rate_hz", s.camera_rate_hz, "Hz", kPositive,
                                "both cameras, and the lockstep control period")));
  InitialConditions& i = s.initial;
  appendFields(
      all,
      {dp::vector("initial.position_m", i.position_m.data(), 3, "m", kFinite,
                  "B's origin in N; z only when flying"),
       dp::vector("initial.position_spread_m", i.position_spread_m.data(), 3, "m", kNonNegative,
                  "half-widths of the uniform draw around position_m"),
       dp::real("initial.yaw_rad", i.yaw_rad, "rad", Bounds::within(-4.0 * M_PI, 4.0 * M_PI),
                "Eq. 6 heading, clockwise from north"),
       dp::real("initial.yaw_spread_rad", i.yaw_spread_rad, "rad", Bounds::within(0.0, M_PI),
                "half-width of the uniform draw around yaw_rad"),
       dp::boolean("initial.flying", i.flying,
                   "true: hovering at position_m; false: resting below it")});
}

void appendDeck(Scenario& s, ScenarioFields* all) {
  DeckConfig& d = s.deck;
  appendFields(
      all,
      {dp::choice<DeckModelType>("deck.model", d.model,
                                 {{"stationary", DeckModelType::kStationary},
                                  {"emulator", DeckModelType::kEmulator},
                                  {"ship", DeckModelType::kShip}},
                                 "how the deck moves"),
       dp::vector("deck.position_m", d.position_m.data(), 3, "m", kFinite,
                  "H centre at rest (servos at h = 0) in N"),
       dp::real("deck.pad_angle_rad", d.pad_angle_rad, "rad",
                Bounds::within(-2.0 * M_PI, 2.0 * M_PI),
                "delta of Eq. 24: the H's bars from north, clockwise"),
       dp::real("deck.floor_height_m", d.floor_height_m, "m", Bounds::within(-100.0, 0.0),
                "the floor (or the sea) in N")});
  appendFields(all, fieldList(d.emulator, "deck.emulator."));
  appendList(all, "deck.emulator.servos", &d.emulator.servos,
             [](Sinusoid& t) { return sinusoidFields(t, "amplitude_m", "m"); }, {}, 3);
  appendList(all, "deck.ship.heave", &d.ship.heave,
             [](Sinusoid& t) { return sinusoidFields(t, "amplitude_m", "m"); });
  appendList(all, "deck.ship.roll", &d.ship.roll,
             [](Sinusoid& t) { return sinusoidFields(t, "amplitude_rad", "rad"); });
  appendList(all, "deck.ship.pitch", &d.ship.pitch,
             [](Sinusoid& t) { return sinusoidFields(t, "amplitude_rad", "rad"); });
  appendFields(
      all,
      {dp::real("deck.ship.forward_speed_mps", d.ship.forward_speed_mps, "m/s", kFinite,
                "along the pad's +x"),
       dp::real("deck.ship.deck_length_m", d.ship.deck_length_m, "m", kPositive,
                "along the pad's +x"),
       dp::real("deck.ship.deck_width_m", d.ship.deck_width_m, "m", kPositive,
                "along the pad's +y")});
  appendFields(all, fieldList(d.sea, "deck.ship.sea."));
}

void appendCameras(Scenario& s, ScenarioFields* all) {
  using deck_landing::geometry::kMaxFieldOfViewRad;
  using deck_landing::geometry::kMinFieldOfViewRad;
  const Bounds fov = Bounds::within(kMinFieldOfViewRad, kMaxFieldOfViewRad);
  appendFields(all, fieldList(s.front_camera, "cameras.front."));
  appendFields(
      all,
      {dp::real("cameras.front.axis_depression_rad", s.front_camera_model.axis_depression_rad,
                "rad", Bounds::within(0.0, M_PI_2), "the optical axis below x_B"),
       dp::real("cameras.front.fov_u_rad", s.front_camera_model.fov_u_rad, "rad", fov,
                "field of view across the image's width"),
       dp::real("cameras.front.fov_v_rad", s.front_camera_model.fov_v_rad, "rad", fov,
                "field of view across the image's height"),
       dp::vector("cameras.front.lens_in_body_m", s.front_camera_lens_in_body_m.data(), 3, "m",
                  kFinite, "the front lens in B")});
  appendFields(all, cameraErrorFieldList(s.front_camera, "cameras.front."));
  appendFields(all, fieldList(s.bottom_camera, "cameras.bottom."));
  all->push_back(entry(dp::real("cameras.bottom.k_over_f", s.bottom_camera_model.k_over_f, "1/px",
                                kPositive, "pixel size over focal length (Eqs. 7-12)")));
  appendFields(all, cameraErrorFieldList(s.bottom_camera, "cameras.bottom."));
}

void appendWind(Scenario& s, ScenarioFields* all) {
  WindConfig& w = s.wind;
  appendFields(
      all,
      {dp::vector("wind.steady_mps", w.steady_mps.data(), 3, "m/s", kFinite, "in N"),
       dp::choice<TurbulenceModel>("wind.turbulence.model", w.turbulence,
                                   {{"none", TurbulenceModel::kNone},
                                    {"dryden", TurbulenceModel::kDryden}},
                                   "continuous turbulence on top of the steady wind"),
       dp::real("wind.turbulence.wind_speed_20ft_mps", w.turbulence_wind_speed_20ft_mps, "m/s",
                Bounds::within(0.0, 30.0), "W20: sigma_w = 0.1 W20; 0: |steady_mps|")});
}

void appendFaults(Scenario& s, ScenarioFields* all) {
  FaultConfig& f = s.faults;
  const Bounds probability = Bounds::within(0.0, 1.0);
  appendFields(
      all,
      {dp::real("faults.frame_drop_probability", f.frame_drop_probability, "-", probability,
                "each tick's frames lost with this probability"),
       dp::real("faults.latency_s", f.latency_s, "s", Bounds::within(0.0, 2.0),
                "frames delivered this long after capture"),
       dp::real("faults.latency_jitter_s", f.latency_jitter_s, "s", Bounds::within(0.0, 1.0),
                "mean of a further exponential delay per frame"),
       dp::real("faults.frame_time_jitter_s", f.frame_time_jitter_s, "s",
                Bounds::within(0.0, 0.05), "a frame shows the scene this far (std) off its stamp"),
       dp::real("faults.sonar_outlier_probability", s.sonar.outlier_probability, "-", probability,
                "a sonar reading replaced by a uniform draw in range"),
       dp::real("faults.sonar_dropout_probability", s.sonar.dropout_probability, "-", probability,
                "a sonar reading without echo"),
       dp::real("faults.gusts.rate_per_s", s.wind.gust_rate_per_s, "1/s",
                Bounds::within(0.0, 10.0), "mean gusts per second (Poisson)"),
       dp::real("faults.gusts.speed_mps", s.wind.gust_speed_mps, "m/s", Bounds::within(0.0, 20.0),
                "peak horizontal speed of a gust"),
       dp::real("faults.gusts.duration_s", s.wind.gust_duration_s, "s",
                Bounds::aboveUpTo(0.0, 60.0), "a gust rises and falls as sin^2 over this")});
  appendList(all, "faults.distractor_lights", &f.distractor_lights,
             [](RedLight& light) { return fieldList(light); });
  appendList(all, "faults.occlusions", &f.occlusions,
             [](OcclusionWindow& window) { return fieldList(window); }, {"camera"});
  appendList(all, "faults.sensor_faults", &f.sensor_faults,
             [](SensorFault& fault) { return fieldList(fault); }, {"sensor", "mode"});
  appendList(all, "faults.link_cuts", &f.link_cuts, [](LinkCut& cut) { return fieldList(cut); });
  appendList(all, "faults.clock_jumps", &f.clock_jumps,
             [](ClockJump& jump) { return fieldList(jump); });
  appendList(all, "faults.node_restarts", &f.node_restarts,
             [](NodeRestart& restart) { return fieldList(restart); }, {"node"});
}

}  // namespace

ScenarioFields scenarioFields(Scenario& s) {
  ScenarioFields all;
  appendTop(s, &all);
  appendDeck(s, &all);
  appendFields(&all, fieldList(s.pad, "pad."));
  appendFields(&all, fieldList(s.drone, "drone."));
  appendFields(&all, fieldList(s.optical_flow, "drone.optical_flow."));
  appendFields(&all, fieldList(s.command_link, "drone.command_link."));
  appendCameras(s, &all);
  appendFields(&all, fieldList(s.imu, "imu."));
  appendFields(&all, fieldList(s.sonar, "sonar."));
  appendWind(s, &all);
  appendFaults(s, &all);
  appendFields(&all, fieldList(s.render, "render."));
  return all;
}

FieldList fieldList(EmulatorParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "plate_size_m", p.plate_size_m, "m", kPositive, "side of the square plate"),
      dp::real(prefix + "triangle_side_m", p.triangle_side_m, "m", kPositive,
               "side of the servos' equilateral triangle"),
      dp::real(prefix + "arm_length_m", p.arm_length_m, "m", kPositive, "l of Eq. 13"),
      dp::real(prefix + "joint_offset_m", p.joint_offset_m, "m", kNonNegative,
               "d of Eq. 13, below arm_length_m"),
      dp::real(prefix + "mean_height_m", p.mean_height_m, "m", kNonNegative,
               "centre of each servo's height set-point, at most arm_length_m - joint_offset_m"),
  };
}

FieldList fieldList(SeaStateParams& p, const std::string& prefix) {
  return {
      dp::integer(prefix + "sea_state", p.sea_state, "-", Bounds::within(0, 6),
                  "WMO sea state 2-6; 0: no sea"),
      dp::choice<WaveSpectrum>(prefix + "spectrum", p.spectrum,
                               {{"pierson_moskowitz", WaveSpectrum::kPiersonMoskowitz},
                                {"jonswap", WaveSpectrum::kJonswap}},
                               "the waves' spectrum"),
      dp::real(prefix + "jonswap_gamma", p.jonswap_gamma, "-", Bounds::within(1.0, 7.0),
               "JONSWAP's peak enhancement"),
      dp::real(prefix + "wave_heading_rad", p.wave_heading_rad, "rad",
               Bounds::within(-2.0 * M_PI, 2.0 * M_PI),
               "the waves' direction from the bow: 0 head seas"),
      dp::integer(prefix + "components", p.components, "-", Bounds::within(1, 500),
                  "sinusoids the spectrum is split into"),
      dp::real(prefix + "ship_length_m", p.ship_length_m, "m", Bounds::within(2.0, 400.0),
               "sets the heave and pitch transfer functions"),
      dp::real(prefix + "roll_period_s", p.roll_period_s, "s", Bounds::within(1.0, 40.0),
               "natural roll period"),
      dp::real(prefix + "roll_damping", p.roll_damping, "-", Bounds::aboveUpTo(0.0, 1.0),
               "damping ratio of the roll resonance"),
  };
}

FieldList fieldList(deck_landing::pad::LandingPad& p, const std::string& prefix) {
  return {
      dp::real(prefix + "plate_size_m", p.plate_size_m, "m", kPositive, "side of the pad"),
      dp::real(prefix + "h_length_m", p.h_length_m, "m", kPositive, "the H along its bars"),
      dp::real(prefix + "h_width_m", p.h_width_m, "m", kPositive, "the H across its bars"),
      dp::real(prefix + "h_bar_width_m", p.h_bar_width_m, "m", kPositive,
               "width of a bar, less than half of h_width_m"),
      dp::real(prefix + "h_crossbar_height_m", p.h_crossbar_height_m, "m", kPositive,
               "the crossbar along the bars, less than h_length_m"),
      dp::real(prefix + "led_offset_m", p.led_offset_m, "m", kNonNegative,
               "each LED this far outside the H's corner in x and y"),
      dp::real(prefix + "led_radius_m", p.led_radius_m, "m", kPositive, "radius of an LED"),
  };
}

FieldList fieldList(DroneParams& p, const std::string& prefix) {
  const auto tc = [&](const char* key, double& value, const char* doc) {
    return dp::real(prefix + key, value, "s", kPositive, doc);
  };
  return {
      dp::real(prefix + "mass_kg", p.mass_kg, "kg", kPositive, "the drone's mass"),
      dp::vector(prefix + "body_size_m", p.body_size_m.data(), 3, "m", kPositive,
                 "collision box along x_B, y_B, z_B"),
      dp::real(prefix + "lens_above_bottom_m", p.lens_above_bottom_m, "m", kNonNegative,
               "bottom lens above the box's bottom face, below body_size_m[2]"),
      tc("attitude_time_constant_s", p.attitude_time_constant_s, "first-order roll/pitch response"),
      tc("yaw_rate_time_constant_s", p.yaw_rate_time_constant_s, "first-order yaw-rate response"),
      tc("vertical_speed_time_constant_s", p.vertical_speed_time_constant_s,
         "first-order vertical-speed response"),
      dp::real(prefix + "max_tilt_rad", p.max_tilt_rad, "rad", Bounds::aboveUpTo(0.0, 0.6),
               "saturation of u1, u2"),
      dp::real(prefix + "max_yaw_rate_radps", p.max_yaw_rate_radps, "rad/s", kPositive,
               "saturation of u3"),
      dp::real(prefix + "max_vertical_speed_mps", p.max_vertical_speed_mps, "m/s", kPositive,
               "saturation of u4"),
      dp::real(prefix + "max_vertical_accel_mps2", p.max_vertical_accel_mps2, "m/s^2", kPositive,
               "vertical acceleration limit"),
      dp::real(prefix + "max_thrust_to_weight", p.max_thrust_to_weight, "-",
               Bounds{1.0, INFINITY, true}, "thrust limit over weight, above 1"),
      dp::real(prefix + "horizontal_drag_n_s_per_m", p.horizontal_drag_n_s_per_m, "N s/m",
               kNonNegative, "linear drag on the air-relative velocity"),
      dp::real(prefix + "vertical_drag_n_s_per_m", p.vertical_drag_n_s_per_m, "N s/m",
               kNonNegative, "linear vertical drag"),
      dp::real(prefix + "takeoff_height_m", p.takeoff_height_m, "m", kPositive,
               "takeoff climbs to this height above the surface"),
      dp::real(prefix + "takeoff_speed_mps", p.takeoff_speed_mps, "m/s", kPositive,
               "climb speed of the takeoff"),
      dp::real(prefix + "land_speed_mps", p.land_speed_mps, "m/s", kPositive,
               "descent speed of the landing"),
      tc("command_timeout_s", p.command_timeout_s, "no command for this long: hover"),
      dp::real(prefix + "friction", p.friction, "-", kNonNegative, "contact friction"),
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

FieldList fieldList(OpticalFlowParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", Bounds::aboveUpTo(0.0, 1000.0),
               "velocity estimates per second"),
      dp::real(prefix + "noise_std_mps", p.noise_std_mps, "m/s", Bounds::within(0.0, 5.0),
               "white noise of each estimate"),
      dp::real(prefix + "bias_walk_mps_per_sqrt_s", p.bias_walk_mps_per_sqrt_s, "m/s/sqrt(s)",
               Bounds::within(0.0, 1.0), "random walk of the estimate's bias"),
  };
}

FieldList fieldList(CommandLinkConfig& p, const std::string& prefix) {
  return {
      dp::real(prefix + "latency_s", p.latency_s, "s", Bounds::within(0.0, 2.0),
               "mean delay of a command"),
      dp::real(prefix + "latency_jitter_s", p.latency_jitter_s, "s", Bounds::within(0.0, 1.0),
               "std of the delay (normal, cut at 0, order kept)"),
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", kNonNegative,
               "the firmware takes the newest command this often; 0: at once"),
      dp::real(prefix + "loss_hover_s", p.loss_hover_s, "s", Bounds::within(0.0, 60.0),
               "the firmware's watchdog: no command for this long, hover; 0: none"),
  };
}

FieldList fieldList(ImuParams& p, const std::string& prefix) {
  const auto noise = [&](const char* key, double& value, const char* unit, const char* doc) {
    return dp::real(prefix + key, value, unit, kNonNegative, doc);
  };
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", kPositive, "readings per second"),
      noise("roll_pitch_noise_std_rad", p.roll_pitch_noise_std_rad, "rad", "attitude noise"),
      noise("yaw_noise_std_rad", p.yaw_noise_std_rad, "rad", "heading noise"),
      noise("yaw_drift_flying_radps", p.yaw_drift_flying_radps, "rad/s", "heading drift, flying"),
      noise("yaw_drift_ground_radps", p.yaw_drift_ground_radps, "rad/s", "heading drift, landed"),
      noise("gyro_noise_std_radps", p.gyro_noise_std_radps, "rad/s", "rate noise"),
      noise("accel_noise_std_mps2", p.accel_noise_std_mps2, "m/s^2", "specific-force noise"),
      dp::real(prefix + "gyro_bias_std_radps", p.gyro_bias_std_radps, "rad/s",
               Bounds::within(0.0, 1.0), "turn-on gyro bias, drawn per axis"),
      dp::real(prefix + "gyro_bias_walk_radps_per_sqrt_s", p.gyro_bias_walk_radps_per_sqrt_s,
               "rad/s/sqrt(s)", Bounds::within(0.0, 0.1), "random walk of the gyro bias"),
      dp::real(prefix + "accel_bias_std_mps2", p.accel_bias_std_mps2, "m/s^2",
               Bounds::within(0.0, 2.0), "turn-on accelerometer bias, drawn per axis"),
      dp::real(prefix + "accel_bias_walk_mps2_per_sqrt_s", p.accel_bias_walk_mps2_per_sqrt_s,
               "m/s^2/sqrt(s)", Bounds::within(0.0, 0.5), "random walk of the accelerometer bias"),
      dp::real(prefix + "misalignment_std_rad", p.misalignment_std_rad, "rad",
               Bounds::within(0.0, 0.2), "the IMU frame turned from B, each axis drawn once"),
  };
}

FieldList fieldList(SonarParams& p, const std::string& prefix) {
  return {
      dp::real(prefix + "rate_hz", p.rate_hz, "Hz", kPositive, "readings per second"),
      dp::real(prefix + "noise_std_m", p.noise_std_m, "m", kNonNegative, "range noise"),
      dp::real(prefix + "min_range_m", p.min_range_m, "m", kNonNegative,
               "shorter readings are -inf (REP 117)"),
      dp::real(prefix + "max_range_m", p.max_range_m, "m", kFinite,
               "no echo beyond: +inf; above min_range_m"),
      dp::real(prefix + "field_of_view_rad", p.field_of_view_rad, "rad",
               Bounds::between(0.0, M_PI), "the beam's full opening"),
      dp::boolean(prefix + "beam_cone", p.beam_cone,
                  "true: the nearest surface in the beam; false: straight along z_B"),
  };
}

FieldList fieldList(ImageEffects& p, const std::string& prefix) {
  return {
      dp::real(prefix + "noise_std", p.noise_std, "grey levels", Bounds::within(0.0, 60.0),
               "additive Gaussian noise"),
      dp::real(prefix + "blur_sigma_px", p.blur_sigma_px, "px", Bounds::within(0.0, 10.0),
               "Gaussian blur; 0 for none"),
      dp::real(prefix + "exposure_gain", p.exposure_gain, "-", Bounds::aboveUpTo(0.0, 4.0),
               "multiplies every channel"),
  };
}

FieldList cameraErrorFieldList(ImageEffects& p, const std::string& prefix) {
  return {
      dp::real(prefix + "focal_error", p.focal_error, "-", Bounds::within(-0.2, 0.2),
               "the true focal length is the model's x (1 + this)"),
      dp::vector(prefix + "principal_point_offset_px", p.principal_point_offset_px.data(), 2,
                 "px", Bounds::within(-50.0, 50.0), "the true principal point minus the model's"),
      dp::real(prefix + "distortion_k1", p.distortion_k1, "-", Bounds::within(-1.0, 1.0),
               "radial distortion of the true lens, r^2 term"),
      dp::real(prefix + "distortion_k2", p.distortion_k2, "-", Bounds::within(-1.0, 1.0),
               "radial distortion of the true lens, r^4 term"),
      dp::vector(prefix + "misalignment_rad", p.misalignment_rad.data(), 3, "rad",
                 Bounds::within(-0.2, 0.2), "the true optical frame turned about its x, y, z"),
      dp::real(prefix + "exposure_s", p.exposure_s, "s", Bounds::within(0.0, 0.05),
               "motion blur over this exposure"),
      dp::real(prefix + "sensor_scale", p.sensor_scale, "-", Bounds::within(0.1, 1.0),
               "the sensor's resolution over the frame's"),
      dp::integer(prefix + "jpeg_quality", p.jpeg_quality, "-", Bounds::within(0, 100),
                  "JPEG at this quality (1-100); 0: none"),
  };
}

FieldList fieldList(SceneParams& p, const std::string& prefix) {
  return {
      dp::choice<Background>(prefix + "background", p.background,
                             {{"floor", Background::kFloor}, {"sea", Background::kSea}},
                             "what lies around the deck"),
      dp::real(prefix + "pad_texture_pixels_per_m", p.pad_texture_pixels_per_m, "px/m",
               Bounds::aboveUpTo(0.0, 5000.0), "resolution of the pad texture"),
      dp::real(prefix + "floor_texture_pixels_per_m", p.floor_texture_pixels_per_m, "px/m",
               Bounds::aboveUpTo(0.0, 1000.0), "resolution of the floor texture"),
      dp::real(prefix + "floor_extent_m", p.floor_extent_m, "m", kPositive,
               "textured floor square around N's origin, at most 8000 texture pixels"),
      dp::real(prefix + "led_core_min_radius_px", p.led_core_min_radius_px, "px", kPositive,
               "an LED's saturated core is never smaller"),
      dp::real(prefix + "led_glow_sigma_px", p.led_glow_sigma_px, "px", kPositive,
               "minimum spread of the glow around the core"),
      dp::real(prefix + "led_glow_strength", p.led_glow_strength, "-", Bounds::within(0.0, 1.0),
               "peak opacity of the glow"),
      dp::unsignedInteger(prefix + "texture_seed", p.texture_seed,
                          "seeds the floor's and plate's grain"),
  };
}

FieldList fieldList(Sinusoid& p, const char* amplitude_key, const char* amplitude_unit) {
  return {
      dp::real(amplitude_key, p.amplitude, amplitude_unit, kFinite, "amplitude"),
      dp::real("period_s", p.period_s, "s", kPositive, "period"),
      dp::real("phase_rad", p.phase_rad, "rad", kFinite, "phase at t = 0"),
  };
}

FieldList fieldList(RedLight& p) {
  return {
      dp::vector("position_m", p.position_m.data(), 3, "m", kFinite, "the light's centre in N"),
      dp::real("radius_m", p.radius_m, "m", Bounds::aboveUpTo(0.0, 1.0), "of the lit disc"),
  };
}

FieldList fieldList(OcclusionWindow& p) {
  return {
      dp::choice<Camera>("camera", p.camera, {{"front", Camera::kFront}, {"bottom", Camera::kBottom}},
                         "the camera that sees no pad"),
      dp::real("start_s", p.start_s, "s", kNonNegative, "simulated time the occlusion begins"),
      dp::real("duration_s", p.duration_s, "s", kPositive, "how long it lasts"),
  };
}

FieldList fieldList(SensorFault& p) {
  return {
      dp::choice<FaultSensor>("sensor", p.sensor, enumChoices<FaultSensor>(kFaultSensorNames),
                              "the sensor that fails"),
      dp::choice<FaultMode>("mode", p.mode, enumChoices<FaultMode>(kFaultModeNames),
                            "how it fails"),
      dp::real("start_s", p.start_s, "s", kNonNegative, "simulated time the fault begins"),
      dp::real("duration_s", p.duration_s, "s", kPositive, "how long it lasts"),
      dp::real("delay_s", p.delay_s, "s", Bounds::aboveUpTo(0.0, 10.0),
               "delayed: how late each reading arrives"),
      dp::real("period_s", p.period_s, "s", kPositive, "intermittent: one on-off cycle"),
      dp::real("on_fraction", p.on_fraction, "-", Bounds::fromBelow(0.0, 1.0),
               "intermittent: the part of each cycle the sensor delivers"),
  };
}

FieldList fieldList(LinkCut& p) {
  return {
      dp::real("start_s", p.start_s, "s", kNonNegative, "simulated time the link goes down"),
      dp::real("duration_s", p.duration_s, "s", kPositive, "how long it stays down"),
  };
}

FieldList fieldList(ClockJump& p) {
  return {
      dp::real("at_s", p.at_s, "s", kNonNegative, "simulated time of the step"),
      dp::real("jump_s", p.jump_s, "s", Bounds::within(-3600.0, 3600.0),
               "the step, either sign, non-zero"),
  };
}

FieldList fieldList(NodeRestart& p) {
  std::vector<std::pair<std::string, std::string>> nodes;
  for (const char* node : kRestartableNodes)
    nodes.emplace_back(node, node);
  return {
      dp::choice<std::string>("node", p.node, nodes, "the ground nodelet killed"),
      dp::real("at_s", p.at_s, "s", kNonNegative, "simulated time it is unloaded"),
      dp::real("down_s", p.down_s, "s", Bounds::aboveUpTo(0.0, 600.0),
               "it is loaded again this long after"),
  };
}

}  // namespace deck_sim
