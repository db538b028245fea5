#include "h_scene_generator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace deck_landing {
namespace vision_test {

namespace {
// The pad in its own plane, in units of the H's height (x right, y down; the H upright, its centre
// at the origin).
struct Design {
  double width = 0.6, bar = 0.15, crossbar = 0.17, offset = 0.0;  // of the H [units]
  cv::Scalar ink, plate, ground, ring;
  int surround = 0;  // 0 none, 1 square plate, 2 disc, 3 ring on a square, 4 hexagon, 5 square ring
  double plate_half = 1.0;  // half-side or radius of the plate [units]
  std::string name;
};

struct Palette {
  cv::Scalar ink, plate;
  const char* name;
};

// Dark on light and light on dark, as painted and printed pads come (BGR).
const Palette kPalettes[] = {
    {{25, 25, 25}, {230, 230, 230}, "black on white"},
    {{20, 20, 20}, {40, 200, 230}, "black on yellow"},
    {{90, 40, 20}, {225, 225, 225}, "dark blue on white"},
    {{235, 235, 235}, {60, 60, 60}, "white on asphalt"},
    {{230, 230, 230}, {60, 140, 40}, "white on green"},
    {{240, 240, 240}, {200, 120, 30}, "white on blue"},
    {{40, 210, 240}, {50, 50, 50}, "yellow on dark grey"},
    {{230, 230, 230}, {30, 120, 230}, "white on orange"},
    {{225, 225, 225}, {25, 25, 25}, "white on black"},
};

Design randomDesign(cv::RNG& rng) {
  Design d;
  d.width = 1.0 / rng.uniform(1.0, 1.8);
  d.bar = rng.uniform(0.15, 0.35) * d.width;
  d.crossbar = rng.uniform(0.10, 0.30);
  d.offset = rng.uniform(-0.06, 0.06);
  const Palette& p = kPalettes[rng.uniform(0, static_cast<int>(std::size(kPalettes)))];
  d.ink = p.ink;
  d.plate = p.plate;
  d.ring = rng.uniform(0, 2) ? p.ink : cv::Scalar(40, 200, 230);
  const double g = rng.uniform(60.0, 170.0);
  d.ground = cv::Scalar(g * rng.uniform(0.7, 1.0), g, g * rng.uniform(0.8, 1.2));
  d.surround = rng.uniform(0, 6);
  d.plate_half = rng.uniform(0.85, 1.2);
  const char* surrounds[] = {"alone", "square", "disc", "ring", "hexagon", "square ring"};
  char text[160];
  std::snprintf(text, sizeof(text), "%s, %s, w/h %.2f bar %.2f cross %.2f", p.name,
                surrounds[d.surround], d.width, d.bar / d.width, d.crossbar);
  d.name = text;
  return d;
}

// The H's outline in plane units, corner order as pad::LandingPad::hOutline() (y down).
std::vector<cv::Point2d> hOutline(const Design& d) {
  const double x = d.width / 2, y = 0.5, ix = x - d.bar;
  const double top = d.offset - d.crossbar / 2, bottom = d.offset + d.crossbar / 2;
  return {{-x, y},  {-x, -y}, {-ix, -y}, {-ix, top},    {ix, top},     {ix, -y},
          {x, -y},  {x, y},   {ix, y},   {ix, bottom},  {-ix, bottom}, {-ix, y}};
}

// Texture drawing: plane units to texture pixels.
struct Texture {
  cv::Mat image;
  double scale = 100.0;  // px per unit
  double half = 2.0;     // the texture spans [-half, half]^2 [units]
  cv::Point toPx(const cv::Point2d& p) const {
    return {cvRound((p.x + half) * scale * 16), cvRound((p.y + half) * scale * 16)};
  }
  void fill(const std::vector<cv::Point2d>& polygon, const cv::Scalar& colour) {
    std::vector<cv::Point> points;
    for (const cv::Point2d& p : polygon)
      points.push_back(toPx(p));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, colour, cv::LINE_AA, 4);
  }
  void disc(double radius, const cv::Scalar& colour) {
    cv::circle(image, toPx({0, 0}), cvRound(radius * scale * 16), colour, -1, cv::LINE_AA, 4);
  }
};

std::vector<cv::Point2d> regularPolygon(int sides, double radius, double turn) {
  std::vector<cv::Point2d> polygon;
  for (int k = 0; k < sides; ++k) {
    const double a = turn + 2.0 * M_PI * k / sides;
    polygon.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return polygon;
}

void drawGround(Texture* t, const Design& d, cv::RNG& rng) {
  t->image.setTo(d.ground);
  // Paving, panels and markings beyond the pad: dark and light shapes the detector must ignore.
  for (int i = rng.uniform(4, 14); i > 0; --i) {
    const cv::Point2d at(rng.uniform(-t->half, t->half), rng.uniform(-t->half, t->half));
    if (std::hypot(at.x, at.y) < d.plate_half + 0.6)
      continue;
    const double a = rng.uniform(0.0, M_PI), l = rng.uniform(0.1, 0.8), w = rng.uniform(0.03, 0.4);
    const cv::Point2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    const double grey = rng.uniform(20.0, 240.0);
    t->fill({at - l * u - w * v, at + l * u - w * v, at + l * u + w * v, at - l * u + w * v},
            cv::Scalar(grey, grey, grey));
  }
}

void drawSurround(Texture* t, const Design& d, cv::RNG& rng) {
  const double r = d.plate_half;
  const double turn = rng.uniform(0.0, M_PI);
  switch (d.surround) {
    case 1:
      t->fill(regularPolygon(4, r * std::sqrt(2.0), M_PI / 4 + turn * 0.1), d.plate);
      break;
    case 2:
      t->disc(r, d.plate);
      break;
    case 3: {  // a ring clear of the H's corners, on a square plate
      const double clear = 1.08 * std::hypot(0.5, d.width / 2);
      const double outer = std::max(clear + 0.12, 0.8 * r);
      t->fill(regularPolygon(4, (outer + 0.1) * std::sqrt(2.0), M_PI / 4), d.plate);
      t->disc(outer, d.ring);
      t->disc(outer - rng.uniform(0.04, 0.1), d.plate);
      break;
    }
    case 4:
      t->fill(regularPolygon(6, r, turn), d.plate);
      break;
    case 5: {
      const double outer = std::max(0.85, r);
      t->fill(regularPolygon(4, (outer + 0.1) * std::sqrt(2.0), M_PI / 4), d.plate);
      t->fill(regularPolygon(4, outer * std::sqrt(2.0), M_PI / 4), d.ring);
      t->fill(regularPolygon(4, (outer - rng.uniform(0.04, 0.1)) * std::sqrt(2.0), M_PI / 4),
              d.plate);
      break;
    }
    default:  // the H painted on the ground itself
      break;
  }
}
}  // namespace

namespace {
// Blends `colour` into the texture where the white glyph `mask` lies, the mask scaled to
// `height_units` and centred on the origin.
void stamp(Texture* t, const cv::Mat& mask, double height_units, const cv::Scalar& colour) {
  const double s = height_units * t->scale / mask.rows;
  cv::Mat scaled;
  cv::resize(mask, scaled, cv::Size(), s, s, cv::INTER_AREA);
  const cv::Point corner(cvRound(t->half * t->scale - scaled.cols / 2.0),
                         cvRound(t->half * t->scale - scaled.rows / 2.0));
  const cv::Rect where = cv::Rect(corner, scaled.size()) & cv::Rect(0, 0, t->image.cols, t->image.rows);
  cv::Mat region = t->image(where);
  for (int r = 0; r < region.rows; ++r) {
    for (int c = 0; c < region.cols; ++c) {
      const double alpha = scaled.at<uchar>(r, c) / 255.0;
      cv::Vec3b& px = region.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k)
        px[k] = cv::saturate_cast<uchar>((1 - alpha) * px[k] + alpha * colour[k]);
    }
  }
}

// A letter of a Hershey font, white on black, cropped to its ink.
cv::Mat letterMask(const std::string& letter, int font, int thickness) {
  cv::Mat canvas(400, 400, CV_8UC1, cv::Scalar(0));
  cv::putText(canvas, letter, cv::Point(60, 320), font, 9.0, cv::Scalar(255), thickness, cv::LINE_AA);
  std::vector<cv::Point> ink;
  cv::findNonZero(canvas > 127, ink);
  return canvas(cv::boundingRect(ink)).clone();
}

// Another glyph where the H would be: letters, a serif I, +, rectangles, bars, court markings.
void drawOtherGlyph(Texture* t, const Design& d, cv::RNG& rng, std::string* name) {
  const char* letters[] = {"E", "F", "T", "I", "U", "N", "X", "A", "L", "K"};
  const int kind = rng.uniform(0, 17);
  const double w = d.width / 2, b = d.bar, c = d.crossbar / 2;
  if (kind < 10) {
    const int font = rng.uniform(0, 2) ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX;
    stamp(t, letterMask(letters[kind], font, rng.uniform(22, 45)), 1.0, d.ink);
    *name = std::string("letter ") + letters[kind];
    return;
  }
  switch (kind) {
    case 10:
      stamp(t, letterMask("I", cv::FONT_HERSHEY_TRIPLEX, 30), 1.0, d.ink);
      *name = "serif I";
      break;
    case 11:
      t->fill({{-b / 2, -0.5}, {b / 2, -0.5}, {b / 2, -c}, {w, -c},  {w, c},   {b / 2, c},
               {b / 2, 0.5},   {-b / 2, 0.5}, {-b / 2, c}, {-w, c},  {-w, -c}, {-b / 2, -c}},
              d.ink);
      *name = "plus";
      break;
    case 12:
      t->fill({{-w, -0.5}, {w, -0.5}, {w, 0.5}, {-w, 0.5}}, d.ink);
      *name = "solid rectangle";
      break;
    case 13:
    case 14: {  // a marked box, with a centre line across for 14
      t->fill({{-w, -0.5}, {w, -0.5}, {w, 0.5}, {-w, 0.5}}, d.ink);
      t->fill({{-w + b, -0.5 + b}, {w - b, -0.5 + b}, {w - b, 0.5 - b}, {-w + b, 0.5 - b}},
              d.plate);
      if (kind == 14)
        t->fill({{-w, -c}, {w, -c}, {w, c}, {-w, c}}, d.ink);
      *name = kind == 13 ? "box marking" : "court marking";
      break;
    }
    case 15:
      t->fill({{-w, -0.5}, {-w + b, -0.5}, {-w + b, 0.5}, {-w, 0.5}}, d.ink);
      t->fill({{w - b, -0.5}, {w, -0.5}, {w, 0.5}, {w - b, 0.5}}, d.ink);
      *name = "two bars";
      break;
    default:  // a ladder: two rungs
      t->fill({{-w, -0.5}, {-w + b, -0.5}, {-w + b, 0.5}, {-w, 0.5}}, d.ink);
      t->fill({{w - b, -0.5}, {w, -0.5}, {w, 0.5}, {w - b, 0.5}}, d.ink);
      t->fill({{-w, -0.25 - c}, {w, -0.25 - c}, {w, -0.25 + c}, {-w, -0.25 + c}}, d.ink);
      t->fill({{-w, 0.25 - c}, {w, 0.25 - c}, {w, 0.25 + c}, {-w, 0.25 + c}}, d.ink);
      *name = "ladder";
      break;
  }
}

// Seams, ropes and painted lines across the plate, thinner than the H's bars.
void drawLines(Texture* t, const Design& d, cv::RNG& rng, std::string* name) {
  if (rng.uniform(0.0, 1.0) > 0.4)
    return;
  const int count = rng.uniform(1, 4);
  for (int i = 0; i < count; ++i) {
    const double a = rng.uniform(0.0, M_PI);
    const cv::Point2d through(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));
    const cv::Point2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    const double l = d.plate_half + 0.3, w = 0.5 * rng.uniform(0.008, 0.03);
    const int pick = rng.uniform(0, 3);
    const cv::Scalar colour = pick == 0 ? d.ink : pick == 1 ? 0.75 * d.plate : d.ground;
    t->fill({through - l * u - w * v, through + l * u - w * v, through + l * u + w * v,
             through - l * u + w * v},
            colour);
  }
  *name += ", " + std::to_string(count) + " lines across";
}
}  // namespace

namespace {
cv::Point2d mapPoint(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// A pinhole camera of random size and focal length looking at the plate from up to 40 degrees
// off its normal, the H's height in the image log-uniform between 20 px and 60% of the short
// side, the whole H at least 4 px inside. Returns plane units -> pixels.
bool randomView(const Design& d, cv::RNG& rng, cv::Size* size, cv::Matx33d* plane_to_image,
                double* tilt_deg) {
  const cv::Size sizes[] = {{320, 240}, {640, 360}, {640, 480}, {960, 540}, {1280, 720}};
  *size = sizes[rng.uniform(0, static_cast<int>(std::size(sizes)))];
  const double f = size->width * rng.uniform(0.6, 1.3);
  const double cx = size->width / 2.0 + rng.uniform(-10.0, 10.0), cy = size->height / 2.0;
  const cv::Matx33d k(f, 0, cx, 0, f, cy, 0, 0, 1);
  const double short_side = std::min(size->width, size->height);
  const double h_px = std::exp(rng.uniform(std::log(20.0), std::log(0.6 * short_side)));
  *tilt_deg = rng.uniform(0.0, 40.0);
  const double tilt = *tilt_deg * M_PI / 180.0, azimuth = rng.uniform(0.0, 2 * M_PI);
  const double yaw = rng.uniform(-M_PI, M_PI);
  cv::Matx33d spin, lean;
  cv::Rodrigues(cv::Vec3d(0, 0, yaw), spin);
  cv::Rodrigues(cv::Vec3d(tilt * std::cos(azimuth), tilt * std::sin(azimuth), 0), lean);
  const cv::Matx33d r = lean * spin;
  const double depth = f / h_px;  // one unit (the H's height) spans about h_px
  for (int attempt = 0; attempt < 30; ++attempt) {
    const double u = rng.uniform(0.1, 0.9) * size->width, v = rng.uniform(0.1, 0.9) * size->height;
    const cv::Vec3d t(depth * (u - cx) / f, depth * (v - cy) / f, depth);
    const cv::Matx33d plane(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
    *plane_to_image = k * plane;
    bool inside = true;
    for (const cv::Point2d& corner : hOutline(d)) {
      const cv::Vec3d q = *plane_to_image * cv::Vec3d(corner.x, corner.y, 1.0);
      const cv::Point2d p(q[0] / q[2], q[1] / q[2]);
      inside = inside && q[2] > 0 && p.x >= 4 && p.y >= 4 && p.x <= size->width - 5 &&
               p.y <= size->height - 5;
    }
    if (inside)
      return true;
  }
  return false;
}

// Light and the camera's faults: gain and a gradient, maybe a shadow edge or glare across the
// pad, defocus or motion blur, sensor noise, JPEG.
void degrade(cv::Mat* image, const cv::Point2d& centre, cv::RNG& rng, std::string* name) {
  cv::Mat light(image->size(), CV_32FC1);
  const double gain = rng.uniform(0.5, 1.3), slope = rng.uniform(-0.3, 0.3) / image->cols;
  const double a = rng.uniform(0.0, 2 * M_PI);
  for (int r = 0; r < light.rows; ++r)
    for (int c = 0; c < light.cols; ++c)
      light.at<float>(r, c) = static_cast<float>(
          gain * (1.0 + slope * ((c - centre.x) * std::cos(a) + (r - centre.y) * std::sin(a))));
  if (rng.uniform(0.0, 1.0) < 0.2) {  // a shadow's straight edge near the pad
    const double edge = rng.uniform(-40.0, 40.0), b = rng.uniform(0.0, 2 * M_PI);
    for (int r = 0; r < light.rows; ++r)
      for (int c = 0; c < light.cols; ++c)
        if ((c - centre.x) * std::cos(b) + (r - centre.y) * std::sin(b) > edge)
          light.at<float>(r, c) *= 0.65f;
    *name += ", shadow";
  }
  cv::Mat channels[3], lit;
  cv::split(*image, channels);
  for (cv::Mat& channel : channels)
    channel.convertTo(channel, CV_32F), channel = channel.mul(light);
  cv::merge(channels, 3, lit);
  if (rng.uniform(0.0, 1.0) < 0.15) {  // glare: a bright blob beside the H
    cv::Mat glare(image->size(), CV_32FC3, cv::Scalar::all(0));
    const cv::Point at(cvRound(centre.x + rng.uniform(-60.0, 60.0)),
                       cvRound(centre.y + rng.uniform(-60.0, 60.0)));
    cv::circle(glare, at, rng.uniform(10, 40), cv::Scalar::all(rng.uniform(40.0, 90.0)), -1);
    cv::GaussianBlur(glare, glare, cv::Size(0, 0), 12.0);
    lit += glare;
    *name += ", glare";
  }
  lit.convertTo(*image, CV_8UC3);
  if (rng.uniform(0.0, 1.0) < 0.25) {
    const int length = rng.uniform(3, 8);
    cv::Mat kernel(length, length, CV_32FC1, cv::Scalar(0));
    const double m = rng.uniform(0.0, M_PI);
    cv::line(kernel, cv::Point2d(length / 2.0 - 0.5, length / 2.0 - 0.5) -
                         cv::Point2d(std::cos(m), std::sin(m)) * (length / 2.0),
             cv::Point2d(length / 2.0 - 0.5, length / 2.0 - 0.5) +
                 cv::Point2d(std::cos(m), std::sin(m)) * (length / 2.0),
             cv::Scalar(1.0), 1, cv::LINE_AA);
    kernel /= cv::sum(kernel)[0];
    cv::filter2D(*image, *image, -1, kernel);
    *name += ", motion blur " + std::to_string(length) + " px";
  } else {
    const double sigma = rng.uniform(0.0, 1.5);
    if (sigma > 0.2)
      cv::GaussianBlur(*image, *image, cv::Size(0, 0), sigma);
  }
  cv::Mat noise(image->size(), CV_16SC3), wide;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, rng.uniform(1.0, 8.0));
  image->convertTo(wide, CV_16SC3);
  wide += noise;
  wide.convertTo(*image, CV_8UC3);
  if (rng.uniform(0.0, 1.0) < 0.6) {
    const int quality = rng.uniform(25, 90);
    std::vector<uchar> bytes;
    cv::imencode(".jpg", *image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
    *image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    *name += ", jpeg " + std::to_string(quality);
  }
}
}  // namespace

HSceneTruth generateHScene(std::uint64_t seed, int index, bool negative, cv::Mat* image) {
  cv::RNG rng(seed * 1000003ULL + static_cast<std::uint64_t>(index) * 2 + (negative ? 1 : 0));
  Design d = randomDesign(rng);
  if (d.surround == 0)  // painted on the ground: the ground is the plate
    d.ground = d.plate * rng.uniform(0.85, 1.1);
  cv::Size size;
  cv::Matx33d plane_to_image;
  HSceneTruth truth;
  while (!randomView(d, rng, &size, &plane_to_image, &truth.tilt_deg))
    d = randomDesign(rng);
  // The texture at about twice the image's resolution of the pad, so that warping it samples
  // finely; a blur of half the reduction stands in for the lens' area averaging.
  const double h_px = cv::norm(mapPoint(plane_to_image, {0, -0.5}) - mapPoint(plane_to_image, {0, 0.5}));
  Texture t;
  t.scale = std::clamp(2.0 * h_px, 60.0, 600.0);
  t.image.create(cvRound(2 * t.half * t.scale), cvRound(2 * t.half * t.scale), CV_8UC3);
  drawGround(&t, d, rng);
  drawSurround(&t, d, rng);
  std::string glyph = "H";
  if (negative)
    drawOtherGlyph(&t, d, rng, &glyph);
  else
    t.fill(hOutline(d), d.ink);
  drawLines(&t, d, rng, &glyph);
  cv::GaussianBlur(t.image, t.image, cv::Size(0, 0), std::max(0.3, 0.5 * t.scale / h_px));
  const cv::Matx33d texture_to_plane(1 / t.scale, 0, -t.half, 0, 1 / t.scale, -t.half, 0, 0, 1);
  cv::warpPerspective(t.image, *image, plane_to_image * texture_to_plane, size, cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, d.ground);
  truth.has_h = !negative;
  truth.centre_px = mapPoint(plane_to_image, {0, 0});
  const cv::Point2d tip = mapPoint(plane_to_image, {0, -0.5});
  truth.angle_rad = std::atan2(tip.x - truth.centre_px.x, tip.y - truth.centre_px.y);
  if (truth.angle_rad <= -M_PI / 2)
    truth.angle_rad += M_PI;
  if (truth.angle_rad > M_PI / 2)
    truth.angle_rad -= M_PI;
  truth.height_px = h_px;
  truth.description = d.name + ", " + glyph;
  degrade(image, truth.centre_px, rng, &truth.description);
  char view[96];
  std::snprintf(view, sizeof(view), ", %dx%d, H %.0f px, tilt %.0f deg", size.width, size.height,
                h_px, truth.tilt_deg);
  truth.description += view;
  return truth;
}

}  // namespace vision_test
}  // namespace deck_landing
