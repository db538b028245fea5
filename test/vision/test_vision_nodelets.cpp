// rostest: the HSignDetector and LedDetector nodelets on synthetic frames (test/vision/
// pad_renderer.h). Good frames give detections at the true pixel; bad frames (wrong encodings,
// empty, odd sizes, 4K, short data) give a detection that is not found and a counted warning;
// the H detector takes the frame size from camera_info and follows a change; dynamic_reconfigure
// retunes a threshold live; an unreadable reference image fails the load, and so does a
// misspelt parameter, naming it: any key of config/h_sign_detector.yaml or config/led_detector.yaml
// misspelt stops the wrapper's start-up (in this process) naming it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/UInt64.h>
#include <opencv2/imgproc.hpp>

#include "deck_landing/HSignDetection.h"
#include "deck_landing/LedDetection.h"
#include "deck_landing/vision/h_sign_detector_ros.h"
#include "deck_landing/vision/led_detector_ros.h"
#include "pad_renderer.h"
#include "scenes.h"

namespace vt = deck_landing::vision_test;

namespace {

// Every /rosout message seen so far (the nodelets log there through the manager).
std::vector<rosgraph_msgs::Log> g_log;
void onLog(const rosgraph_msgs::Log::ConstPtr& log) {
  g_log.push_back(*log);
}
bool logged(std::uint8_t level, const std::string& text) {
  for (const rosgraph_msgs::Log& log : g_log)
    if (log.level == level && log.msg.find(text) != std::string::npos)
      return true;
  return false;
}

// Calls `step` every 20 ms until `done` returns true or `timeout_s` of wall time has passed.
template <typename Step, typename Done>
bool waitFor(Step step, Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    step();
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

sensor_msgs::CameraInfo cameraInfo(unsigned width, unsigned height) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "camera_optical";
  info.width = width;
  info.height = height;
  info.K = {0.5 * width, 0, 0.5 * width, 0, 0.5 * width, 0.5 * height, 0, 0, 1};
  return info;
}

sensor_msgs::Image toMsg(const cv::Mat& bgr, std::uint32_t seq) {
  sensor_msgs::Image msg;
  msg.header.stamp = ros::Time(1000, seq);
  msg.header.frame_id = "camera_optical";
  msg.height = bgr.rows;
  msg.width = bgr.cols;
  msg.encoding = "bgr8";
  msg.step = bgr.cols * 3;
  msg.data.assign(bgr.data, bgr.data + bgr.total() * 3);
  return msg;
}

// The bad frames of issue 4, each with a unique stamp.
std::vector<std::pair<std::string, sensor_msgs::Image>> badImages(const cv::Mat& good,
                                                                  std::uint32_t first_seq) {
  std::vector<std::pair<std::string, sensor_msgs::Image>> bad;
  std::uint32_t seq = first_seq;
  auto next = [&](const std::string& name, sensor_msgs::Image msg) {
    msg.header.stamp = ros::Time(1000, seq++);
    bad.emplace_back(name, msg);
  };
  sensor_msgs::Image m = toMsg(good, 0);
  m.encoding = "mono8";
  m.step = m.width;
  m.data.resize(m.step * m.height);
  next("mono8", m);
  m = toMsg(good, 0);
  m.encoding = "rgba8";
  m.step = m.width * 4;
  m.data.resize(m.step * m.height);
  next("rgba8", m);
  m = toMsg(good, 0);
  m.encoding = "mono16";
  m.step = m.width * 2;
  m.data.resize(m.step * m.height);
  next("mono16", m);
  m = toMsg(good, 0);
  m.encoding = "bgr16";
  m.step = m.width * 6;
  m.data.resize(m.step * m.height);
  next("bgr16", m);
  m = sensor_msgs::Image();
  m.encoding = "bgr8";
  next("empty", m);
  m = toMsg(good, 0);
  m.width = 0;
  next("zero width", m);
  m = toMsg(cv::Mat(361, 641, CV_8UC3, cv::Scalar(200, 200, 200)), 0);
  next("641x361", m);
  m = toMsg(cv::Mat(2160, 3840, CV_8UC3, cv::Scalar(200, 200, 200)), 0);
  next("4K", m);
  m = toMsg(good, 0);
  m.data.resize(m.data.size() / 2);
  next("short data", m);
  m = toMsg(good, 0);
  m.step = 100;  // shorter than a row
  next("short step", m);
  return bad;
}

template <typename Detection>
struct Listener {
  std::map<std::uint32_t, Detection> by_nsec;  // detections by their stamp's nsec (our seq)
  std::uint64_t bad_images = 0;
  void onDetection(const typename Detection::ConstPtr& d) { by_nsec[d->header.stamp.nsec] = *d; }
  void onBad(const std_msgs::UInt64::ConstPtr& c) { bad_images = c->data; }
};

class VisionNodelets : public testing::Test {
 protected:
  void SetUp() override {
    h_sub_ =
        nh_.subscribe("h_detection", 50, &Listener<deck_landing::HSignDetection>::onDetection, &h_);
    led_sub_ = nh_.subscribe("led_detection", 50,
                             &Listener<deck_landing::LedDetection>::onDetection, &led_);
    h_bad_sub_ = nh_.subscribe("h_sign_detector/bad_images", 5,
                               &Listener<deck_landing::HSignDetection>::onBad, &h_);
    led_bad_sub_ = nh_.subscribe("led_detector/bad_images", 5,
                                 &Listener<deck_landing::LedDetection>::onBad, &led_);
    bottom_pub_ = nh_.advertise<sensor_msgs::Image>("bottom_camera/image_raw", 5);
    // The bottom camera's model, latched: the H detector takes the frame size from it.
    bottom_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("bottom_camera/camera_info", 1, true);
    bottom_info_pub_.publish(cameraInfo(640, 360));
    front_pub_ = nh_.advertise<sensor_msgs::Image>("front_camera/image_raw", 5);
    ASSERT_TRUE(waitFor([] {},
                        [&] {
                          return bottom_pub_.getNumSubscribers() > 0 &&
                                 bottom_info_pub_.getNumSubscribers() > 0 &&
                                 front_pub_.getNumSubscribers() > 0 &&
                                 h_sub_.getNumPublishers() > 0 && led_sub_.getNumPublishers() > 0;
                        },
                        20.0));
  }

  // Publishes `msg` on `pub` until a detection with its stamp arrives.
  template <typename Detection>
  bool roundTrip(ros::Publisher& pub, const sensor_msgs::Image& msg, Listener<Detection>* listener,
                 Detection* out) {
    const std::uint32_t key = msg.header.stamp.nsec;
    const bool ok =
        waitFor([&] { pub.publish(msg); }, [&] { return listener->by_nsec.count(key) > 0; }, 10.0);
    if (ok)
      *out = listener->by_nsec[key];
    return ok;
  }

  ros::NodeHandle nh_;
  Listener<deck_landing::HSignDetection> h_;
  Listener<deck_landing::LedDetection> led_;
  ros::Subscriber h_sub_, led_sub_, h_bad_sub_, led_bad_sub_;
  ros::Publisher bottom_pub_, front_pub_, bottom_info_pub_;
  int g_seq_ = 0;  // stamps of repeated frames
};

cv::Mat bottomFrame(vt::GroundTruth* truth) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.pad_centre_in_local_m = Eigen::Vector3d(0.05, -0.1, 1.2);
  scene.pad_yaw_rad = 0.7;
  scene.pad_tilt_rad = 0.15;
  scene.noise_sigma = 2.0;
  cv::Mat image;
  *truth = renderer.render(scene, &image);
  return image;
}

cv::Mat frontFrame(vt::GroundTruth* truth) {
  vt::PadRenderer renderer;
  vt::Scene scene;
  scene.camera = vt::Camera::kFront;
  scene.pad_centre_in_local_m = Eigen::Vector3d(1.0, 0.1, 1.8);
  scene.pad_yaw_rad = -0.4;
  scene.noise_sigma = 2.0;
  std::mt19937_64 rng(9);
  vt::addRedLights(&scene, 2, rng);  // pattern mode must ignore them
  cv::Mat image;
  *truth = renderer.render(scene, &image);
  return image;
}

}  // namespace

TEST_F(VisionNodelets, GoodFramesAreDetected) {
  vt::GroundTruth h_truth, led_truth;
  const cv::Mat bottom = bottomFrame(&h_truth);
  ASSERT_TRUE(h_truth.h_in_view);
  deck_landing::HSignDetection h;
  ASSERT_TRUE(roundTrip(bottom_pub_, toMsg(bottom, 1), &h_, &h));
  EXPECT_TRUE(h.found);
  EXPECT_NEAR(h.u, h_truth.h_centre_px.x(), 1.0);
  EXPECT_NEAR(h.v, h_truth.h_centre_px.y(), 1.0);
  EXPECT_NEAR(std::remainder(h.angle - h_truth.h_angle_rad, M_PI), 0.0, 0.02);
  EXPECT_EQ(h.header.frame_id, "camera_optical");

  const cv::Mat front = frontFrame(&led_truth);
  ASSERT_TRUE(led_truth.leds_in_view);
  deck_landing::LedDetection led;
  ASSERT_TRUE(roundTrip(front_pub_, toMsg(front, 2), &led_, &led));
  EXPECT_TRUE(led.found);
  EXPECT_TRUE(led.pattern_matched);
  EXPECT_EQ(led.mode, deck_landing::LedDetection::MODE_PATTERN);
  EXPECT_EQ(led.blobs.size(), 4u);
  EXPECT_NEAR(led.u, led_truth.h_centre_px.x(), 1.0);
  EXPECT_NEAR(led.v, led_truth.h_centre_px.y(), 1.0);

  // rgb8 is accepted too (converted).
  sensor_msgs::Image rgb = toMsg(front, 3);
  rgb.encoding = "rgb8";
  cv::Mat view(front.rows, front.cols, CV_8UC3, rgb.data.data());
  cv::cvtColor(front, view, cv::COLOR_BGR2RGB);
  ASSERT_TRUE(roundTrip(front_pub_, rgb, &led_, &led));
  EXPECT_TRUE(led.pattern_matched);
}

TEST_F(VisionNodelets, BadFramesAreCountedAndNeverFound) {
  vt::GroundTruth truth;
  const cv::Mat bottom = bottomFrame(&truth);
  const auto bad = badImages(bottom, 100);
  for (const auto& [name, msg] : bad) {
    deck_landing::HSignDetection h;
    ASSERT_TRUE(roundTrip(bottom_pub_, msg, &h_, &h)) << name;
    EXPECT_FALSE(h.found) << name;
    sensor_msgs::Image front = msg;
    front.header.stamp.nsec += 1000;
    deck_landing::LedDetection led;
    ASSERT_TRUE(roundTrip(front_pub_, front, &led_, &led)) << name;
    EXPECT_FALSE(led.found) << name;
  }
  // A warning says why.
  EXPECT_TRUE(
      waitFor([] {}, [] { return logged(rosgraph_msgs::Log::WARN, "ignored a bad image"); }, 5.0));
  // Each bad frame counted (a frame may have been published more than once by roundTrip).
  EXPECT_TRUE(waitFor(
      [] {}, [&] { return h_.bad_images >= bad.size() && led_.bad_images >= bad.size(); }, 5.0))
      << h_.bad_images << " " << led_.bad_images;
  // And the detectors still work.
  deck_landing::HSignDetection h;
  ASSERT_TRUE(roundTrip(bottom_pub_, toMsg(bottom, 200), &h_, &h));
  EXPECT_TRUE(h.found);
}

TEST_F(VisionNodelets, ThresholdsAreLiveTunable) {
  vt::GroundTruth truth;
  const cv::Mat bottom = bottomFrame(&truth);
  auto setMinAspect = [&](double value) {
    dynamic_reconfigure::Reconfigure srv;
    dynamic_reconfigure::DoubleParameter p;
    p.name = "min_aspect";
    p.value = value;
    srv.request.config.doubles.push_back(p);
    return ros::service::call("h_sign_detector/set_parameters", srv);
  };
  ASSERT_TRUE(ros::service::waitForService("h_sign_detector/set_parameters", 10000));
  // An H longer than any (2.7 times its width): nothing is found.
  ASSERT_TRUE(setMinAspect(2.7));
  deck_landing::HSignDetection h;
  ASSERT_TRUE(roundTrip(bottom_pub_, toMsg(bottom, 300), &h_, &h));
  EXPECT_FALSE(h.found);
  ASSERT_TRUE(setMinAspect(0.6));
  ASSERT_TRUE(roundTrip(bottom_pub_, toMsg(bottom, 301), &h_, &h));
  EXPECT_TRUE(h.found);
}

// Any size: the H detector takes the size from camera_info and follows a change mid-stream;
// a frame of another size than camera_info's is bad input.
TEST_F(VisionNodelets, SizeFollowsCameraInfo) {
  vt::GroundTruth truth;
  const cv::Mat small = bottomFrame(&truth);
  cv::Mat large;
  cv::resize(small, large, cv::Size(1280, 720), 0, 0, cv::INTER_LINEAR);
  deck_landing::HSignDetection h;
  bottom_info_pub_.publish(cameraInfo(1280, 720));
  // Until the new model is in, the 1280x720 frame is bad: publish it until found.
  ASSERT_TRUE(waitFor([&] {},
                      [&] {
                        return roundTrip(bottom_pub_,
                                         toMsg(large, 400 + static_cast<std::uint32_t>(g_seq_++)),
                                         &h_, &h) &&
                               h.found;
                      },
                      10.0));
  // Pixel centres: (x + 0.5) * 2 - 0.5.
  EXPECT_NEAR(h.u, 2.0 * truth.h_centre_px.x() + 0.5, 1.5);
  EXPECT_NEAR(h.v, 2.0 * truth.h_centre_px.y() + 0.5, 1.5);
  EXPECT_TRUE(logged(rosgraph_msgs::Log::INFO, "camera model 1280x720"));
  // Back to 640x360: a 1280x720 frame is now counted as bad, a 640x360 one found.
  bottom_info_pub_.publish(cameraInfo(640, 360));
  ASSERT_TRUE(waitFor([&] {},
                      [&] {
                        return roundTrip(bottom_pub_,
                                         toMsg(small, 500 + static_cast<std::uint32_t>(g_seq_++)),
                                         &h_, &h) &&
                               h.found;
                      },
                      10.0));
  const std::uint64_t bad_before = h_.bad_images;
  ASSERT_TRUE(roundTrip(bottom_pub_, toMsg(large, 600), &h_, &h));
  EXPECT_FALSE(h.found);
  EXPECT_TRUE(waitFor([] {}, [&] { return h_.bad_images > bad_before; }, 5.0));
}

TEST_F(VisionNodelets, DebugImagesWhileSubscribed) {
  vt::GroundTruth h_truth, led_truth;
  const cv::Mat bottom = bottomFrame(&h_truth);
  const cv::Mat front = frontFrame(&led_truth);
  int h_images = 0, led_images = 0;
  auto check = [](const sensor_msgs::Image& image) {
    EXPECT_EQ(image.encoding, "bgr8");
    EXPECT_EQ(image.width, 640u);
    EXPECT_EQ(image.height, 360u);
  };
  ros::Subscriber h_debug = nh_.subscribe<sensor_msgs::Image>(
      "h_detection/debug_image", 5, [&](const sensor_msgs::Image::ConstPtr& image) {
        check(*image);
        ++h_images;
      });
  ros::Subscriber led_debug = nh_.subscribe<sensor_msgs::Image>(
      "led_detection/debug_image", 5, [&](const sensor_msgs::Image::ConstPtr& image) {
        check(*image);
        ++led_images;
      });
  std::uint32_t seq = 400;
  EXPECT_TRUE(waitFor(
      [&] {
        bottom_pub_.publish(toMsg(bottom, seq++));
        front_pub_.publish(toMsg(front, seq++));
      },
      [&] { return h_images > 0 && led_images > 0; }, 10.0));
}

TEST(VisionNodeletLoad, UnreadableReferenceFailsTheLoad) {
  ros::NodeHandle nh;
  ros::param::set("/bad_h_sign_detector/reference_image", "/nonexistent/h_reference.png");
  ASSERT_TRUE(ros::service::waitForService("/manager/load_nodelet", 10000));
  nodelet::NodeletLoad load;
  load.request.name = "/bad_h_sign_detector";
  load.request.type = "deck_landing/HSignDetector";
  // The nodelet's constructor throws: the manager answers with a failure (roscpp turns the
  // exception into a failed call) or success = false, and keeps running the others.
  const bool answered = ros::service::call("/manager/load_nodelet", load);
  EXPECT_FALSE(answered && load.response.success);
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto& names = list.response.nodelets;
  EXPECT_NE(std::find(names.begin(), names.end(), "/h_sign_detector"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "/bad_h_sign_detector"), names.end());
  // The start-up error names the parameter and the path.
  EXPECT_TRUE(waitFor([] {},
                      [] {
                        return logged(rosgraph_msgs::Log::FATAL,
                                      "~reference_image: HSignDetector: cannot read the reference "
                                      "image '/nonexistent/h_reference.png'");
                      },
                      5.0));
}

TEST(VisionNodeletLoad, MisspeltParameterFailsTheLoadNamingIt) {
  // One letter too many: read by nobody, it would leave threshold_mode at its default.
  ros::param::set("/misspelt_h_sign_detector/threshhold_mode", 0);
  ASSERT_TRUE(ros::service::waitForService("/manager/load_nodelet", 10000));
  nodelet::NodeletLoad load;
  load.request.name = "/misspelt_h_sign_detector";
  load.request.type = "deck_landing/HSignDetector";
  const bool answered = ros::service::call("/manager/load_nodelet", load);
  EXPECT_FALSE(answered && load.response.success);
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto& names = list.response.nodelets;
  EXPECT_EQ(std::find(names.begin(), names.end(), "/misspelt_h_sign_detector"), names.end());
  EXPECT_TRUE(waitFor([] {},
                      [] {
                        return logged(rosgraph_msgs::Log::FATAL,
                                      "h_sign_detector: parameter "
                                      "/misspelt_h_sign_detector/threshhold_mode is not a "
                                      "parameter of the h_sign_detector (misspelt?)");
                      },
                      5.0));
}

// Every parameter of the detector's cfg (cfg/HSignDetector.cfg, cfg/LedDetector.cfg) is a field
// of its list by name, of the field's type and with its default: a reconfigure request is applied
// through the list (DetectorRos), and the cfg's defaults are the core's. Returns the count.
template <typename Config, typename Params>
int expectCfgIsInTheList() {
  namespace dp = deck_landing::params;
  const Config cfg_defaults = Config::__getDefault__();
  Params defaults;
  const dp::FieldList list = fieldList(defaults);
  int checked = 0;
  for (const auto& description : Config::__getParamDescriptions__()) {
    const auto field = std::find_if(
        list.begin(), list.end(), [&](const dp::Field& f) { return f.name == description->name; });
    if (field == list.end()) {
      ADD_FAILURE() << description->name << " is no field of the list";
      continue;
    }
    boost::any value;
    description->getValue(cfg_defaults, value);
    if (field->type == dp::Field::Type::kReal)
      EXPECT_EQ(boost::any_cast<double>(value), *field->real) << field->name;
    else if (field->type == dp::Field::Type::kInteger)
      EXPECT_EQ(boost::any_cast<int>(value), field->integerValue()) << field->name;
    else if (field->type == dp::Field::Type::kBoolean)
      EXPECT_EQ(boost::any_cast<bool>(value), *field->boolean) << field->name;
    else
      ADD_FAILURE() << field->name << " is of no type a cfg has";
    ++checked;
  }
  return checked;
}

TEST(VisionWrapperStartUp, TheCfgsParametersAreFieldsWithTheirDefaults) {
  namespace dv = deck_landing::vision;
  // All but the three tracking fields, set at start-up only.
  EXPECT_EQ((expectCfgIsInTheList<deck_landing::HSignDetectorConfig, dv::HSignDetectorParams>()),
            19);
  EXPECT_EQ((expectCfgIsInTheList<deck_landing::LedDetectorConfig, dv::LedDetectorParams>()), 12);
}

// The parameters of `shipped_ns` (a detector's of vision_nodelets.test: its config file, and its
// reference image and reject_frozen_frames from the launch file) into `ns`, then each key in turn
// misspelt (its last letter doubled, the right key removed), as in an edited file: the wrapper's
// start-up fails naming the misspelt key; the parameters as shipped start it. Returns the keys
// checked.
template <typename Wrapper>
int expectEachMisspeltKeyStopsStartUp(const std::string& shipped_ns, const std::string& ns,
                                      const std::string& name) {
  ros::NodeHandle nh("/misspelt_in_process");  // its topics apart from the other tests'
  XmlRpc::XmlRpcValue shipped;
  EXPECT_TRUE(ros::param::get(shipped_ns, shipped));
  EXPECT_EQ(shipped.getType(), XmlRpc::XmlRpcValue::TypeStruct);
  if (shipped.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return 0;
  int checked = 0;
  for (const auto& entry : shipped) {
    const std::string& key = entry.first;
    const std::string misspelt = key + key.back();
    ros::param::set(ns, shipped);
    ros::param::del(ns + "/" + key);
    ros::param::set(ns + "/" + misspelt, entry.second);
    try {
      Wrapper wrapper(nh, ros::NodeHandle(ns));
      ADD_FAILURE() << "no exception for " << misspelt;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what())
                    .find(name + ": parameter " + ns + "/" + misspelt +
                          " is not a parameter of the " + name),
                std::string::npos)
          << error.what();
    }
    ros::param::del(ns);
    ++checked;
  }
  ros::param::set(ns, shipped);
  EXPECT_NO_THROW(Wrapper(nh, ros::NodeHandle(ns)));
  ros::param::del(ns);
  return checked;
}

TEST(VisionWrapperStartUp, EachMisspeltKeyOfTheConfigFilesStopsStartUpNamingIt) {
  namespace dv = deck_landing::vision;
  // 26 keys in the file, and the launch file's reference_image.
  EXPECT_EQ(expectEachMisspeltKeyStopsStartUp<dv::HSignDetectorRos>(
                "/h_sign_detector", "/misspelt_h_in_process", "h_sign_detector"),
            27);
  EXPECT_EQ(expectEachMisspeltKeyStopsStartUp<dv::LedDetectorRos>(
                "/led_detector", "/misspelt_led_in_process", "led_detector"),
            18);
}

// A value of another type or out of its bounds stops start-up too, naming the parameter.
TEST(VisionWrapperStartUp, ABadValueStopsStartUpNamingIt) {
  namespace dv = deck_landing::vision;
  ros::NodeHandle nh("/bad_value_in_process");
  const std::string ns = "/bad_led_in_process";
  struct Case {
    std::string key;
    XmlRpc::XmlRpcValue value;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"red_min", XmlRpc::XmlRpcValue(150.5),
       "led_detector: parameter /bad_led_in_process/red_min must be an integer"},
      {"max_blobs", XmlRpc::XmlRpcValue(3),
       "led_detector: parameter /bad_led_in_process/max_blobs must be within [4, 12]"},
      {"max_range_m", XmlRpc::XmlRpcValue(0.2),
       "led_detector: parameter /bad_led_in_process/max_range_m must be above min_range_m"}};
  for (Case c : cases) {
    ros::param::set(ns + "/" + c.key, c.value);
    try {
      dv::LedDetectorRos wrapper(nh, ros::NodeHandle(ns));
      ADD_FAILURE() << "no exception for " << c.key;
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()), c.message);
    }
    ros::param::del(ns);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vision_nodelets_tester");
  ros::NodeHandle nh;
  ros::Subscriber log_sub = nh.subscribe("/rosout", 200, onLog);
  return RUN_ALL_TESTS();
}
