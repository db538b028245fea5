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
  appendFields(all, fieldList(d.ship, "deck.ship."));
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
