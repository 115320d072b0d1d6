#include "sim/human/bvh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/lib/json_fields.hpp"

namespace dz::sim {

int BvhClip::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return int(i);
  return -1;
}

namespace {

// Whitespace tokenizer that knows the line of each token (for the error messages).
class Tokens {
 public:
  Tokens(std::istream& in, std::string source) : in_(in), src_(std::move(source)) {}
  bool next(std::string& tok) {
    while (!(line_ss_ >> tok)) {
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_no_;
      line_ss_.clear();
      line_ss_.str(line);
    }
    return true;
  }
  std::string expect_any(const char* what) {
    std::string t;
    if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
    return t;
  }
  void expect(const std::string& word) {
    const std::string t = expect_any(word.c_str());
    if (t != word) fail("expected '" + word + "', got '" + t + "'");
  }
  double number(const char* what) {
    const std::string t = expect_any(what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
      fail(std::string("expected a finite number (") + what + "), got '" + t + "'");
    return v;
  }
  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError("", src_ + ":" + std::to_string(line_no_) + ": " + msg);
  }
  // Remaining numbers of the current line (MOTION rows are one frame per line).
  bool read_line(std::vector<double>& vals) {
    std::string line;
    for (;;) {
      if (!std::getline(in_, line)) return false;
      ++line_no_;
      if (line.find_first_not_of(" \t\r") != std::string::npos) break;
    }
    vals.clear();
    std::istringstream ss(line);
    std::string t;
    while (ss >> t) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
        fail("expected a finite channel value, got '" + t + "'");
      vals.push_back(v);
    }
    return true;
  }

 private:
  std::istream& in_;
  std::string src_;
  std::istringstream line_ss_;
  int line_no_{0};
};

BvhChannel parse_channel(Tokens& tk) {
  const std::string c = tk.expect_any("a channel name");
  if (c == "Xposition") return BvhChannel::Xposition;
  if (c == "Yposition") return BvhChannel::Yposition;
  if (c == "Zposition") return BvhChannel::Zposition;
  if (c == "Xrotation") return BvhChannel::Xrotation;
  if (c == "Yrotation") return BvhChannel::Yrotation;
  if (c == "Zrotation") return BvhChannel::Zrotation;
  tk.fail("unknown channel '" + c + "'");
}

constexpr int kMaxDepth = 256;  // nesting bound of the hierarchy

// Parses "{ OFFSET ... [CHANNELS ...] (JOINT ...| End Site ...)* }" of joint `self`.
void parse_joint_body(Tokens& tk, BvhClip& clip, int self, int depth) {
  if (depth > kMaxDepth) tk.fail("hierarchy nested deeper than 256");
  tk.expect("{");
  tk.expect("OFFSET");
  Vec3<double> off;
  for (int i = 0; i < 3; ++i) off[i] = tk.number("OFFSET");
  clip.joints[std::size_t(self)].offset = off;
  if (clip.joints[std::size_t(self)].end_site) {
    tk.expect("}");
    return;
  }
  tk.expect("CHANNELS");
  const double nc = tk.number("channel count");
  if (!(nc >= 0 && nc <= 6 && nc == std::floor(nc))) tk.fail("channel count must be 0..6");
  clip.joints[std::size_t(self)].first_channel = clip.n_channels;
  for (int i = 0; i < int(nc); ++i) clip.joints[std::size_t(self)].channels.push_back(parse_channel(tk));
  clip.n_channels += std::size_t(nc);
  for (;;) {
    const std::string t = tk.expect_any("JOINT, End or }");
    if (t == "}") return;
    BvhJoint j;
    j.parent = self;
    if (t == "JOINT") {
      j.name = tk.expect_any("a joint name");
    } else if (t == "End") {
      tk.expect("Site");
      j.name = clip.joints[std::size_t(self)].name + "_End";
      j.end_site = true;
    } else {
      tk.fail("expected JOINT, End Site or }, got '" + t + "'");
    }
    clip.joints.push_back(j);
    parse_joint_body(tk, clip, int(clip.joints.size() - 1), depth + 1);
  }
}

}  // namespace

BvhClip parse_bvh(std::istream& in, const std::string& source_name) {
  Tokens tk(in, source_name);
  BvhClip clip;
  tk.expect("HIERARCHY");
  tk.expect("ROOT");
  BvhJoint root;
  root.name = tk.expect_any("the root name");
  clip.joints.push_back(root);
  parse_joint_body(tk, clip, 0, 0);
  tk.expect("MOTION");
  tk.expect("Frames:");
  const double nf = tk.number("frame count");
  if (!(nf >= 1 && nf == std::floor(nf) && nf < 1e8)) tk.fail("frame count must be >= 1");
  tk.expect("Frame");
  tk.expect("Time:");
  clip.frame_time = tk.number("frame time");
  if (!(clip.frame_time > 0)) tk.fail("frame time must be > 0");
  std::vector<double> vals;
  for (std::size_t f = 0; f < std::size_t(nf); ++f) {
    if (!tk.read_line(vals)) tk.fail("file ends after " + std::to_string(f) + " of " +
                                     std::to_string(std::size_t(nf)) + " frames");
    if (vals.size() != clip.n_channels)
      tk.fail("frame " + std::to_string(f) + " has " + std::to_string(vals.size()) +
              " values, the hierarchy has " + std::to_string(clip.n_channels) + " channels");
    clip.frames.push_back(vals);
  }
  return clip;
}

BvhClip load_bvh(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("", "cannot open BVH file '" + path + "'");
  return parse_bvh(f, path);
}

std::vector<Vec3<double>> bvh_positions(const BvhClip& clip, const std::vector<double>& frame) {
  const std::size_t n = clip.joints.size();
  std::vector<Eigen::Matrix3d> R(n);
  std::vector<Vec3<double>> p(n);
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (std::size_t i = 0; i < n; ++i) {
    const BvhJoint& j = clip.joints[i];
    Vec3<double> t = j.offset;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const double v = frame.at(j.first_channel + c);
      switch (j.channels[c]) {
        case BvhChannel::Xposition: t.x() += v; break;
        case BvhChannel::Yposition: t.y() += v; break;
        case BvhChannel::Zposition: t.z() += v; break;
        case BvhChannel::Xrotation: r = r * Eigen::AngleAxisd(v * kDeg, Eigen::Vector3d::UnitX()); break;
        case BvhChannel::Yrotation: r = r * Eigen::AngleAxisd(v * kDeg, Eigen::Vector3d::UnitY()); break;
        case BvhChannel::Zrotation: r = r * Eigen::AngleAxisd(v * kDeg, Eigen::Vector3d::UnitZ()); break;
      }
    }
    if (j.parent < 0) {
      R[i] = r;
      p[i] = t;
    } else {
      const std::size_t q = std::size_t(j.parent);
      p[i] = p[q] + R[q] * t;
      R[i] = R[q] * r;
    }
  }
  return p;
}

}  // namespace dz::sim
