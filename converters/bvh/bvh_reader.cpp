#include "converters/bvh/bvh_reader.h"

#include "core/atomic_file.h"
#include "core/diagnostics.h"

#include <sys/stat.h>
#include <charconv>
#include <cmath>
#include <set>

namespace hanim::bvh {

namespace {

/// The largest magnitude of any number of a file: far beyond any capture, far below where sums
/// of offsets and products of rotations lose their meaning.
constexpr double kLargest = 1e9;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/// Walks the text keeping line and column; tokens are runs of non-space characters, with '{' and
/// '}' always tokens of their own.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& path) : text_(text), path_(path) {
    if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
  }

  [[noreturn]] void fail(Place at, const std::string& message, const char* rule = "bvh") const {
    throw InputError(path_, at.line, at.column, message, rule);
  }

  /// Skips spaces and line ends.
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) advance();
  }
  /// Skips spaces but not the line end; true when the line has more.
  bool skipBlanksOnLine() {
    while (pos_ < text_.size() && isSpace(text_[pos_]) && text_[pos_] != '\n') advance();
    return pos_ < text_.size() && text_[pos_] != '\n';
  }
  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }
  Place place() const { return {line_, column_}; }

  /// The next token (empty at the end of the text); `at` receives its place.
  std::string_view token(Place& at) {
    skipSpace();
    at = place();
    const size_t start = pos_;
    if (pos_ < text_.size() && (text_[pos_] == '{' || text_[pos_] == '}')) {
      advance();
      return text_.substr(start, 1);
    }
    while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') advance();
    return text_.substr(start, pos_ - start);
  }

  /// The rest of the line, without surrounding spaces and without a final '{' (left for the next
  /// token). The name of a joint may hold spaces and punctuation.
  std::string_view restOfLine(Place& at) {
    skipBlanksOnLine();
    at = place();
    size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '{') ++end;
    size_t last = end;
    while (last > pos_ && isSpace(text_[last - 1])) --last;
    const std::string_view r = text_.substr(pos_, last - pos_);
    while (pos_ < last) advance();
    return r;
  }

  void expect(std::string_view want, const char* what) {
    Place at;
    const std::string_view t = token(at);
    if (t != want)
      fail(at, "expected " + std::string(what) + ", found " +
                   (t.empty() ? "the end of the file" : "'" + std::string(t) + "'"));
  }

  double number(const char* what) {
    Place at;
    const std::string_view t = token(at);
    if (t.empty()) fail(at, std::string("expected ") + what + ", found the end of the file");
    return parseNumber(t, at, what);
  }

  double parseNumber(std::string_view t, Place at, const char* what) const {
    std::string_view digits = t;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(at, std::string(what) + " '" + std::string(t) + "' is beyond the range of numbers", "bvh.number");
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
        (digits[0] == '-' && digits.size() == 1))
      fail(at, "expected " + std::string(what) + ", found '" + std::string(t) + "'", "bvh.number");
    if (!std::isfinite(v))
      fail(at, std::string(what) + " '" + std::string(t) + "' is not a finite number", "bvh.number");
    if (std::abs(v) > kLargest)
      fail(at, std::string(what) + " '" + std::string(t) + "' is beyond +-1e9 (no capture measures that)",
           "bvh.number");
    return v;
  }

  /// Numbers until the end of the current line, appended to `out`; returns how many.
  /// (The motion's millions of numbers: no line end inside a line, so the column moves by the
  /// characters passed, without advance()'s test of each.)
  size_t numbersOnLine(std::vector<double>& out, size_t most, Place& first) {
    size_t n = 0;
    const char* const s = text_.data();
    const size_t size = text_.size();
    for (;;) {
      size_t p = pos_;
      while (p < size && s[p] != '\n' && isSpace(s[p])) ++p;
      column_ += int(p - pos_);
      pos_ = p;
      if (p >= size || s[p] == '\n') break;
      const Place at = place();
      if (n == 0) first = at;
      while (p < size && !isSpace(s[p])) ++p;
      column_ += int(p - pos_);
      const std::string_view word(s + pos_, p - pos_);
      pos_ = p;
      if (n < most) out.push_back(parseNumber(word, at, "a channel value"));
      ++n;
    }
    if (pos_ < size) advance();  // the line end
    return n;
  }

  /// True when only spaces remain.
  bool onlySpaceLeft() {
    skipSpace();
    return pos_ >= text_.size();
  }

 private:
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  std::string_view text_;
  const std::string& path_;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

bool channelOf(std::string_view t, Channel& c) {
  static const char* const names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i) {
    const std::string_view n = names[i];
    if (t.size() != n.size()) continue;
    bool same = true;
    for (size_t k = 0; k < n.size() && same; ++k)
      same = std::tolower(static_cast<unsigned char>(t[k])) == std::tolower(static_cast<unsigned char>(n[k]));
    if (same) {
      c = Channel(i);
      return true;
    }
  }
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path, const BvhLimits& limits) : in_(text, path), limits_(limits) {
    file_.path = path;
  }

  BvhFile run() {
    in_.expect("HIERARCHY", "HIERARCHY (the first word of a BVH file)");
    Place at;
    const std::string_view root = in_.token(at);
    if (root != "ROOT") in_.fail(at, "expected ROOT, found '" + std::string(root) + "'");
    joint(-1, at, 1);
    in_.expect("MOTION", "MOTION after the hierarchy");
    motion();
    return std::move(file_);
  }

 private:
  void joint(int parent, Place keyword, int depth) {
    if (depth > limits_.maxDepth)
      in_.fail(keyword, "joints nested deeper than " + std::to_string(limits_.maxDepth), "limit");
    if (int(file_.joints.size()) >= limits_.maxJoints)
      in_.fail(keyword, "more than " + std::to_string(limits_.maxJoints) + " joints", "limit");
    Place nameAt;
    const std::string name(in_.restOfLine(nameAt));
    if (name.empty()) in_.fail(nameAt, "a joint without a name");
    if (!names_.insert(name).second) in_.fail(nameAt, "the joint name '" + name + "' is used twice", "bvh.name");
    const int self = int(file_.joints.size());
    Joint j;
    j.name = name;
    j.parent = parent;
    j.place = keyword;
    file_.joints.push_back(j);
    in_.expect("{", "'{' after the joint's name");
    in_.expect("OFFSET", "OFFSET");
    glm::dvec3 offset;
    for (int a = 0; a < 3; ++a) offset[a] = in_.number("an OFFSET number");
    file_.joints[size_t(self)].offset = offset;
    Place at;
    std::string_view t = in_.token(at);
    if (t == "CHANNELS") {
      Place countAt;
      const std::string_view count = in_.token(countAt);
      const double n = in_.parseNumber(count, countAt, "a channel count");
      if (n != 0 && n != 3 && n != 6)
        in_.fail(countAt, "CHANNELS " + std::string(count) + ": a joint has 0, 3 or 6 channels", "bvh.channels");
      std::vector<Channel> channels;
      bool seen[6] = {};
      for (int k = 0; k < int(n); ++k) {
        Place chAt;
        const std::string_view name = in_.token(chAt);
        Channel c;
        if (!channelOf(name, c))
          in_.fail(chAt,
                   "'" + std::string(name) + "' is not a channel (Xposition Yposition Zposition Xrotation Yrotation " +
                       "Zrotation); CHANNELS said " + std::string(count),
                   "bvh.channels");
        if (seen[int(c)]) in_.fail(chAt, "the channel " + std::string(name) + " is listed twice", "bvh.channels");
        seen[int(c)] = true;
        channels.push_back(c);
      }
      int rotations = 0;
      for (Channel c : channels) rotations += isRotation(c);
      if (channels.size() == 6 && rotations != 3)
        in_.fail(countAt, "6 channels are three positions and three rotations", "bvh.channels");
      if (channels.size() == 3 && rotations != 3 && rotations != 0)
        in_.fail(countAt, "3 channels are three rotations or three positions", "bvh.channels");
      Joint& self_ = file_.joints[size_t(self)];
      self_.channels = std::move(channels);
      self_.firstChannel = file_.channelCount;
      file_.channelCount += int(self_.channels.size());
      t = in_.token(at);
    }
    for (;; t = in_.token(at)) {
      if (t == "}") return;
      if (t == "JOINT") {
        joint(self, at, depth + 1);
      } else if (t == "End") {
        Place siteAt;
        const std::string_view site = in_.token(siteAt);
        if (site != "Site") in_.fail(siteAt, "expected 'Site' after 'End'");
        in_.expect("{", "'{' after End Site");
        in_.expect("OFFSET", "OFFSET");
        EndSite e;
        e.joint = self;
        e.place = at;
        for (int a = 0; a < 3; ++a) e.offset[a] = in_.number("an OFFSET number");
        in_.expect("}", "'}' closing the End Site");
        file_.endSites.push_back(e);
      } else if (t.empty()) {
        in_.fail(at, "the file ends inside joint '" + file_.joints[size_t(self)].name + "' (a '}' is missing)");
      } else {
        in_.fail(at, "expected JOINT, End Site or '}' in joint '" + file_.joints[size_t(self)].name + "', found '" +
                         std::string(t) + "'");
      }
    }
  }

  void motion() {
    Place at;
    std::string_view t = in_.token(at);
    file_.framesPlace = at;
    std::string_view count;
    Place countAt = at;
    if (t == "Frames:") {
      count = in_.token(countAt);
    } else if (t.rfind("Frames:", 0) == 0) {
      count = t.substr(7);
      countAt.column += 7;
    } else {
      in_.fail(at, "expected 'Frames:' after MOTION, found " +
                       (t.empty() ? std::string("the end of the file") : "'" + std::string(t) + "'"));
    }
    const double frames = in_.parseNumber(count, countAt, "a frame count");
    if (frames < 0 || frames != std::floor(frames))
      in_.fail(countAt, "the frame count '" + std::string(count) + "' is not a whole number", "bvh.frames");
    if (frames > limits_.maxFrames)
      in_.fail(countAt, "Frames: " + std::string(count) + " is over the limit of " + std::to_string(limits_.maxFrames),
               "limit");
    const uint64_t values = uint64_t(frames) * uint64_t(file_.channelCount);
    if (values > limits_.maxValues)
      in_.fail(countAt,
               "Frames: " + std::string(count) + " of " + std::to_string(file_.channelCount) + " channels is " +
                   std::to_string(values) + " values, over the limit of " + std::to_string(limits_.maxValues),
               "limit");
    file_.frames = int(frames);
    Place timeAt;
    in_.expect("Frame", "'Frame Time:'");
    t = in_.token(timeAt);
    if (t != "Time:") in_.fail(timeAt, "expected 'Frame Time:', found 'Frame " + std::string(t) + "'");
    Place valueAt;
    const std::string_view ft = in_.token(valueAt);
    file_.frameTime = in_.parseNumber(ft, valueAt, "a frame time");
    if (!(file_.frameTime > 0.0))
      in_.fail(valueAt, "the frame time '" + std::string(ft) + "' is not a positive number of seconds", "bvh.frames");
    in_.skipBlanksOnLine();
    if (in_.skipBlanksOnLine()) in_.fail(in_.place(), "the line 'Frame Time:' holds more than the frame time", "bvh");
    const size_t channels = size_t(file_.channelCount);
    file_.values.reserve(size_t(values));
    Place lastRow = valueAt;
    int rows = 0;
    std::vector<double>& out = file_.values;
    if (channels == 0) {
      if (!in_.onlySpaceLeft())
        in_.fail(in_.place(), "values in the motion of a hierarchy without channels", "bvh.frames");
      return;
    }
    while (!in_.onlySpaceLeft()) {
      Place first = in_.place();
      const size_t room = rows < file_.frames ? channels : 0;
      const size_t n = in_.numbersOnLine(out, room, first);
      if (n == 0) continue;
      if (rows >= file_.frames)
        in_.fail(first,
                 "Frames: says " + std::to_string(file_.frames) + " but the data holds more rows (this is row " +
                     std::to_string(rows + 1) + ")",
                 "bvh.frames");
      if (n != channels)
        in_.fail(first,
                 "frame " + std::to_string(rows + 1) + " holds " + std::to_string(n) + " values; the hierarchy has " +
                     std::to_string(channels) + " channels",
                 "bvh.frames");
      lastRow = first;
      ++rows;
    }
    if (rows != file_.frames)
      in_.fail(file_.framesPlace,
               "Frames: says " + std::to_string(file_.frames) + " but the data holds " + std::to_string(rows) +
                   " rows (the file is truncated after line " + std::to_string(lastRow.line) + ")",
               "bvh.frames");
  }

  Cursor in_;
  const BvhLimits& limits_;
  BvhFile file_;
  std::set<std::string> names_;
};

}  // namespace

BvhFile parseBvh(std::string_view text, const std::string& path, const BvhLimits& limits) {
  if (text.size() > limits.maxBytes)
    throw InputError(path, 0, 0, "the file is over the limit of " + std::to_string(limits.maxBytes) + " bytes",
                     "limit");
  return Parser(text, path, limits).run();
}

BvhFile readBvhFile(const std::string& path, const BvhLimits& limits) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError(path, 0, 0, "cannot read the file", "io");
  if (uint64_t(st.st_size) > limits.maxBytes)
    throw InputError(path, 0, 0, "the file is over the limit of " + std::to_string(limits.maxBytes) + " bytes",
                     "limit");
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what(), "io");
  }
  return parseBvh(text, path, limits);
}

}  // namespace hanim::bvh
