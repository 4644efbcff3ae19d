// A BVH (Biovision Hierarchy) motion capture file as written: the HIERARCHY (joints with their
// OFFSET, CHANNELS and End Sites) and the MOTION (frame count, frame time, one row of channel
// values per frame). Read by readBvh (bvh_reader.h); nothing is interpreted here (no units, no
// up axis, no names): docs/bvh2hanim.md.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::bvh {

/// One channel of a joint, as named in its CHANNELS list.
enum class Channel : uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

/// The axis of a channel: 0 = X, 1 = Y, 2 = Z.
inline int channelAxis(Channel c) { return int(c) % 3; }
inline bool isRotation(Channel c) { return c >= Channel::Xrotation; }

struct Place {
  int line = 0, column = 0;  ///< 1-based
};

struct Joint {
  std::string name;               ///< as written ("mixamorig:Hips", "LeftShoulder")
  int parent = -1;                ///< index into BvhFile::joints; -1 = the ROOT; parents come before children
  glm::dvec3 offset{0.0};         ///< OFFSET: from the parent's origin, in the parent's frame, file units
  std::vector<Channel> channels;  ///< 0, 3 or 6, in the order written
  int firstChannel = 0;           ///< index of its first value in a frame's row
  Place place;                    ///< of its ROOT/JOINT keyword
};

struct EndSite {
  int joint = 0;           ///< the joint it ends
  glm::dvec3 offset{0.0};  ///< from that joint's origin, in its frame, file units
  Place place;             ///< of its "End" keyword
};

struct BvhFile {
  std::string path;           ///< as given (diagnostics name it)
  std::vector<Joint> joints;  ///< depth first, as written; joints[0] is the ROOT
  std::vector<EndSite> endSites;
  int channelCount = 0;        ///< values per frame: the sum of every joint's channels
  int frames = 0;              ///< Frames: (equal to the rows in `values`)
  double frameTime = 0.0;      ///< Frame Time:, seconds, > 0
  std::vector<double> values;  ///< frames * channelCount values, row after row; rotations in degrees
  Place framesPlace;           ///< of the "Frames:" keyword

  double value(int frame, int channel) const { return values[size_t(frame) * size_t(channelCount) + size_t(channel)]; }
};

}  // namespace hanim::bvh
