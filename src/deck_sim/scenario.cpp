#include "deck_sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace deck_sim {

namespace {

// Reads one YAML map strictly: every key must be read by the caller (finish() rejects the rest),
// and a value of the wrong type throws with the key's full path.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (!node_.IsMap())
      throw ScenarioError(where() + "must be a map");
    for (const auto& entry : node_)
      keys_.insert(entry.first.as<std::string>());
  }

  std::string key(const std::string& name) const {
    return path_.empty() ? name : path_ + "." + name;
  }
  bool has(const std::string& name) const { return keys_.count(name) > 0; }

  YAML::Node take(const std::string& name) {
    read_.insert(name);
    return node_[name];
  }

  void number(const std::string& name, double* value) {
    if (has(name))
      *value = scalarNumber(take(name), key(name));
  }

  void integer(const std::string& name, std::uint64_t* value) {
    // yaml-cpp would wrap "-1" around to a huge unsigned number: the text must not be negative.
    if (has(name)) {
      *value = scalar<std::uint64_t>(
          take(name), key(name), "a non-negative integer",
          [](const std::string& text, std::uint64_t) { return !text.empty() && text[0] != '-'; });
    }
  }

  void boolean(const std::string& name, bool* value) {
    if (has(name))
      *value = scalar<bool>(take(name), key(name), "true or false");
  }

  void text(const std::string& name, std::string* value) {
    if (has(name))
      *value = scalar<std::string>(take(name), key(name), "a string");
  }

  template <int N>
  void vector(const std::string& name, Eigen::Matrix<double, N, 1>* value) {
    if (!has(name))
      return;
    const YAML::Node n = take(name);
    if (!n.IsSequence() || n.size() != N) {
      throw ScenarioError("scenario key '" + key(name) + "': expected a list of " +
                          std::to_string(N) + " numbers");
    }
    for (int i = 0; i < N; ++i) {
      (*value)[i] = scalarNumber(n[i], key(name) + "[" + std::to_string(i) + "]");
    }
  }

  /// The map `name`, when present, read by `read(MapReader& section)`; its unread keys are
  /// rejected. The section's path in messages is this map's path and `name`.
  template <typename Read>
  void section(const std::string& name, Read read) {
    if (!has(name))
      return;
    MapReader m(take(name), key(name));
    read(m);
    m.finish();
  }

  /// The list `name` (which must be present) of maps, each read by `read_item(MapReader& item,
  /// const std::string& path)`, which returns the element; the item's unread keys are rejected.
  template <typename T, typename ReadItem>
  std::vector<T> list(const std::string& name, ReadItem read_item) {
    const YAML::Node n = take(name);
    const std::string path = key(name);
    if (!n.IsSequence())
      throw ScenarioError("scenario key '" + path + "': expected a list");
    std::vector<T> items;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      MapReader item(n[i], item_path);
      items.push_back(read_item(item, item_path));
      item.finish();
    }
    return items;
  }

  /// Rejects the keys nobody read.
  void finish() const {
    for (const std::string& k : keys_) {
      if (!read_.count(k))
        throw ScenarioError("scenario key '" + key(k) + "': unknown key");
    }
  }

 private:
  std::string where() const {
    return "scenario key '" + (path_.empty() ? std::string("<top>") : path_) + "': ";
  }

  // `n` as a T, or ScenarioError "scenario key '<full_key>': expected <expected>" when it is not
  // a scalar, yaml-cpp cannot convert it or `accept(text, value)` refuses it.
  template <typename T, typename Accept>
  static T scalar(const YAML::Node& n, const std::string& full_key, const char* expected,
                  Accept accept) {
    try {
      if (n.IsScalar()) {
        const T value = n.as<T>();
        if (accept(n.Scalar(), value))
          return value;
      }
    } catch (const YAML::Exception&) {
    }
    throw ScenarioError("scenario key '" + full_key + "': expected " + expected);
  }
  template <typename T>
  static T scalar(const YAML::Node& n, const std::string& full_key, const char* expected) {
    return scalar<T>(n, full_key, expected, [](const std::string&, const T&) { return true; });
  }

  static double scalarNumber(const YAML::Node& n, const std::string& full_key) {
    // yaml-cpp turns "true" into a double error already; ".nan" and ".inf" are numbers to it but
    // not to a scenario.
    return scalar<double>(n, full_key, "a finite number",
                          [](const std::string&, double v) { return std::isfinite(v); });
  }

  YAML::Node node_;
  std::string path_;
  std::set<std::string> keys_, read_;
};

// One of `names` (listed in `values`' order) as its enum value; the error lists the choices.
template <typename Enum, std::size_t N>
Enum readChoice(MapReader& m, const std::string& path, const char* key,
                const char* const (&names)[N]) {
  if (!m.has(key))
    throw ScenarioError("scenario key '" + path + "." + key + "': missing");
  std::string text;
  m.text(key, &text);
  for (std::size_t i = 0; i < N; ++i) {
    if (text == names[i])
      return static_cast<Enum>(i);
  }
  std::string choices;
  for (const char* name : names)
    choices += std::string(choices.empty() ? "" : ", ") + name;
  throw ScenarioError("scenario key '" + path + "." + key + "': '" + text + "' is not one of " +
                      choices);
}

// faults.sensor_faults, link_cuts, clock_jumps and node_restarts (deck_sim/faults.h).
void readFaultWindows(MapReader* m, FaultConfig* faults) {
  if (m->has("sensor_faults")) {
    faults->sensor_faults =
        m->list<SensorFault>("sensor_faults", [](MapReader& f, const std::string& path) {
          SensorFault fault;
          fault.sensor = readChoice<FaultSensor>(f, path, "sensor", kFaultSensorNames);
          fault.mode = readChoice<FaultMode>(f, path, "mode", kFaultModeNames);
          f.number("start_s", &fault.start_s);
          f.number("duration_s", &fault.duration_s);
          f.number("delay_s", &fault.delay_s);
          f.number("period_s", &fault.period_s);
          f.number("on_fraction", &fault.on_fraction);
          return fault;
        });
  }
  if (m->has("link_cuts")) {
    faults->link_cuts = m->list<LinkCut>("link_cuts", [](MapReader& c, const std::string&) {
      LinkCut cut;
      c.number("start_s", &cut.start_s);
      c.number("duration_s", &cut.duration_s);
      return cut;
    });
  }
  if (m->has("clock_jumps")) {
    faults->clock_jumps = m->list<ClockJump>("clock_jumps", [](MapReader& j, const std::string&) {
      ClockJump jump;
      j.number("at_s", &jump.at_s);
      j.number("jump_s", &jump.jump_s);
      return jump;
    });
  }
  if (m->has("node_restarts")) {
    faults->node_restarts =
        m->list<NodeRestart>("node_restarts", [](MapReader& r, const std::string& path) {
          NodeRestart restart;
          restart.node = kRestartableNodes[readChoice<std::size_t>(r, path, "node",
                                                                   kRestartableNodes)];
          r.number("at_s", &restart.at_s);
          r.number("down_s", &restart.down_s);
          return restart;
        });
  }
}

std::vector<Sinusoid> readSinusoids(MapReader* parent, const std::string& name,
                                    const char* amplitude_key) {
  return parent->list<Sinusoid>(name, [&](MapReader& m, const std::string&) {
    Sinusoid s;
    m.number(amplitude_key, &s.amplitude);
    m.number("period_s", &s.period_s);
    m.number("phase_rad", &s.phase_rad);
    return s;
  });
}

// The real camera's errors and the frame's effects beyond noise, blur and gain (ImageEffects).
void readCameraErrors(MapReader* m, ImageEffects* e) {
  m->number("focal_error", &e->focal_error);
  m->vector<2>("principal_point_offset_px", &e->principal_point_offset_px);
  m->number("distortion_k1", &e->distortion_k1);
  m->number("distortion_k2", &e->distortion_k2);
  m->vector<3>("misalignment_rad", &e->misalignment_rad);
  m->number("exposure_s", &e->exposure_s);
  m->number("sensor_scale", &e->sensor_scale);
  if (m->has("jpeg_quality")) {
    std::uint64_t quality = 0;
    m->integer("jpeg_quality", &quality);
    e->jpeg_quality = static_cast<int>(std::min<std::uint64_t>(quality, 1000));
  }
}

void parseInto(const YAML::Node& root, Scenario* s) {
  if (root.IsNull())
    return;  // an empty file: all defaults
  MapReader top(root, "");
  top.integer("seed", &s->seed);
  top.number("physics_rate_hz", &s->physics_rate_hz);
  top.number("camera_rate_hz", &s->camera_rate_hz);
  top.section("initial", [&](MapReader& m) {
    m.vector<3>("position_m", &s->initial.position_m);
    m.vector<3>("position_spread_m", &s->initial.position_spread_m);
    m.number("yaw_rad", &s->initial.yaw_rad);
    m.number("yaw_spread_rad", &s->initial.yaw_spread_rad);
    m.boolean("flying", &s->initial.flying);
  });
  top.section("deck", [&](MapReader& m) {
    std::string model = deckModelName(s->deck.model);
    m.text("model", &model);
    if (model == "stationary") {
      s->deck.model = DeckModelType::kStationary;
    } else if (model == "emulator") {
      s->deck.model = DeckModelType::kEmulator;
    } else if (model == "ship") {
      s->deck.model = DeckModelType::kShip;
    } else {
      throw ScenarioError("scenario key 'deck.model': '" + model +
                          "' is not stationary, emulator or ship");
    }
    m.vector<3>("position_m", &s->deck.position_m);
    m.number("pad_angle_rad", &s->deck.pad_angle_rad);
    m.number("floor_height_m", &s->deck.floor_height_m);
    m.section("emulator", [&](MapReader& e) {
      EmulatorParams& p = s->deck.emulator;
      e.number("plate_size_m", &p.plate_size_m);
      e.number("triangle_side_m", &p.triangle_side_m);
      e.number("arm_length_m", &p.arm_length_m);
      e.number("joint_offset_m", &p.joint_offset_m);
      e.number("mean_height_m", &p.mean_height_m);
      if (e.has("servos")) {
        const std::vector<Sinusoid> servos = readSinusoids(&e, "servos", "amplitude_m");
        if (servos.size() != 3)
          throw ScenarioError("scenario key 'deck.emulator.servos': expected 3 servos");
        for (int i = 0; i < 3; ++i)
          p.servos[i] = servos[i];
      }
    });
    m.section("ship", [&](MapReader& sh) {
      ShipParams& p = s->deck.ship;
      if (sh.has("heave"))
        p.heave = readSinusoids(&sh, "heave", "amplitude_m");
      if (sh.has("roll"))
        p.roll = readSinusoids(&sh, "roll", "amplitude_rad");
      if (sh.has("pitch"))
        p.pitch = readSinusoids(&sh, "pitch", "amplitude_rad");
      sh.number("forward_speed_mps", &p.forward_speed_mps);
      sh.number("deck_length_m", &p.deck_length_m);
      sh.number("deck_width_m", &p.deck_width_m);
      sh.section("sea", [&](MapReader& sea) {
        SeaStateParams& q = s->deck.sea;
        std::uint64_t value = static_cast<std::uint64_t>(q.sea_state);
        sea.integer("sea_state", &value);
        q.sea_state = static_cast<int>(std::min<std::uint64_t>(value, 100));
        std::string spectrum =
            q.spectrum == WaveSpectrum::kJonswap ? "jonswap" : "pierson_moskowitz";
        sea.text("spectrum", &spectrum);
        if (spectrum == "pierson_moskowitz") {
          q.spectrum = WaveSpectrum::kPiersonMoskowitz;
        } else if (spectrum == "jonswap") {
          q.spectrum = WaveSpectrum::kJonswap;
        } else {
          throw ScenarioError("scenario key 'deck.ship.sea.spectrum': '" + spectrum +
                              "' is not pierson_moskowitz or jonswap");
        }
        sea.number("jonswap_gamma", &q.jonswap_gamma);
        sea.number("wave_heading_rad", &q.wave_heading_rad);
        value = static_cast<std::uint64_t>(q.components);
        sea.integer("components", &value);
        q.components = static_cast<int>(std::min<std::uint64_t>(value, 100000));
        sea.number("ship_length_m", &q.ship_length_m);
        sea.number("roll_period_s", &q.roll_period_s);
        sea.number("roll_damping", &q.roll_damping);
      });
    });
  });
  top.section("pad", [&](MapReader& m) {
    deck_landing::pad::LandingPad& p = s->pad;
    m.number("plate_size_m", &p.plate_size_m);
    m.number("h_length_m", &p.h_length_m);
    m.number("h_width_m", &p.h_width_m);
    m.number("h_bar_width_m", &p.h_bar_width_m);
    m.number("h_crossbar_height_m", &p.h_crossbar_height_m);
    m.number("led_offset_m", &p.led_offset_m);
    m.number("led_radius_m", &p.led_radius_m);
  });
  top.section("drone", [&](MapReader& m) {
    DroneParams& p = s->drone;
    m.number("mass_kg", &p.mass_kg);
    m.vector<3>("body_size_m", &p.body_size_m);
    m.number("lens_above_bottom_m", &p.lens_above_bottom_m);
    m.number("attitude_time_constant_s", &p.attitude_time_constant_s);
    m.number("yaw_rate_time_constant_s", &p.yaw_rate_time_constant_s);
    m.number("vertical_speed_time_constant_s", &p.vertical_speed_time_constant_s);
    m.number("max_tilt_rad", &p.max_tilt_rad);
    m.number("max_yaw_rate_radps", &p.max_yaw_rate_radps);
    m.number("max_vertical_speed_mps", &p.max_vertical_speed_mps);
    m.number("max_vertical_accel_mps2", &p.max_vertical_accel_mps2);
    m.number("max_thrust_to_weight", &p.max_thrust_to_weight);
    m.number("horizontal_drag_n_s_per_m", &p.horizontal_drag_n_s_per_m);
    m.number("vertical_drag_n_s_per_m", &p.vertical_drag_n_s_per_m);
    m.number("takeoff_height_m", &p.takeoff_height_m);
    m.number("takeoff_speed_mps", &p.takeoff_speed_mps);
    m.number("land_speed_mps", &p.land_speed_mps);
    m.number("command_timeout_s", &p.command_timeout_s);
    m.number("friction", &p.friction);
    m.number("restitution", &p.restitution);
    m.boolean("hover_mode", &p.hover_mode);
    m.number("hover_velocity_time_constant_s", &p.hover_velocity_time_constant_s);
    m.number("hover_integral_time_s", &p.hover_integral_time_s);
    m.section("optical_flow", [&](MapReader& f) {
      f.number("rate_hz", &s->optical_flow.rate_hz);
      f.number("noise_std_mps", &s->optical_flow.noise_std_mps);
      f.number("bias_walk_mps_per_sqrt_s", &s->optical_flow.bias_walk_mps_per_sqrt_s);
    });
    m.section("command_link", [&](MapReader& c) {
      c.number("latency_s", &s->command_link.latency_s);
      c.number("latency_jitter_s", &s->command_link.latency_jitter_s);
      c.number("rate_hz", &s->command_link.rate_hz);
      c.number("loss_hover_s", &s->command_link.loss_hover_s);
    });
  });
  top.section("cameras", [&](MapReader& m) {
    m.section("front", [&](MapReader& f) {
      f.number("noise_std", &s->front_camera.noise_std);
      f.number("blur_sigma_px", &s->front_camera.blur_sigma_px);
      f.number("exposure_gain", &s->front_camera.exposure_gain);
      f.number("axis_depression_rad", &s->front_camera_model.axis_depression_rad);
      f.number("fov_u_rad", &s->front_camera_model.fov_u_rad);
      f.number("fov_v_rad", &s->front_camera_model.fov_v_rad);
      f.vector<3>("lens_in_body_m", &s->front_camera_lens_in_body_m);
      readCameraErrors(&f, &s->front_camera);
    });
    m.section("bottom", [&](MapReader& b) {
      b.number("noise_std", &s->bottom_camera.noise_std);
      b.number("blur_sigma_px", &s->bottom_camera.blur_sigma_px);
      b.number("exposure_gain", &s->bottom_camera.exposure_gain);
      b.number("k_over_f", &s->bottom_camera_model.k_over_f);
      readCameraErrors(&b, &s->bottom_camera);
    });
  });
  top.section("imu", [&](MapReader& m) {
    ImuParams& p = s->imu;
    m.number("rate_hz", &p.rate_hz);
    m.number("roll_pitch_noise_std_rad", &p.roll_pitch_noise_std_rad);
    m.number("yaw_noise_std_rad", &p.yaw_noise_std_rad);
    m.number("yaw_drift_flying_radps", &p.yaw_drift_flying_radps);
    m.number("yaw_drift_ground_radps", &p.yaw_drift_ground_radps);
    m.number("gyro_noise_std_radps", &p.gyro_noise_std_radps);
    m.number("accel_noise_std_mps2", &p.accel_noise_std_mps2);
    m.number("gyro_bias_std_radps", &p.gyro_bias_std_radps);
    m.number("gyro_bias_walk_radps_per_sqrt_s", &p.gyro_bias_walk_radps_per_sqrt_s);
    m.number("accel_bias_std_mps2", &p.accel_bias_std_mps2);
    m.number("accel_bias_walk_mps2_per_sqrt_s", &p.accel_bias_walk_mps2_per_sqrt_s);
    m.number("misalignment_std_rad", &p.misalignment_std_rad);
  });
  top.section("sonar", [&](MapReader& m) {
    SonarParams& p = s->sonar;
    m.number("rate_hz", &p.rate_hz);
    m.number("noise_std_m", &p.noise_std_m);
    m.number("min_range_m", &p.min_range_m);
    m.number("max_range_m", &p.max_range_m);
    m.number("field_of_view_rad", &p.field_of_view_rad);
    m.boolean("beam_cone", &p.beam_cone);
  });
  top.section("wind", [&](MapReader& m) {
    m.vector<3>("steady_mps", &s->wind.steady_mps);
    m.section("turbulence", [&](MapReader& t) {
      std::string model = s->wind.turbulence == TurbulenceModel::kDryden ? "dryden" : "none";
      t.text("model", &model);
      if (model == "none") {
        s->wind.turbulence = TurbulenceModel::kNone;
      } else if (model == "dryden") {
        s->wind.turbulence = TurbulenceModel::kDryden;
      } else {
        throw ScenarioError("scenario key 'wind.turbulence.model': '" + model +
                            "' is not none or dryden");
      }
      t.number("wind_speed_20ft_mps", &s->wind.turbulence_wind_speed_20ft_mps);
    });
  });
  top.section("faults", [&](MapReader& m) {
    m.number("frame_drop_probability", &s->faults.frame_drop_probability);
    m.number("latency_s", &s->faults.latency_s);
    m.number("latency_jitter_s", &s->faults.latency_jitter_s);
    m.number("frame_time_jitter_s", &s->faults.frame_time_jitter_s);
    m.number("sonar_outlier_probability", &s->sonar.outlier_probability);
    m.number("sonar_dropout_probability", &s->sonar.dropout_probability);
    m.section("gusts", [&](MapReader& g) {
      g.number("rate_per_s", &s->wind.gust_rate_per_s);
      g.number("speed_mps", &s->wind.gust_speed_mps);
      g.number("duration_s", &s->wind.gust_duration_s);
    });
    if (m.has("distractor_lights")) {
      s->faults.distractor_lights =
          m.list<RedLight>("distractor_lights", [](MapReader& l, const std::string&) {
            RedLight light;
            l.vector<3>("position_m", &light.position_m);
            l.number("radius_m", &light.radius_m);
            return light;
          });
    }
    if (m.has("occlusions")) {
      s->faults.occlusions =
          m.list<OcclusionWindow>("occlusions", [](MapReader& w, const std::string& path) {
            OcclusionWindow window;
            if (!w.has("camera"))
              throw ScenarioError("scenario key '" + path + ".camera': missing (front or bottom)");
            std::string camera;
            w.text("camera", &camera);
            if (camera == "front") {
              window.camera = Camera::kFront;
            } else if (camera == "bottom") {
              window.camera = Camera::kBottom;
            } else {
              throw ScenarioError("scenario key '" + path + ".camera': '" + camera +
                                  "' is not front or bottom");
            }
            w.number("start_s", &window.start_s);
            w.number("duration_s", &window.duration_s);
            return window;
          });
    }
    readFaultWindows(&m, &s->faults);
  });
  top.section("render", [&](MapReader& m) {
    SceneParams& p = s->render;
    std::string background = p.background == Background::kFloor ? "floor" : "sea";
    m.text("background", &background);
    if (background == "floor") {
      p.background = Background::kFloor;
    } else if (background == "sea") {
      p.background = Background::kSea;
    } else {
      throw ScenarioError("scenario key 'render.background': '" + background +
                          "' is not floor or sea");
    }
    m.number("pad_texture_pixels_per_m", &p.pad_texture_pixels_per_m);
    m.number("floor_texture_pixels_per_m", &p.floor_texture_pixels_per_m);
    m.number("floor_extent_m", &p.floor_extent_m);
    m.number("led_core_min_radius_px", &p.led_core_min_radius_px);
    m.number("led_glow_sigma_px", &p.led_glow_sigma_px);
    m.number("led_glow_strength", &p.led_glow_strength);
    std::uint64_t texture_seed = p.texture_seed;
    m.integer("texture_seed", &texture_seed);
    p.texture_seed = texture_seed;
  });
  top.finish();
}

void check(bool ok, const std::string& key, const std::string& what) {
  if (!ok)
    throw ScenarioError("scenario key '" + key + "': " + what);
}

// isValid() messages start with the field's name: prefix them with the section's key.
void checkStruct(bool ok, const std::string& section, const std::string& why) {
  if (!ok) {
    const size_t space = why.find(' ');
    throw ScenarioError("scenario key '" + section + "." + why.substr(0, space) +
                        "':" + (space == std::string::npos ? std::string() : why.substr(space)));
  }
}

bool divides(double physics_hz, double rate_hz) {
  const double ratio = physics_hz / rate_hz;
  return std::fabs(ratio - std::round(ratio)) < 1e-9 && std::round(ratio) >= 1.0;
}

}  // namespace

const char* deckModelName(DeckModelType model) {
  switch (model) {
    case DeckModelType::kStationary:
      return "stationary";
    case DeckModelType::kEmulator:
      return "emulator";
    case DeckModelType::kShip:
      return "ship";
  }
  return "unknown";
}

namespace {

void checkWindow(double start_s, double duration_s, const std::string& path) {
  if (!(start_s >= 0.0))
    throw ScenarioError("scenario key '" + path + ".start_s': must not be negative");
  if (!(duration_s > 0.0))
    throw ScenarioError("scenario key '" + path + ".duration_s': must be positive");
}

void validateFaultWindows(const FaultConfig& faults) {
  for (std::size_t i = 0; i < faults.sensor_faults.size(); ++i) {
    const SensorFault& f = faults.sensor_faults[i];
    const std::string path = "faults.sensor_faults[" + std::to_string(i) + "]";
    checkWindow(f.start_s, f.duration_s, path);
    if (!(f.delay_s > 0.0 && f.delay_s <= 10.0))
      throw ScenarioError("scenario key '" + path + ".delay_s': must lie in (0, 10] s");
    if (!(f.period_s > 0.0))
      throw ScenarioError("scenario key '" + path + ".period_s': must be positive");
    if (!(f.on_fraction >= 0.0 && f.on_fraction < 1.0))
      throw ScenarioError("scenario key '" + path + ".on_fraction': must lie in [0, 1)");
  }
  for (std::size_t i = 0; i < faults.link_cuts.size(); ++i) {
    checkWindow(faults.link_cuts[i].start_s, faults.link_cuts[i].duration_s,
                "faults.link_cuts[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < faults.clock_jumps.size(); ++i) {
    const std::string path = "faults.clock_jumps[" + std::to_string(i) + "]";
    if (!(faults.clock_jumps[i].at_s >= 0.0))
      throw ScenarioError("scenario key '" + path + ".at_s': must not be negative");
    if (faults.clock_jumps[i].jump_s == 0.0 || std::abs(faults.clock_jumps[i].jump_s) > 3600.0)
      throw ScenarioError("scenario key '" + path + ".jump_s': must be non-zero, at most 3600 s");
  }
  for (std::size_t i = 0; i < faults.node_restarts.size(); ++i) {
    const std::string path = "faults.node_restarts[" + std::to_string(i) + "]";
    if (!(faults.node_restarts[i].at_s >= 0.0))
      throw ScenarioError("scenario key '" + path + ".at_s': must not be negative");
    if (!(faults.node_restarts[i].down_s > 0.0 && faults.node_restarts[i].down_s <= 600.0))
      throw ScenarioError("scenario key '" + path + ".down_s': must lie in (0, 600] s");
  }
}

}  // namespace

void Scenario::validate() const {
  std::string why;
  check(physics_rate_hz >= 200.0 && physics_rate_hz <= 5000.0, "physics_rate_hz",
        "must lie in [200, 5000] Hz");
  check(camera_rate_hz > 0.0 && divides(physics_rate_hz, camera_rate_hz), "camera_rate_hz",
        "must be positive and divide physics_rate_hz");
  check(imu.rate_hz > 0.0 && divides(physics_rate_hz, imu.rate_hz), "imu.rate_hz",
        "must be positive and divide physics_rate_hz");
  check(sonar.rate_hz > 0.0 && divides(physics_rate_hz, sonar.rate_hz), "sonar.rate_hz",
        "must be positive and divide physics_rate_hz");
  check(initial.position_spread_m.minCoeff() >= 0.0, "initial.position_spread_m",
        "must not be negative");
  check(initial.yaw_spread_rad >= 0.0 && initial.yaw_spread_rad <= M_PI, "initial.yaw_spread_rad",
        "must lie in [0, pi]");
  check(std::fabs(initial.yaw_rad) <= 4.0 * M_PI, "initial.yaw_rad", "must lie in [-4 pi, 4 pi]");
  check(initial.position_m.head<2>().norm() < 1000.0, "initial.position_m",
        "must lie within 1 km of N's origin");
  check(!initial.flying || initial.position_m.z() > deck.floor_height_m + 0.1, "initial.position_m",
        "a flying start must be at least 0.1 m above the floor");
  check(deck.floor_height_m <= 0.0 && deck.floor_height_m >= -100.0, "deck.floor_height_m",
        "must lie in [-100, 0] m (the deck at rest is at z = deck.position_m[2] >= floor)");
  check(deck.position_m.z() >= deck.floor_height_m, "deck.position_m",
        "must not be below the floor");
  check(std::fabs(deck.pad_angle_rad) <= 2.0 * M_PI, "deck.pad_angle_rad",
        "must lie in [-2 pi, 2 pi]");
  checkStruct(deck.emulator.isValid(&why), "deck.emulator", why);
  checkStruct(deck.ship.isValid(&why), "deck.ship", why);
  checkStruct(deck.sea.isValid(&why), "deck.ship.sea", why);
  checkStruct(pad.isValid(&why), "pad", why);
  checkStruct(drone.isValid(&why), "drone", why);
  checkStruct(optical_flow.isValid(&why), "drone.optical_flow", why);
  check(command_link.latency_s >= 0.0 && command_link.latency_s <= 2.0,
        "drone.command_link.latency_s", "must lie in [0, 2] s");
  check(command_link.latency_jitter_s >= 0.0 && command_link.latency_jitter_s <= 1.0,
        "drone.command_link.latency_jitter_s", "must lie in [0, 1] s");
  check(command_link.rate_hz == 0.0 ||
            (command_link.rate_hz >= 1.0 && command_link.rate_hz <= physics_rate_hz),
        "drone.command_link.rate_hz", "must be 0 (at once) or lie in [1, physics_rate_hz] Hz");
  checkStruct(imu.isValid(&why), "imu", why);
  if (!sonar.isValid(&why)) {
    // The outlier probability is set under faults.
    if (why.rfind("outlier_probability", 0) == 0)
      throw ScenarioError("scenario key 'faults.sonar_outlier_probability': must lie in [0, 1]");
    if (why.rfind("dropout_probability", 0) == 0)
      throw ScenarioError("scenario key 'faults.sonar_dropout_probability': must lie in [0, 1]");
    checkStruct(false, "sonar", why);
  }
  checkStruct(front_camera.isValid(&why), "cameras.front", why);
  checkStruct(bottom_camera.isValid(&why), "cameras.bottom", why);
  checkStruct(front_camera_model.isValid(&why), "cameras.front", why);
  checkStruct(bottom_camera_model.isValid(&why), "cameras.bottom", why);
  check(front_camera_lens_in_body_m.norm() < 1.0, "cameras.front.lens_in_body_m",
        "must lie within 1 m of B");
  check(wind.steady_mps.norm() <= 20.0, "wind.steady_mps", "must be at most 20 m/s");
  check(wind.turbulence_wind_speed_20ft_mps >= 0.0 && wind.turbulence_wind_speed_20ft_mps <= 30.0,
        "wind.turbulence.wind_speed_20ft_mps", "must lie in [0, 30] m/s");
  check(wind.turbulence == TurbulenceModel::kNone || wind.turbulenceW20() > 0.0,
        "wind.turbulence.wind_speed_20ft_mps",
        "dryden needs a wind speed: set it, or a non-zero wind.steady_mps");
  check(wind.gust_rate_per_s >= 0.0 && wind.gust_rate_per_s <= 10.0, "faults.gusts.rate_per_s",
        "must lie in [0, 10] per second");
  check(wind.gust_speed_mps >= 0.0 && wind.gust_speed_mps <= 20.0, "faults.gusts.speed_mps",
        "must lie in [0, 20] m/s");
  check(wind.gust_duration_s > 0.0 && wind.gust_duration_s <= 60.0, "faults.gusts.duration_s",
        "must lie in (0, 60] s");
  check(faults.frame_drop_probability >= 0.0 && faults.frame_drop_probability <= 1.0,
        "faults.frame_drop_probability", "must lie in [0, 1]");
  check(faults.latency_s >= 0.0 && faults.latency_s <= 2.0, "faults.latency_s",
        "must lie in [0, 2] s");
  check(faults.latency_jitter_s >= 0.0 && faults.latency_jitter_s <= 1.0,
        "faults.latency_jitter_s", "must lie in [0, 1] s");
  check(faults.frame_time_jitter_s >= 0.0 && faults.frame_time_jitter_s <= 0.05,
        "faults.frame_time_jitter_s", "must lie in [0, 0.05] s");
  for (size_t i = 0; i < faults.distractor_lights.size(); ++i) {
    check(faults.distractor_lights[i].radius_m > 0.0 && faults.distractor_lights[i].radius_m <= 1.0,
          "faults.distractor_lights[" + std::to_string(i) + "].radius_m", "must lie in (0, 1] m");
  }
  for (size_t i = 0; i < faults.occlusions.size(); ++i) {
    const std::string path = "faults.occlusions[" + std::to_string(i) + "]";
    check(faults.occlusions[i].start_s >= 0.0, path + ".start_s", "must not be negative");
    check(faults.occlusions[i].duration_s > 0.0, path + ".duration_s", "must be positive");
  }
  check(command_link.loss_hover_s >= 0.0 && command_link.loss_hover_s <= 60.0,
        "drone.command_link.loss_hover_s", "must lie in [0, 60] s");
  validateFaultWindows(faults);
  SceneParams scene = sceneParams();
  if (!scene.isValid(&why))
    checkStruct(false, "render", why);
}

SceneParams Scenario::sceneParams() const {
  SceneParams scene = render;
  scene.pad = pad;
  scene.floor_height_m = deck.floor_height_m;
  scene.deck_surface_size_m = deck.model == DeckModelType::kShip
                                  ? Eigen::Vector2d(deck.ship.deck_length_m, deck.ship.deck_width_m)
                                  : Eigen::Vector2d::Zero();
  return scene;
}

namespace {

void emitVector(YAML::Emitter* out, const char* key, const Eigen::VectorXd& v) {
  *out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < v.size(); ++i)
    *out << v[i];
  *out << YAML::EndSeq;
}

template <typename T>
void emit(YAML::Emitter* out, const char* key, const T& value) {
  *out << YAML::Key << key << YAML::Value << value;
}

// `key:` and a block map whose entries `entries()` emits: what MapReader::section() reads.
template <typename Entries>
void emitSection(YAML::Emitter* out, const char* key, Entries entries) {
  *out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  entries();
  *out << YAML::EndMap;
}

// `key:` and a list of flow maps, one an item, whose entries `entries(item)` emits: what
// MapReader::list() reads.
template <typename Items, typename Entries>
void emitList(YAML::Emitter* out, const char* key, const Items& items, Entries entries) {
  *out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const auto& item : items) {
    *out << YAML::Flow << YAML::BeginMap;
    entries(item);
    *out << YAML::EndMap;
  }
  *out << YAML::EndSeq;
}

template <typename Terms>
void emitSinusoids(YAML::Emitter* out, const char* key, const char* amplitude_key,
                   const Terms& terms) {
  emitList(out, key, terms, [&](const Sinusoid& t) {
    emit(out, amplitude_key, t.amplitude);
    emit(out, "period_s", t.period_s);
    emit(out, "phase_rad", t.phase_rad);
  });
}

void emitEffects(YAML::Emitter* out, const ImageEffects& e) {
  emit(out, "noise_std", e.noise_std);
  emit(out, "blur_sigma_px", e.blur_sigma_px);
  emit(out, "exposure_gain", e.exposure_gain);
}

void emitCameraErrors(YAML::Emitter* out, const ImageEffects& e) {
  emit(out, "focal_error", e.focal_error);
  emitVector(out, "principal_point_offset_px", e.principal_point_offset_px);
  emit(out, "distortion_k1", e.distortion_k1);
  emit(out, "distortion_k2", e.distortion_k2);
  emitVector(out, "misalignment_rad", e.misalignment_rad);
  emit(out, "exposure_s", e.exposure_s);
  emit(out, "sensor_scale", e.sensor_scale);
  emit(out, "jpeg_quality", e.jpeg_quality);
}

}  // namespace

std::string scenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  emit(&out, "seed", s.seed);
  emit(&out, "physics_rate_hz", s.physics_rate_hz);
  emit(&out, "camera_rate_hz", s.camera_rate_hz);
  emitSection(&out, "initial", [&] {
    emitVector(&out, "position_m", s.initial.position_m);
    emitVector(&out, "position_spread_m", s.initial.position_spread_m);
    emit(&out, "yaw_rad", s.initial.yaw_rad);
    emit(&out, "yaw_spread_rad", s.initial.yaw_spread_rad);
    emit(&out, "flying", s.initial.flying);
  });
  emitSection(&out, "deck", [&] {
    emit(&out, "model", deckModelName(s.deck.model));
    emitVector(&out, "position_m", s.deck.position_m);
    emit(&out, "pad_angle_rad", s.deck.pad_angle_rad);
    emit(&out, "floor_height_m", s.deck.floor_height_m);
    emitSection(&out, "emulator", [&] {
      const EmulatorParams& p = s.deck.emulator;
      emit(&out, "plate_size_m", p.plate_size_m);
      emit(&out, "triangle_side_m", p.triangle_side_m);
      emit(&out, "arm_length_m", p.arm_length_m);
      emit(&out, "joint_offset_m", p.joint_offset_m);
      emit(&out, "mean_height_m", p.mean_height_m);
      emitSinusoids(&out, "servos", "amplitude_m", p.servos);
    });
    emitSection(&out, "ship", [&] {
      const ShipParams& p = s.deck.ship;
      emitSinusoids(&out, "heave", "amplitude_m", p.heave);
      emitSinusoids(&out, "roll", "amplitude_rad", p.roll);
      emitSinusoids(&out, "pitch", "amplitude_rad", p.pitch);
      emit(&out, "forward_speed_mps", p.forward_speed_mps);
      emit(&out, "deck_length_m", p.deck_length_m);
      emit(&out, "deck_width_m", p.deck_width_m);
      emitSection(&out, "sea", [&] {
        const SeaStateParams& q = s.deck.sea;
        emit(&out, "sea_state", q.sea_state);
        emit(&out, "spectrum",
             q.spectrum == WaveSpectrum::kJonswap ? "jonswap" : "pierson_moskowitz");
        emit(&out, "jonswap_gamma", q.jonswap_gamma);
        emit(&out, "wave_heading_rad", q.wave_heading_rad);
        emit(&out, "components", q.components);
        emit(&out, "ship_length_m", q.ship_length_m);
        emit(&out, "roll_period_s", q.roll_period_s);
        emit(&out, "roll_damping", q.roll_damping);
      });
    });
  });
  emitSection(&out, "pad", [&] {
    const deck_landing::pad::LandingPad& p = s.pad;
    emit(&out, "plate_size_m", p.plate_size_m);
    emit(&out, "h_length_m", p.h_length_m);
    emit(&out, "h_width_m", p.h_width_m);
    emit(&out, "h_bar_width_m", p.h_bar_width_m);
    emit(&out, "h_crossbar_height_m", p.h_crossbar_height_m);
    emit(&out, "led_offset_m", p.led_offset_m);
    emit(&out, "led_radius_m", p.led_radius_m);
  });
  emitSection(&out, "drone", [&] {
    const DroneParams& p = s.drone;
    emit(&out, "mass_kg", p.mass_kg);
    emitVector(&out, "body_size_m", p.body_size_m);
    emit(&out, "lens_above_bottom_m", p.lens_above_bottom_m);
    emit(&out, "attitude_time_constant_s", p.attitude_time_constant_s);
    emit(&out, "yaw_rate_time_constant_s", p.yaw_rate_time_constant_s);
    emit(&out, "vertical_speed_time_constant_s", p.vertical_speed_time_constant_s);
    emit(&out, "max_tilt_rad", p.max_tilt_rad);
    emit(&out, "max_yaw_rate_radps", p.max_yaw_rate_radps);
    emit(&out, "max_vertical_speed_mps", p.max_vertical_speed_mps);
    emit(&out, "max_vertical_accel_mps2", p.max_vertical_accel_mps2);
    emit(&out, "max_thrust_to_weight", p.max_thrust_to_weight);
    emit(&out, "horizontal_drag_n_s_per_m", p.horizontal_drag_n_s_per_m);
    emit(&out, "vertical_drag_n_s_per_m", p.vertical_drag_n_s_per_m);
    emit(&out, "takeoff_height_m", p.takeoff_height_m);
    emit(&out, "takeoff_speed_mps", p.takeoff_speed_mps);
    emit(&out, "land_speed_mps", p.land_speed_mps);
    emit(&out, "command_timeout_s", p.command_timeout_s);
    emit(&out, "friction", p.friction);
    emit(&out, "restitution", p.restitution);
    emit(&out, "hover_mode", p.hover_mode);
    emit(&out, "hover_velocity_time_constant_s", p.hover_velocity_time_constant_s);
    emit(&out, "hover_integral_time_s", p.hover_integral_time_s);
    emitSection(&out, "optical_flow", [&] {
      emit(&out, "rate_hz", s.optical_flow.rate_hz);
      emit(&out, "noise_std_mps", s.optical_flow.noise_std_mps);
      emit(&out, "bias_walk_mps_per_sqrt_s", s.optical_flow.bias_walk_mps_per_sqrt_s);
    });
    emitSection(&out, "command_link", [&] {
      emit(&out, "latency_s", s.command_link.latency_s);
      emit(&out, "latency_jitter_s", s.command_link.latency_jitter_s);
      emit(&out, "rate_hz", s.command_link.rate_hz);
      emit(&out, "loss_hover_s", s.command_link.loss_hover_s);
    });
  });
  emitSection(&out, "cameras", [&] {
    emitSection(&out, "front", [&] {
      emitEffects(&out, s.front_camera);
      emit(&out, "axis_depression_rad", s.front_camera_model.axis_depression_rad);
      emit(&out, "fov_u_rad", s.front_camera_model.fov_u_rad);
      emit(&out, "fov_v_rad", s.front_camera_model.fov_v_rad);
      emitVector(&out, "lens_in_body_m", s.front_camera_lens_in_body_m);
      emitCameraErrors(&out, s.front_camera);
    });
    emitSection(&out, "bottom", [&] {
      emitEffects(&out, s.bottom_camera);
      emit(&out, "k_over_f", s.bottom_camera_model.k_over_f);
      emitCameraErrors(&out, s.bottom_camera);
    });
  });
  emitSection(&out, "imu", [&] {
    const ImuParams& p = s.imu;
    emit(&out, "rate_hz", p.rate_hz);
    emit(&out, "roll_pitch_noise_std_rad", p.roll_pitch_noise_std_rad);
    emit(&out, "yaw_noise_std_rad", p.yaw_noise_std_rad);
    emit(&out, "yaw_drift_flying_radps", p.yaw_drift_flying_radps);
    emit(&out, "yaw_drift_ground_radps", p.yaw_drift_ground_radps);
    emit(&out, "gyro_noise_std_radps", p.gyro_noise_std_radps);
    emit(&out, "accel_noise_std_mps2", p.accel_noise_std_mps2);
    emit(&out, "gyro_bias_std_radps", p.gyro_bias_std_radps);
    emit(&out, "gyro_bias_walk_radps_per_sqrt_s", p.gyro_bias_walk_radps_per_sqrt_s);
    emit(&out, "accel_bias_std_mps2", p.accel_bias_std_mps2);
    emit(&out, "accel_bias_walk_mps2_per_sqrt_s", p.accel_bias_walk_mps2_per_sqrt_s);
    emit(&out, "misalignment_std_rad", p.misalignment_std_rad);
  });
  emitSection(&out, "sonar", [&] {
    const SonarParams& p = s.sonar;
    emit(&out, "rate_hz", p.rate_hz);
    emit(&out, "noise_std_m", p.noise_std_m);
    emit(&out, "min_range_m", p.min_range_m);
    emit(&out, "max_range_m", p.max_range_m);
    emit(&out, "field_of_view_rad", p.field_of_view_rad);
    emit(&out, "beam_cone", p.beam_cone);
  });
  emitSection(&out, "wind", [&] {
    emitVector(&out, "steady_mps", s.wind.steady_mps);
    emitSection(&out, "turbulence", [&] {
      emit(&out, "model", s.wind.turbulence == TurbulenceModel::kDryden ? "dryden" : "none");
      emit(&out, "wind_speed_20ft_mps", s.wind.turbulence_wind_speed_20ft_mps);
    });
  });
  emitSection(&out, "faults", [&] {
    emit(&out, "frame_drop_probability", s.faults.frame_drop_probability);
    emit(&out, "latency_s", s.faults.latency_s);
    emit(&out, "latency_jitter_s", s.faults.latency_jitter_s);
    emit(&out, "frame_time_jitter_s", s.faults.frame_time_jitter_s);
    emit(&out, "sonar_outlier_probability", s.sonar.outlier_probability);
    emit(&out, "sonar_dropout_probability", s.sonar.dropout_probability);
    emitSection(&out, "gusts", [&] {
      emit(&out, "rate_per_s", s.wind.gust_rate_per_s);
      emit(&out, "speed_mps", s.wind.gust_speed_mps);
      emit(&out, "duration_s", s.wind.gust_duration_s);
    });
    emitList(&out, "distractor_lights", s.faults.distractor_lights, [&](const RedLight& light) {
      emitVector(&out, "position_m", light.position_m);
      emit(&out, "radius_m", light.radius_m);
    });
    emitList(&out, "occlusions", s.faults.occlusions, [&](const OcclusionWindow& window) {
      emit(&out, "camera", window.camera == Camera::kFront ? "front" : "bottom");
      emit(&out, "start_s", window.start_s);
      emit(&out, "duration_s", window.duration_s);
    });
    emitList(&out, "sensor_faults", s.faults.sensor_faults, [&](const SensorFault& f) {
      emit(&out, "sensor", faultSensorName(f.sensor));
      emit(&out, "mode", faultModeName(f.mode));
      emit(&out, "start_s", f.start_s);
      emit(&out, "duration_s", f.duration_s);
      emit(&out, "delay_s", f.delay_s);
      emit(&out, "period_s", f.period_s);
      emit(&out, "on_fraction", f.on_fraction);
    });
    emitList(&out, "link_cuts", s.faults.link_cuts, [&](const LinkCut& cut) {
      emit(&out, "start_s", cut.start_s);
      emit(&out, "duration_s", cut.duration_s);
    });
    emitList(&out, "clock_jumps", s.faults.clock_jumps, [&](const ClockJump& jump) {
      emit(&out, "at_s", jump.at_s);
      emit(&out, "jump_s", jump.jump_s);
    });
    emitList(&out, "node_restarts", s.faults.node_restarts, [&](const NodeRestart& restart) {
      emit(&out, "node", restart.node);
      emit(&out, "at_s", restart.at_s);
      emit(&out, "down_s", restart.down_s);
    });
  });
  emitSection(&out, "render", [&] {
    const SceneParams& p = s.render;
    emit(&out, "background", p.background == Background::kFloor ? "floor" : "sea");
    emit(&out, "pad_texture_pixels_per_m", p.pad_texture_pixels_per_m);
    emit(&out, "floor_texture_pixels_per_m", p.floor_texture_pixels_per_m);
    emit(&out, "floor_extent_m", p.floor_extent_m);
    emit(&out, "led_core_min_radius_px", p.led_core_min_radius_px);
    emit(&out, "led_glow_sigma_px", p.led_glow_sigma_px);
    emit(&out, "led_glow_strength", p.led_glow_strength);
    emit(&out, "texture_seed", p.texture_seed);
  });
  out << YAML::EndMap;
  return out.c_str();
}

namespace {

YAML::Node loadYaml(const std::string& yaml_text) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(std::string("scenario: not valid YAML: ") + error.what());
  }
}

std::string readFile(const std::string& path, const std::string& included_from) {
  std::ifstream file(path);
  if (!file) {
    throw ScenarioError("scenario file '" + path + "'" +
                        (included_from.empty() ? "" : " (included from '" + included_from + "')") +
                        " cannot be read");
  }
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// `over` laid over `base`: maps merge key by key (recursively), anything else replaces.
void mergeInto(YAML::Node base, const YAML::Node& over) {
  for (const auto& entry : over) {
    const std::string key = entry.first.as<std::string>();
    YAML::Node existing = base[key];
    if (existing.IsMap() && entry.second.IsMap()) {
      mergeInto(existing, entry.second);
    } else {
      base[key] = YAML::Clone(entry.second);
    }
  }
}

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The paths an `include:` names (one path or a list), relative to `include_dir` unless absolute.
std::vector<std::string> includedPaths(const YAML::Node& include, const std::string& include_dir,
                                       const std::string& where) {
  std::vector<std::string> names;
  const std::string error = "scenario key 'include'" + where + ": expected a path or a list of paths";
  if (include.IsScalar()) {
    names.push_back(include.Scalar());
  } else if (include.IsSequence()) {
    for (const YAML::Node& item : include) {
      if (!item.IsScalar())
        throw ScenarioError(error);
      names.push_back(item.Scalar());
    }
  } else {
    throw ScenarioError(error);
  }
  for (std::string& name : names) {
    if (name.empty())
      throw ScenarioError(error);
    if (name[0] != '/')
      name = include_dir + name;
  }
  return names;
}

// The YAML of `root` with its includes resolved: each included file (its own includes resolved
// first) in the order listed, then `root`'s own keys over them. `chain` holds the files being read,
// outermost first, to refuse a cycle; `source` names `root` in messages ("" for text). Each file's
// keys are checked on their own as well, so that an unknown key or a wrong type names its file.
YAML::Node resolveIncludes(const YAML::Node& root, const std::string& include_dir,
                           const std::string& source, std::vector<std::string>* chain) {
  if (!root.IsMap() || !root["include"])
    return root;
  const std::string where = source.empty() ? "" : " in '" + source + "'";
  YAML::Node merged(YAML::NodeType::Map);
  for (const std::string& path : includedPaths(root["include"], include_dir, where)) {
    if (std::find(chain->begin(), chain->end(), path) != chain->end()) {
      std::string cycle;
      for (const std::string& file : *chain)
        cycle += "'" + file + "' -> ";
      throw ScenarioError("scenario file '" + path + "': include cycle " + cycle + "'" + path +
                          "'");
    }
    const YAML::Node text = loadYaml(readFile(path, source));
    chain->push_back(path);
    YAML::Node included;
    try {
      included = resolveIncludes(text, directoryOf(path), path, chain);
      Scenario unused;
      parseInto(included, &unused);  // its own keys and types, named in its own file
    } catch (const ScenarioError& error) {
      const std::string what = error.what();
      throw ScenarioError(what.rfind("scenario file '", 0) == 0 ? what : path + ": " + what);
    }
    chain->pop_back();
    if (included.IsMap())
      mergeInto(merged, included);
  }
  YAML::Node own = YAML::Clone(root);
  own.remove("include");
  mergeInto(merged, own);
  return merged;
}

Scenario parseResolved(const YAML::Node& root, const std::string& include_dir,
                       const std::string& source) {
  std::vector<std::string> chain;
  if (!source.empty())
    chain.push_back(source);
  Scenario scenario;
  parseInto(resolveIncludes(root, include_dir, source, &chain), &scenario);
  scenario.validate();
  return scenario;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& include_dir) {
  std::string dir = include_dir;
  if (!dir.empty() && dir.back() != '/')
    dir += '/';
  return parseResolved(loadYaml(yaml_text), dir, "");
}

Scenario loadScenario(const std::string& path) {
  const std::string text = readFile(path, "");
  try {
    return parseResolved(loadYaml(text), directoryOf(path), path);
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    // An error of an included file names that file already.
    throw ScenarioError(what.rfind("scenario file '", 0) == 0 ? what : path + ": " + what);
  }
}

}  // namespace deck_sim
