#include "deck_landing/ros/scene_markers.h"

namespace deck_landing {

namespace {

visualization_msgs::Marker marker(const std::string& frame, int type, int id,
                                  const Eigen::Vector3d& position_m, const Eigen::Vector3d& scale,
                                  const Eigen::Vector4d& rgba) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = "scene";
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.frame_locked = true;  // re-placed by tf at every frame rviz draws
  m.pose.position.x = position_m.x();
  m.pose.position.y = position_m.y();
  m.pose.position.z = position_m.z();
  m.pose.orientation.w = 1.0;
  m.scale.x = scale.x();
  m.scale.y = scale.y();
  m.scale.z = scale.z();
  m.color.r = rgba[0];
  m.color.g = rgba[1];
  m.color.b = rgba[2];
  m.color.a = rgba[3];
  return m;
}

// A pad point (x along the H's bars, y across) sits at (y, x) in the deck frame (the swap of
// C_L^N, Eq. 5): with the pad's set angle 0 the bars point north.
Eigen::Vector3d onDeck(double x_pad_m, double y_pad_m, double z_m) {
  return Eigen::Vector3d(y_pad_m, x_pad_m, z_m);
}

}  // namespace

visualization_msgs::MarkerArray sceneMarkers(const SceneMarkerParams& p) {
  using visualization_msgs::Marker;
  const Eigen::Vector4d white(0.95, 0.95, 0.95, 0.8), black(0.05, 0.05, 0.05, 1.0),
      red(1.0, 0.1, 0.1, 1.0), hull(1.0, 0.67, 0.0, 0.5), label(1.0, 1.0, 1.0, 1.0);
  // The plate is a little transparent: N's axes and label, at the H centre of the deck at rest,
  // show through it.
  const pad::LandingPad& pad = p.pad;
  const double ink_z_m = 0.001;  // the H and the LEDs just above the plate, so they show on it
  visualization_msgs::MarkerArray array;
  auto& m = array.markers;
  m.push_back(marker(p.deck_frame, Marker::CUBE, 0, Eigen::Vector3d(0, 0, -p.plate_thickness_m / 2),
                     Eigen::Vector3d(pad.plate_size_m, pad.plate_size_m, p.plate_thickness_m),
                     white));
  // The H: two bars along the pad's x, the crossbar between them.
  const double bar_y_m = (pad.h_width_m - pad.h_bar_width_m) / 2.0;
  for (const double side : {-1.0, 1.0}) {
    m.push_back(marker(p.deck_frame, Marker::CUBE, static_cast<int>(m.size()),
                       onDeck(0.0, side * bar_y_m, ink_z_m),
                       Eigen::Vector3d(pad.h_bar_width_m, pad.h_length_m, 2 * ink_z_m), black));
  }
  m.push_back(marker(
      p.deck_frame, Marker::CUBE, static_cast<int>(m.size()), onDeck(0.0, 0.0, ink_z_m),
      Eigen::Vector3d(pad.h_width_m - 2 * pad.h_bar_width_m, pad.h_crossbar_height_m, 2 * ink_z_m),
      black));
  Marker leds =
      marker(p.deck_frame, Marker::SPHERE_LIST, static_cast<int>(m.size()), Eigen::Vector3d::Zero(),
             Eigen::Vector3d::Constant(2 * pad.led_radius_m), red);
  for (const Eigen::Vector2d& led : pad.ledCentres()) {
    geometry_msgs::Point point;
    const Eigen::Vector3d on_deck = onDeck(led.x(), led.y(), ink_z_m);
    point.x = on_deck.x();
    point.y = on_deck.y();
    point.z = on_deck.z();
    leds.points.push_back(point);
  }
  m.push_back(leds);
  // The deck's label off the plate's south edge, clear of N's at the H centre.
  Marker deck_label = marker(p.deck_frame, Marker::TEXT_VIEW_FACING, static_cast<int>(m.size()),
                             Eigen::Vector3d(0.0, -(pad.plate_size_m / 2 + 0.1), 0.05),
                             Eigen::Vector3d(0, 0, 0.08), label);
  deck_label.text = p.deck_frame;
  m.push_back(deck_label);

  // The hull: its bottom lens_above_bottom_m below the frame's origin (z down).
  const double hull_centre_z_m = -(p.drone_size_m.z() / 2 - p.lens_above_bottom_m);
  m.push_back(marker(p.drone_frame, Marker::CUBE, static_cast<int>(m.size()),
                     Eigen::Vector3d(0, 0, hull_centre_z_m), p.drone_size_m, hull));
  // The drone's label off the hull's right side, clear of the estimated B's at the lens (and of
  // the mission's phase text above the drone).
  Marker drone_label = marker(p.drone_frame, Marker::TEXT_VIEW_FACING, static_cast<int>(m.size()),
                              Eigen::Vector3d(0, p.drone_size_m.y() / 2 + 0.15, hull_centre_z_m),
                              Eigen::Vector3d(0, 0, 0.08), label);
  drone_label.text = p.drone_frame;
  m.push_back(drone_label);
  return array;
}

}  // namespace deck_landing
