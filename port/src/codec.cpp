// Field-by-field little-endian encoding of the FRI 1.0 datagrams.
#include "incontact/port/codec.hpp"

#include <array>
#include <cmath>
#include <cstring>

namespace incontact::port::fri {
namespace {

class Writer {
 public:
  Writer(std::uint8_t* out, std::size_t at) : out_(out), at_(at) {}
  void u16(std::uint16_t v) {
    out_[at_] = static_cast<std::uint8_t>(v & 0xFFu);
    out_[at_ + 1] = static_cast<std::uint8_t>(v >> 8);
    at_ += 2;
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_[at_ + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
    at_ += 4;
  }
  void i32(std::int32_t v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void f32(float v) {
    static_assert(sizeof(float) == 4, "IEEE-754 binary32");
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  template <std::size_t N>
  void f32(const std::array<float, N>& values) {
    for (float v : values) f32(v);
  }
  std::size_t at() const { return at_; }

 private:
  std::uint8_t* out_;
  std::size_t at_;
};

class Reader {
 public:
  Reader(const std::uint8_t* in, std::size_t at) : in_(in), at_(at) {}
  std::uint16_t u16() {
    const auto v = static_cast<std::uint16_t>(in_[at_] | (in_[at_ + 1] << 8));
    at_ += 2;
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in_[at_ + static_cast<std::size_t>(i)]) << (8 * i);
    at_ += 4;
    return v;
  }
  std::int32_t i32() {
    const std::uint32_t bits = u32();
    std::int32_t v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  float f32() {
    const std::size_t at = at_;
    const std::uint32_t bits = u32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) {
      if (non_finite_ == 0) first_non_finite_ = static_cast<std::uint16_t>(at);
      ++non_finite_;
    }
    return v;
  }
  template <std::size_t N>
  void f32(std::array<float, N>& values) {
    for (float& v : values) v = f32();
  }
  std::size_t at() const { return at_; }
  std::uint16_t non_finite() const { return non_finite_; }
  std::uint16_t first_non_finite() const { return first_non_finite_; }

 private:
  const std::uint8_t* in_;
  std::size_t at_;
  std::uint16_t non_finite_ = 0;
  std::uint16_t first_non_finite_ = 0;
};

void write_header(Writer& w, const Header& h, std::size_t size, std::uint16_t id) {
  w.u16(h.send_seq);
  w.u16(h.refl_seq);
  w.u16(static_cast<std::uint16_t>(size));
  w.u16(id);
}

void write_krl(Writer& w, const KrlData& k) {
  w.f32(k.real);
  for (std::int32_t v : k.integer) w.i32(v);
  w.u16(k.boolean);
  w.u16(k.fill);
}

Header read_header(Reader& r) {
  Header h;
  h.send_seq = r.u16();
  h.refl_seq = r.u16();
  h.packet_size = r.u16();
  h.datagram_id = r.u16();
  return h;
}

KrlData read_krl(Reader& r) {
  KrlData k;
  r.f32(k.real);
  for (std::int32_t& v : k.integer) v = r.i32();
  k.boolean = r.u16();
  k.fill = r.u16();
  return k;
}

// Size, packetSize and id checks shared by both directions.
DecodeResult check_header(const std::uint8_t* in, std::size_t size, std::size_t expected_size,
                          std::uint16_t expected_id, Header& head) {
  DecodeResult result;
  if (in == nullptr || size != expected_size) {
    result.status = DecodeStatus::wrong_size;
    return result;
  }
  Reader r(in, layout::head);
  head = read_header(r);
  if (head.packet_size != expected_size) result.status = DecodeStatus::wrong_packet_size;
  else if (head.datagram_id != expected_id) result.status = DecodeStatus::wrong_id;
  return result;
}

DecodeResult finish(const Reader& r, DecodeResult result) {
  if (r.non_finite() > 0) {
    result.status = DecodeStatus::non_finite;
    result.non_finite_count = r.non_finite();
    result.first_non_finite_at = r.first_non_finite();
  }
  return result;
}

}  // namespace

const char* to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::ok: return "ok";
    case DecodeStatus::wrong_size: return "wrong datagram size";
    case DecodeStatus::wrong_packet_size: return "wrong packetSize";
    case DecodeStatus::wrong_id: return "wrong datagramId";
    case DecodeStatus::non_finite: return "non-finite float";
  }
  return "unknown";
}

std::size_t encode(const MsrDatagram& m, std::uint8_t* out, std::size_t capacity) {
  if (out == nullptr || capacity < kMsrSize) return 0;
  Writer w(out, layout::head);
  write_header(w, m.head, kMsrSize, kMsrId);
  write_krl(w, m.krl);
  // Interface state @140
  w.f32(m.intf.timestamp);
  w.u16(static_cast<std::uint16_t>(m.intf.state));
  w.u16(static_cast<std::uint16_t>(m.intf.quality));
  w.f32(m.intf.desired_msr_sample_time);
  w.f32(m.intf.desired_cmd_sample_time);
  w.f32(m.intf.safety_limits);
  w.f32(m.intf.stat.answer_rate);
  w.f32(m.intf.stat.latency);
  w.f32(m.intf.stat.jitter);
  w.f32(m.intf.stat.miss_rate);
  w.u32(m.intf.stat.miss_counter);
  // Robot state @180
  w.u16(m.robot.power);
  w.u16(static_cast<std::uint16_t>(m.robot.control));
  w.u16(m.robot.error);
  w.u16(m.robot.warning);
  w.f32(m.robot.temperature);
  // Robot data @216
  const RobotData& d = m.data;
  w.f32(d.msr_jnt_pos);
  w.f32(d.msr_cart_pos);
  w.f32(d.cmd_jnt_pos);
  w.f32(d.cmd_jnt_pos_fri_offset);
  w.f32(d.cmd_cart_pos);
  w.f32(d.cmd_cart_pos_fri_offset);
  w.f32(d.msr_jnt_trq);
  w.f32(d.est_ext_jnt_trq);
  w.f32(d.est_ext_tcp_ft);
  w.f32(d.jacobian);
  w.f32(d.mass_matrix);
  w.f32(d.gravity);
  return w.at() == kMsrSize ? kMsrSize : 0;
}

std::size_t encode(const CmdDatagram& c, std::uint8_t* out, std::size_t capacity) {
  if (out == nullptr || capacity < kCmdSize) return 0;
  Writer w(out, layout::head);
  write_header(w, c.head, kCmdSize, kCmdId);
  write_krl(w, c.krl);
  const CommandData& d = c.cmd;
  w.u32(d.cmd_flags);
  w.f32(d.jnt_pos);
  w.f32(d.cart_pos);
  w.f32(d.add_jnt_trq);
  w.f32(d.add_tcp_ft);
  w.f32(d.jnt_stiffness);
  w.f32(d.jnt_damping);
  w.f32(d.cart_stiffness);
  w.f32(d.cart_damping);
  return w.at() == kCmdSize ? kCmdSize : 0;
}

DecodeResult decode(const std::uint8_t* in, std::size_t size, MsrDatagram& out) {
  MsrDatagram m;
  DecodeResult result = check_header(in, size, kMsrSize, kMsrId, m.head);
  if (!result.ok()) return result;
  Reader r(in, layout::krl);
  m.krl = read_krl(r);
  m.intf.timestamp = r.f32();
  m.intf.state = static_cast<State>(r.u16());
  m.intf.quality = static_cast<Quality>(r.u16());
  m.intf.desired_msr_sample_time = r.f32();
  m.intf.desired_cmd_sample_time = r.f32();
  m.intf.safety_limits = r.f32();
  m.intf.stat.answer_rate = r.f32();
  m.intf.stat.latency = r.f32();
  m.intf.stat.jitter = r.f32();
  m.intf.stat.miss_rate = r.f32();
  m.intf.stat.miss_counter = r.u32();
  m.robot.power = r.u16();
  m.robot.control = static_cast<Control>(r.u16());
  m.robot.error = r.u16();
  m.robot.warning = r.u16();
  r.f32(m.robot.temperature);
  RobotData& d = m.data;
  r.f32(d.msr_jnt_pos);
  r.f32(d.msr_cart_pos);
  r.f32(d.cmd_jnt_pos);
  r.f32(d.cmd_jnt_pos_fri_offset);
  r.f32(d.cmd_cart_pos);
  r.f32(d.cmd_cart_pos_fri_offset);
  r.f32(d.msr_jnt_trq);
  r.f32(d.est_ext_jnt_trq);
  r.f32(d.est_ext_tcp_ft);
  r.f32(d.jacobian);
  r.f32(d.mass_matrix);
  r.f32(d.gravity);
  result = finish(r, result);
  if (result.ok() && r.at() == kMsrSize) out = m;
  return result;
}

DecodeResult decode(const std::uint8_t* in, std::size_t size, CmdDatagram& out) {
  CmdDatagram c;
  DecodeResult result = check_header(in, size, kCmdSize, kCmdId, c.head);
  if (!result.ok()) return result;
  Reader r(in, layout::krl);
  c.krl = read_krl(r);
  CommandData& d = c.cmd;
  d.cmd_flags = r.u32();
  r.f32(d.jnt_pos);
  r.f32(d.cart_pos);
  r.f32(d.add_jnt_trq);
  r.f32(d.add_tcp_ft);
  r.f32(d.jnt_stiffness);
  r.f32(d.jnt_damping);
  r.f32(d.cart_stiffness);
  r.f32(d.cart_damping);
  result = finish(r, result);
  if (result.ok() && r.at() == kCmdSize) out = c;
  return result;
}

}  // namespace incontact::port::fri
