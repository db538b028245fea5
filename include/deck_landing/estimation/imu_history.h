// The IMU's recent attitude readings, for inputs stamped in the past: an image is located with the
// roll and pitch the IMU read at its capture time, and the yaw turned since then is carried to the
// filters' time. The yaw is unwrapped (continuous through +-pi), so differences of it are turns.
//
// Time: seconds on the estimator's clock. ROS-free: std only.
#pragma once

#include <deque>

namespace deck_landing {
namespace estimation {

class ImuHistory {
 public:
  /// One reading: B relative to L (Eq. 6) [rad], the yaw unwrapped.
  struct Record {
    double stamp_s = 0.0;
    double roll_rad = 0.0;
    double pitch_rad = 0.0;
    double yaw_unwrapped_rad = 0.0;
  };
  /// Which readings an interpolated record comes from, and their weights (summing to 1).
  struct Sources {
    int count = 0;
    double stamps_s[2] = {0.0, 0.0};
    double weights[2] = {0.0, 0.0};
  };

  /// How far past the newest reading at() still answers, with that reading [s].
  static constexpr double kExtrapolationS = 0.05;

  /// Appends a reading (`yaw_rad` wrapped, as the IMU reports it); false (and nothing kept) when
  /// it is not later than the newest one: the history stays sorted.
  bool add(double stamp_s, double roll_rad, double pitch_rad, double yaw_rad);
  /// Drops the readings older than `stamp_s`, keeping at least the newest two.
  void forgetBefore(double stamp_s);
  void clear() { records_.clear(); }

  /// The reading at `stamp_s`, interpolated between the two around it (the newest one up to
  /// kExtrapolationS beyond it); false when the history does not cover `stamp_s`.
  bool at(double stamp_s, Record* record, Sources* sources = nullptr) const;
  /// The yaw turned from `stamp_s` to the newest reading [rad]; 0 when `stamp_s` is not covered.
  double yawChangeSince(double stamp_s) const;

  bool empty() const { return records_.empty(); }
  std::size_t size() const { return records_.size(); }
  const Record& oldest() const { return records_.front(); }
  const Record& newest() const { return records_.back(); }

 private:
  std::deque<Record> records_;
};

}  // namespace estimation
}  // namespace deck_landing
