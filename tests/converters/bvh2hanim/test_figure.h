// A hand-made BVH figure for the bvh2hanim tests: a Biovision-named humanoid 175 units (cm) tall,
// Y-up, facing +Z with its left at +X, every joint with the rotation channel order `orders[i % 6]`
// starting at `firstOrder`, and a few frames of motion worked out from sines.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace hanim::test {

struct TestFigureOptions {
  int firstOrder = 0;  ///< index into the six rotation orders (XYZ XZY YXZ YZX ZXY ZYX)
  int frames = 5;
  double frameTime = 1.0 / 30.0;
  bool chestPositions = false;  ///< Chest with 6 channels (positions in Z Y X order)
  bool crlf = false;            ///< CRLF line ends
  bool tabs = true;             ///< tab indentation (spaces otherwise)
  double amplitude = 35.0;      ///< degrees
};

inline std::string testFigureBvh(const TestFigureOptions& o) {
  static const char* const orders[6][3] = {{"X", "Y", "Z"}, {"X", "Z", "Y"}, {"Y", "X", "Z"},
                                           {"Y", "Z", "X"}, {"Z", "X", "Y"}, {"Z", "Y", "X"}};
  struct J {
    const char* name;
    int depth;
    double x, y, z;
    bool site;
    double sx, sy, sz;
  };
  const std::vector<J> joints = {
      {"Hips", 0, 0, 0, 0, false, 0, 0, 0},          {"Chest", 1, 0, 10, 0, false, 0, 0, 0},
      {"Neck", 2, 0, 40, 0, false, 0, 0, 0},         {"Head", 3, 0, 12, 0, true, 0, 18, 0},
      {"LeftCollar", 2, 5, 35, 0, false, 0, 0, 0},   {"LeftShoulder", 3, 12, 0, 0, false, 0, 0, 0},
      {"LeftElbow", 4, 28, 0, 0, false, 0, 0, 0},    {"LeftWrist", 5, 25, 0, 0, true, 15, 0, 0},
      {"RightCollar", 2, -5, 35, 0, false, 0, 0, 0}, {"RightShoulder", 3, -12, 0, 0, false, 0, 0, 0},
      {"RightElbow", 4, -28, 0, 0, false, 0, 0, 0},  {"RightWrist", 5, -25, 0, 0, true, -15, 0, 0},
      {"LeftHip", 1, 9, -5, 0, false, 0, 0, 0},      {"LeftKnee", 2, 0, -42, 0, false, 0, 0, 0},
      {"LeftAnkle", 3, 0, -40, 0, true, 0, -8, 12},  {"RightHip", 1, -9, -5, 0, false, 0, 0, 0},
      {"RightKnee", 2, 0, -42, 0, false, 0, 0, 0},   {"RightAnkle", 3, 0, -40, 0, true, 0, -8, 12},
  };
  const std::string nl = o.crlf ? "\r\n" : "\n";
  auto indent = [&](int d) { return o.tabs ? std::string(size_t(d), '\t') : std::string(size_t(2 * d), ' '); };
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6f", v);
    return std::string(b);
  };
  std::string t = "HIERARCHY" + nl;
  std::vector<int> open;
  int channels = 0;
  std::vector<std::vector<std::string>> jointChannels;
  for (size_t i = 0; i < joints.size(); ++i) {
    const J& j = joints[i];
    while (!open.empty() && open.back() >= j.depth) {
      t += indent(open.back()) + "}" + nl;
      open.pop_back();
    }
    t += indent(j.depth) + (j.depth == 0 ? "ROOT " : "JOINT ") + j.name + nl + indent(j.depth) + "{" + nl;
    t += indent(j.depth + 1) + "OFFSET " + num(j.x) + " " + num(j.y) + " " + num(j.z) + nl;
    std::vector<std::string> ch;
    if (j.depth == 0) ch = {"Xposition", "Yposition", "Zposition"};
    if (o.chestPositions && std::string(j.name) == "Chest") ch = {"Zposition", "Yposition", "Xposition"};
    const int order = (o.firstOrder + int(i)) % 6;
    for (int a = 0; a < 3; ++a) ch.push_back(std::string(orders[order][a]) + "rotation");
    t += indent(j.depth + 1) + "CHANNELS " + std::to_string(ch.size());
    for (const std::string& c : ch) t += " " + c;
    t += nl;
    channels += int(ch.size());
    jointChannels.push_back(ch);
    if (j.site)
      t += indent(j.depth + 1) + "End Site" + nl + indent(j.depth + 1) + "{" + nl + indent(j.depth + 2) + "OFFSET " +
           num(j.sx) + " " + num(j.sy) + " " + num(j.sz) + nl + indent(j.depth + 1) + "}" + nl;
    open.push_back(j.depth);
  }
  while (!open.empty()) {
    t += indent(open.back()) + "}" + nl;
    open.pop_back();
  }
  t += "MOTION" + nl + "Frames: " + std::to_string(o.frames) + nl + "Frame Time: " + num(o.frameTime) + nl;
  for (int k = 0; k < o.frames; ++k) {
    std::string row;
    for (size_t i = 0; i < jointChannels.size(); ++i)
      for (size_t c = 0; c < jointChannels[i].size(); ++c) {
        const std::string& name = jointChannels[i][c];
        const int axis = name[0] - 'X';
        double v;
        if (name.find("position") != std::string::npos)
          v = i == 0 ? (axis == 1 ? 95.0 + 3.0 * std::sin(k) : 4.0 * k + axis)
                     : (axis == 1 ? 10.0 + std::sin(0.5 * k) : 0.5 * std::cos(k + axis));
        else
          v = o.amplitude * std::sin(0.7 * double(i) + 1.3 * k + 2.1 * axis);
        row += (row.empty() ? "" : " ") + num(v);
      }
    t += row + nl;
  }
  (void)channels;
  return t;
}

}  // namespace hanim::test
