#include "sim/emu/vision_model.hpp"

#include <cmath>

#include "firmware/protocol/quantize.hpp"

namespace dz::emu {
namespace {
sim::PerceptionConfig camera_config(double latency) {
  sim::PerceptionConfig pc;
  pc.rate_hz = 30.0;
  pc.latency = latency;
  return pc;
}
}  // namespace

VisionEmu::VisionEmu(const sim::DemoScenario& d, const FaultPlan& faults, unsigned cell, std::uint64_t start_us,
                     double latency, PduPort& link)
    : d_(d),
      faults_(faults),
      camera_(*d.track, camera_config(latency)),
      tx_{static_cast<std::uint16_t>(0x0300 + cell), static_cast<std::uint16_t>((start_us ^ (start_us >> 18)) % 0xFFFE + 1), 1},
      sender_(link, faults, static_cast<std::uint16_t>(0x0300 + (cell % 255) + 1),
              static_cast<std::uint16_t>(0x0100 + cell)),
      frame_(std::make_unique<proto::HumanFramePdu>()) {}

bool VisionEmu::period(double t, std::uint64_t now) {
  const sim::PerceivedHuman& ph = camera_.at(t < 0 ? 0 : t);
  if (t >= 0 && ph.valid && ph.frame != last_frame_) {
    last_frame_ = ph.frame;
    const bool blind = faults_.active(FaultKind::Blind, t) != nullptr;
    const bool stale = faults_.active(FaultKind::Stale, t) != nullptr;
    double capture = ph.capture_time;
    std::vector<sim::Capsule> caps = d_.geometry->capsules(ph.joints);
    if (stale) {  // the sensor repeats its last picture; the latency says how old it is
      if (stale_capture_ < 0) {
        stale_capture_ = capture;
        stale_caps_ = caps;
      }
      capture = stale_capture_;
      caps = stale_caps_;
    } else {
      stale_capture_ = -1;
    }
    proto::HumanFramePdu& frame = *frame_;
    frame = proto::HumanFramePdu{};
    frame.latency_us = static_cast<std::uint32_t>(std::ceil((t - capture) * 1e6));
    frame.sensor_status = blind ? proto::SensorStatus::Blind : proto::SensorStatus::Ok;
    if (!blind) {
      for (std::size_t k = 0; k < caps.size(); ++k) {
        const double pts[2][3] = {{caps[k].a[0], caps[k].a[1], caps[k].a[2]},
                                  {caps[k].b[0], caps[k].b[1], caps[k].b[2]}};
        if (proto::add_shape<double>(frame, proto::ShapeKind::Capsule, 1, static_cast<std::uint8_t>(k), pts, 2,
                                     caps[k].r) != proto::Reject::None)
          return false;
      }
    }
    sender_.send(t, now, tx_.next(static_cast<std::uint32_t>(now)),
                 [&frame](const proto::Header& h, std::uint8_t* b, std::size_t cap) {
                   return proto::encode_pdu(h, frame, b, cap);
                 });
    ++frames_;
  }
  sender_.pump(now);
  return true;
}

}  // namespace dz::emu
