#include "deck_landing/estimation/imu_history.h"

#include <algorithm>

#include "deck_landing/geometry/frames.h"

namespace deck_landing {
namespace estimation {

bool ImuHistory::add(double stamp_s, double roll_rad, double pitch_rad, double yaw_rad) {
  if (!records_.empty() && stamp_s <= records_.back().stamp_s)
    return false;
  Record record{stamp_s, roll_rad, pitch_rad, yaw_rad};
  if (!records_.empty()) {
    const double previous = records_.back().yaw_unwrapped_rad;
    record.yaw_unwrapped_rad = previous + geometry::wrapAngle(yaw_rad - previous);
  }
  records_.push_back(record);
  return true;
}

void ImuHistory::forgetBefore(double stamp_s) {
  while (records_.size() > 2 && records_.front().stamp_s < stamp_s)
    records_.pop_front();
}

bool ImuHistory::at(double stamp_s, Record* record, Sources* sources) const {
  if (records_.empty() || stamp_s < records_.front().stamp_s)
    return false;
  if (stamp_s >= records_.back().stamp_s) {
    if (stamp_s - records_.back().stamp_s > kExtrapolationS)
      return false;
    *record = records_.back();
    if (sources) {
      sources->count = 1;
      sources->stamps_s[0] = record->stamp_s;
      sources->weights[0] = 1.0;
    }
    return true;
  }
  const auto after = std::upper_bound(records_.begin(), records_.end(), stamp_s,
                                      [](double t, const Record& r) { return t < r.stamp_s; });
  const Record& b = *after;
  const Record& a = *(after - 1);
  const double span = b.stamp_s - a.stamp_s;
  const double w = span > 0.0 ? (stamp_s - a.stamp_s) / span : 0.0;
  record->stamp_s = stamp_s;
  record->roll_rad = a.roll_rad + w * geometry::wrapAngle(b.roll_rad - a.roll_rad);
  record->pitch_rad = a.pitch_rad + w * (b.pitch_rad - a.pitch_rad);
  record->yaw_unwrapped_rad = a.yaw_unwrapped_rad + w * (b.yaw_unwrapped_rad - a.yaw_unwrapped_rad);
  if (sources) {
    sources->count = 2;
    sources->stamps_s[0] = a.stamp_s;
    sources->stamps_s[1] = b.stamp_s;
    sources->weights[0] = 1.0 - w;
    sources->weights[1] = w;
  }
  return true;
}

double ImuHistory::yawChangeSince(double stamp_s) const {
  Record then;
  return at(stamp_s, &then) ? records_.back().yaw_unwrapped_rad - then.yaw_unwrapped_rad : 0.0;
}

}  // namespace estimation
}  // namespace deck_landing
