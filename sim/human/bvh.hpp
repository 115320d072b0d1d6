// BVH motion-capture loader (Biovision Hierarchy: HIERARCHY with ROOT/JOINT/End Site, OFFSET,
// CHANNELS; MOTION with Frames, Frame Time and one line of channel values per frame). Any BVH:
// every joint has its own channel list and Euler order. Forward kinematics follows the format:
// a joint's frame in its parent's is  Translate(OFFSET + position channels) * R_c1 * R_c2 * R_c3
// with the rotation channels composed in the order they are listed (degrees). Positions are in
// the file's units and axes (the CMU clip: metres, Y up); placement in the cell: skeleton.hpp.
#pragma once
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "safety/core/vec.hpp"

namespace dz::sim {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhJoint {
  std::string name;          // "Name_End" for an End Site of joint Name
  int parent{-1};            // index into BvhClip::joints, -1 for the root
  Vec3<double> offset = Vec3<double>::Zero();
  std::vector<BvhChannel> channels;  // empty for an End Site
  std::size_t first_channel{0};      // index of its first value in a frame line
  bool end_site{false};
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // parents before children (file order)
  std::size_t n_channels{0};
  double frame_time{0};          // s
  std::vector<std::vector<double>> frames;  // frames[f][channel]
  int find(const std::string& name) const;  // joint index or -1
  double duration() const { return frame_time * double(frames.size()); }
};

// Parse a BVH text. Throws dz::sim::InputError (sim/lib/json_fields.hpp) with the line number on
// malformed input: unknown keyword or channel, unbalanced braces, wrong value count, no frames,
// non-positive frame time, non-finite values.
BvhClip parse_bvh(std::istream& in, const std::string& source_name);
BvhClip load_bvh(const std::string& path);

// World positions (file axes) of every joint (End Sites included) for channel values `frame`.
std::vector<Vec3<double>> bvh_positions(const BvhClip& clip, const std::vector<double>& frame);

}  // namespace dz::sim
