#include "viewer/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace hanim::viewer {

namespace {
constexpr double kMinLength = 1e-6;
}

PlaybackClock::PlaybackClock(double length) : length_(std::max(length, kMinLength)) {}

void PlaybackClock::setLength(double length) {
  length_ = std::isfinite(length) ? std::max(length, kMinLength) : kMinLength;
  time_ = std::clamp(time_, from(), to());
}

void PlaybackClock::setRange(double from, double to) {
  from_ = std::isfinite(from) ? from : 0.0;
  to_ = std::isfinite(to) ? to : -1.0;
  time_ = std::clamp(time_, this->from(), this->to());
}

double PlaybackClock::from() const {
  const double f = std::clamp(from_, 0.0, length_);
  const double t = std::clamp(to_, 0.0, length_);
  return f < t ? f : 0.0;
}

double PlaybackClock::to() const {
  const double f = std::clamp(from_, 0.0, length_);
  const double t = std::clamp(to_, 0.0, length_);
  return f < t ? t : length_;
}

double PlaybackClock::wrap(double t) const {
  const double a = from(), b = to(), span = b - a;
  if (t >= a && t < b) return t;
  // fmod keeps big jumps (a fast speed after a long frame) exact to within the span
  double r = std::fmod(t - a, span);
  if (r < 0.0) r += span;
  return a + r;
}

void PlaybackClock::advance(double wallSeconds) {
  if (paused_ || !(wallSeconds > 0.0)) return;
  time_ = wrap(time_ + (backwards_ ? -1.0 : 1.0) * speed_ * wallSeconds);
}

void PlaybackClock::seek(double t) {
  if (std::isfinite(t)) time_ = std::clamp(t, from(), to());
}

void PlaybackClock::setSpeed(double s) {
  if (!std::isfinite(s) || s <= 0.0) return;
  speed_ = std::clamp(s, 1.0 / kSpeedLimit, kSpeedLimit);
}

bool PlaybackClock::step(int frames, double frameSeconds) {
  if (!paused_) return false;
  time_ = wrap(time_ + frames * frameSeconds);
  return true;
}

}  // namespace hanim::viewer
