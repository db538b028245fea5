// The model of an 'H' that the H-sign detector tests each candidate against, free of the H's exact
// proportions. A painted or printed H is a 12-cornered polygon whose corners, walked around its
// outline, turn convex, convex, convex, reflex, reflex, convex, ... : two runs of four convex
// corners (the ends of the two bars) and two runs of two reflex corners (where the crossbar meets
// the bars). A plane seen through a pinhole keeps straight lines straight and keeps every corner
// convex or reflex, so this sequence survives any perspective; E, F, T, U, X, + and a rectangle have
// other sequences. What is left to tell an H from an I-beam or a ladder is its proportions, which
// are measured in the plane of the H itself: the outer quadrilateral (the bars' outer edges and
// their ends) is mapped onto a square, the other corners read off there.
//
// Corner k below is corner k of pad::LandingPad::hOutline(): x along the bars, y across; corner 0
// the outer end of bar 0 at -x, 1 its end at +x, 2 its inner corner at +x, 3 and 4 the crossbar's
// +x side, 5 bar 1's inner corner at +x, 6 and 7 bar 1's outer ends, 8 to 11 the same at -x.
//
// The pose (centre, bar direction) needs no proportions: they are fitted with the homography, and
// the centre is the image of the centre of the H's outer rectangle (what a minimum-area rectangle
// gives seen from straight above), the bar direction the line from it to the bars' vanishing point.
//
// ROS-free: OpenCV and std only.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "deck_landing/params/field_list.h"

namespace deck_landing {
namespace vision {

constexpr int kHCorners = 12;  ///< vertices of an H's outline

/// How far an H may depart from the common designs and still be taken for one. Fractions are of
/// the H's own size, measured in its plane.
struct HShapeLimits {
  double min_bar_fraction = 0.06;       ///< each bar's width over the H's width [-]
  double max_bar_fraction = 0.45;       ///< [-]
  double min_crossbar_fraction = 0.03;  ///< the crossbar's height over the H's height [-]
  double max_crossbar_fraction = 0.42;  ///< [-]
  double max_crossbar_offset = 0.3;     ///< crossbar centre from the H's middle over its height [-]
  double max_bar_ratio = 2.0;           ///< wider bar over narrower [-]
  /// Bar length over the H's width as seen in the image (a true 1.0-1.8, foreshortened by up to
  /// cos 40 deg either way, with margin) [-].
  double min_aspect = 0.6;
  double max_aspect = 2.8;
  /// Largest distance of a corner from the H model, as a fraction of the H's side, in its plane [-],
  /// plus corner_noise_px over the H's size in the image: a pixel of corner noise weighs more on a
  /// small H.
  double max_residual = 0.1;
  double corner_noise_px = 1.0;  ///< [px]

  /// True when every field is within its bounds (fieldList()) and the least of each pair is
  /// below its most; otherwise false and `why` names the field, by its parameter's name.
  bool isValid(std::string* why = nullptr) const;
};

/// The fields of `limits` by their parameters' names (config/h_sign_detector.yaml: max_residual
/// is max_shape_residual there), with their units and bounds; part of the H detector's list.
params::FieldList fieldList(HShapeLimits& limits);

/// What the 12 corners of a candidate say, measured in the H's plane.
struct HShape {
  double bar_fraction[2] = {0.0, 0.0};  ///< widths of bar 0 (corners 0-3, 10, 11) and bar 1 [-]
  double crossbar_fraction = 0.0;       ///< crossbar height over H height [-]
  double crossbar_offset = 0.0;         ///< crossbar centre from the middle over H height [-]
  double aspect = 0.0;                  ///< bar length over width, in the image [-]
  double residual = 0.0;                ///< largest corner distance from the model [-]
  double size_px = 0.0;                 ///< mean of the H's image length and width [px]
  /// The fitted model's homography: image pixels to the H's square [-1, 1]^2 (x along the bars).
  cv::Matx33d image_to_plane = cv::Matx33d::eye();
};

/// The centre and bar direction of an H.
struct HPose {
  cv::Point2d centre_px;  ///< image of the centre of the H's bounding rectangle [px]
  /// gamma: from the image's v axis to the bars, positive toward +u, in (-pi/2, pi/2] [rad].
  double angle_rad = 0.0;
  double length_px = 0.0;  ///< mean image length of the bars' outer edges [px]
  double width_px = 0.0;   ///< mean image distance between the bars' outer ends [px]
};

/// Indices into `contour` of its 12 most significant vertices, in contour order: a Douglas-Peucker
/// polygon within `tolerance_fraction` of the perimeter, then the vertex closest to the chord of
/// its neighbours is dropped until 12 are left. False when fewer remain, or when a vertex still to
/// drop stands out from its chord by more than 4% of the perimeter (more corners than an H has).
/// A fine tolerance keeps the corners of a sharp H; a coarse one sees through the rounded corners
/// of a small, blurred one.
bool twelveVertices(const std::vector<cv::Point>& contour, double tolerance_fraction,
                    std::vector<int>* vertex_index);

/// A cheap first look at a candidate outline (image pixels): the depth of its second-deepest
/// notch (convexity defect) over its larger bounding-box side [-]. An H has two deep notches, above
/// and below its crossbar (0.29 of its height or more, about 0.15 of the box foreshortened and
/// turned); blobs, rectangles, paving stones and a U (one notch) have less.
double secondNotchDepth(const std::vector<cv::Point>& outline);

/// True at vertex k when the polygon turns there the way it turns overall (convex corner).
std::vector<bool> convexCorners(const std::vector<cv::Point2f>& polygon);

/// Finds where hOutline() corner 0 sits in a 12-vertex `polygon` whose corners follow the H's
/// convex/reflex sequence, walking the polygon in its own order: returns its index, or -1 when the
/// sequence is not an H's. Of the two labellings the H's half-turn symmetry allows, the one whose
/// edge 0 (corner 0 to 1) is the longer is returned. (Walking the polygon the other way would
/// give the H's mirror labellings: the same pose.)
int labelHCorners(const std::vector<cv::Point2f>& polygon);

/// `polygon` reordered so that element k is hOutline() corner k (`start` from labelHCorners()).
std::vector<cv::Point2f> inHOrder(const std::vector<cv::Point2f>& polygon, int start);

/// Measures `corners` (hOutline() order): fits the H model (its outer rectangle the square
/// [-1, 1]^2, the bars' inner edges and the crossbar's sides free) by a homography, least squares
/// over the 12 corners, and reads the bars, the crossbar and the largest corner residual there.
/// False when the corners are degenerate.
bool measureH(const std::vector<cv::Point2f>& corners, HShape* shape);

/// True when `shape` is within `limits`; otherwise false and `why` says which limit failed.
bool withinLimits(const HShape& shape, const HShapeLimits& limits, std::string* why = nullptr);

/// The pose of the H measured as `shape` (measureH()): the image of its outer rectangle's centre
/// and the direction to the vanishing point of its bars. False when degenerate.
bool hPose(const HShape& shape, HPose* pose);

/// Intersection of the line through a, b with the line through c, d; false when parallel.
bool intersectLines(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c,
                    const cv::Point2d& d, cv::Point2d* crossing);

}  // namespace vision
}  // namespace deck_landing
