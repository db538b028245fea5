// Track, then search: the bookkeeping both detectors share. A detector with a track looks first
// where its last find has moved to, and over the whole frame when the track is young, when a full
// search is due, when the frame size changed, or when the tracked search fails (then at once, in
// the same frame). What each detector remembers of its find beyond the centre (the H's corners,
// the LEDs' box) it keeps itself.
#pragma once

#include <opencv2/core.hpp>

namespace deck_landing {
namespace vision {

/// What a detect() call did.
enum class SearchKind { kFullFrame, kTracked, kTrackLost };  ///< kTrackLost: then the full frame

/// The schedule of the tracked and full searches, and the track's centre and its last motion.
struct TrackState {
  bool valid = false;
  int age_frames = 0;         ///< found in this many frames in a row
  int since_full_frames = 0;  ///< frames since the last full-frame search
  cv::Size size;              ///< of the frames it was found in [px]
  cv::Point2d centre_px, previous_centre_px;

  /// Whether this frame may be searched around the track alone: tracking on, a track at least
  /// `min_age_frames` old, the full search not due (every `full_every_frames`), the same size.
  bool mayTrack(bool tracking, int min_age_frames, int full_every_frames,
                const cv::Size& frame) const {
    return tracking && valid && age_frames >= min_age_frames &&
           since_full_frames + 1 < full_every_frames && size == frame;
  }
  /// The centre's motion over the last frame (zero for a track one frame old) [px].
  cv::Point2d motion() const { return centre_px - previous_centre_px; }
  /// After a search (full or tracked) that found nothing to track.
  void lose(bool full) {
    count(full);
    valid = false;
    age_frames = 0;
  }
  /// After a search that found the target at `centre` in a frame of `frame` size.
  void keep(bool full, const cv::Point2d& centre, const cv::Size& frame) {
    count(full);
    // The motion is known only from two frames of the same track.
    previous_centre_px = valid ? centre_px : centre;
    centre_px = centre;
    size = frame;
    valid = true;
    ++age_frames;
  }

 private:
  void count(bool full) { since_full_frames = full ? 0 : since_full_frames + 1; }
};

/// One detect() step: `tracked()` (true when it found the target around the track), else
/// `forget()` and `full()`; `update(full)` after either. Returns what was done.
template <typename Tracked, typename Forget, typename Full, typename Update>
SearchKind searchWithTrack(bool may_track, Tracked&& tracked, Forget&& forget, Full&& full,
                           Update&& update) {
  SearchKind kind = SearchKind::kFullFrame;
  if (may_track) {
    if (tracked()) {
      update(false);
      return SearchKind::kTracked;
    }
    kind = SearchKind::kTrackLost;
    forget();  // wherever the full search finds the target, its motion is not known
  }
  full();
  update(true);
  return kind;
}

}  // namespace vision
}  // namespace deck_landing
