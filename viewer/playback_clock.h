// The viewer's playback time: speed, pause, direction, restart, frame steps, fragment looping.
// Pure logic with no VTK, so the keys' effects are testable exactly (R11.2, R11.3).
#pragma once

namespace hanim::viewer {

class PlaybackClock {
 public:
  /// Factor by which B multiplies and V divides the speed.
  static constexpr double kSpeedStep = 1.25;
  /// Speed is kept within [1/kSpeedLimit, kSpeedLimit] (64x either way).
  static constexpr double kSpeedLimit = 64.0;

  /// `length` seconds (> 0; smaller values count as a tiny positive length).
  explicit PlaybackClock(double length = 1.0);

  /// Changes the animation's length (after a reload) and keeps the current time, clamped into the
  /// new play range.
  void setLength(double length);
  double length() const { return length_; }

  /// Plays only [from, to] (seconds; looping). Values are clamped to [0, length]; from >= to means
  /// the whole animation. Time jumps into the range when outside it.
  void setRange(double from, double to);
  double from() const;
  double to() const;

  /// Advances by `wallSeconds` of real time (ignored when paused or <= 0): time moves by
  /// speed * wallSeconds, forwards or backwards, and wraps within [from, to) — past the end it
  /// continues from `from`, before the start from `to`.
  void advance(double wallSeconds);

  double time() const { return time_; }
  /// Sets the time (clamped into [from, to]); the seek of the timeline strip.
  void seek(double t);

  void faster() { setSpeed(speed_ * kSpeedStep); }  ///< key B
  void slower() { setSpeed(speed_ / kSpeedStep); }  ///< key V
  void setSpeed(double s);                          ///< clamped to [1/64, 64]; non-finite or <= 0 ignored
  double speed() const { return speed_; }

  void togglePause() { paused_ = !paused_; }  ///< key P
  void setPaused(bool p) { paused_ = p; }
  bool paused() const { return paused_; }

  void toggleDirection() { backwards_ = !backwards_; }  ///< key R
  bool backwards() const { return backwards_; }

  /// Key Space: back to the start of the play range (`from`, 0 by default), direction kept.
  void restart() { time_ = from(); }

  /// Keys , and .: one frame of `frameSeconds` (the viewer's 1/30 s by default) back (-1) or
  /// forward (+1), only when paused (returns false and does nothing while playing). Wraps like
  /// advance().
  bool step(int frames, double frameSeconds);

 private:
  double wrap(double t) const;
  double length_;
  double from_ = 0.0, to_ = -1.0;  // to_ < from_: whole animation
  double time_ = 0.0;
  double speed_ = 1.0;
  bool paused_ = false;
  bool backwards_ = false;
};

}  // namespace hanim::viewer
