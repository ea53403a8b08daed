// Field-by-field little-endian encoding of the FRI 1.0 datagrams. Each datagram's fields are
// listed once, each with its byte offset (Wire<Datagram>::fields); the writer, the reader and a
// compile-time layout check all walk that one list.
#include "incontact/port/codec.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace incontact::port::fri {
namespace {

// Bytes a field takes on the wire: u16 (and the 16-bit enums), u32, i32, f32, arrays of them.
template <class T>
struct WireSize {
  static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "a wire field");
  static constexpr std::size_t value = sizeof(T);
};
template <class T, std::size_t N>
struct WireSize<std::array<T, N>> {
  static constexpr std::size_t value = N * WireSize<T>::value;
};

template <class H, class V>
constexpr void header_fields(H& h, V& v) {
  v(layout::head + 0, h.send_seq);
  v(layout::head + 2, h.refl_seq);
  v(layout::head + 4, h.packet_size);
  v(layout::head + 6, h.datagram_id);
}

template <class K, class V>
constexpr void krl_fields(K& k, V& v) {
  v(layout::krl + 0, k.real);
  v(layout::krl + 64, k.integer);
  v(layout::krl + 128, k.boolean);
  v(layout::krl + 130, k.fill);
}

// Each datagram: its size, id and the fields after the header, in wire order.
template <class Datagram>
struct Wire;

template <>
struct Wire<MsrDatagram> {
  static constexpr std::size_t size = kMsrSize;
  static constexpr std::uint16_t id = kMsrId;
  // Non-finite floats are counted, not refused: the session judges the fields it reads.
  static constexpr bool refuse_non_finite = false;
  template <class M, class V>
  static constexpr void body_fields(M& m, V& v) {
    krl_fields(m.krl, v);
    constexpr std::size_t I = layout::msr_intf, R = layout::msr_robot, D = layout::msr_data;
    v(I + 0, m.intf.timestamp);
    v(I + 4, m.intf.state);
    v(I + 6, m.intf.quality);
    v(I + 8, m.intf.desired_msr_sample_time);
    v(I + 12, m.intf.desired_cmd_sample_time);
    v(I + 16, m.intf.safety_limits);
    v(I + 20, m.intf.stat.answer_rate);
    v(I + 24, m.intf.stat.latency);
    v(I + 28, m.intf.stat.jitter);
    v(I + 32, m.intf.stat.miss_rate);
    v(I + 36, m.intf.stat.miss_counter);
    v(R + 0, m.robot.power);
    v(R + 2, m.robot.control);
    v(R + 4, m.robot.error);
    v(R + 6, m.robot.warning);
    v(R + 8, m.robot.temperature);
    v(D + 0, m.data.msr_jnt_pos);
    v(D + 28, m.data.msr_cart_pos);
    v(D + 76, m.data.cmd_jnt_pos);
    v(D + 104, m.data.cmd_jnt_pos_fri_offset);
    v(D + 132, m.data.cmd_cart_pos);
    v(D + 180, m.data.cmd_cart_pos_fri_offset);
    v(D + 228, m.data.msr_jnt_trq);
    v(D + 256, m.data.est_ext_jnt_trq);
    v(D + 284, m.data.est_ext_tcp_ft);
    v(D + 308, m.data.jacobian);
    v(D + 476, m.data.mass_matrix);
    v(D + 672, m.data.gravity);
  }
};

template <>
struct Wire<CmdDatagram> {
  static constexpr std::size_t size = kCmdSize;
  static constexpr std::uint16_t id = kCmdId;
  static constexpr bool refuse_non_finite = true;  // the KRC may apply any of them
  template <class C, class V>
  static constexpr void body_fields(C& c, V& v) {
    krl_fields(c.krl, v);
    constexpr std::size_t C0 = layout::cmd_cmd;
    v(C0 + 0, c.cmd.cmd_flags);
    v(C0 + 4, c.cmd.jnt_pos);
    v(C0 + 32, c.cmd.cart_pos);
    v(C0 + 80, c.cmd.add_jnt_trq);
    v(C0 + 108, c.cmd.add_tcp_ft);
    v(C0 + 132, c.cmd.jnt_stiffness);
    v(C0 + 160, c.cmd.jnt_damping);
    v(C0 + 188, c.cmd.cart_stiffness);
    v(C0 + 212, c.cmd.cart_damping);
  }
};

template <class Datagram, class V>
constexpr void all_fields(Datagram& d, V& v) {
  header_fields(d.head, v);
  Wire<std::remove_const_t<Datagram>>::body_fields(d, v);
}

// The field lists at compile time: every field starts where the previous one ends, and the
// last one ends at the datagram's size.
struct LayoutCheck {
  std::size_t next = 0;
  bool ok = true;
  template <class T>
  constexpr void operator()(std::size_t at, const T&) {
    ok = ok && at == next;
    next = at + WireSize<T>::value;
  }
};

template <class Datagram>
constexpr bool fields_tile_the_datagram() {
  const Datagram d{};
  LayoutCheck check;
  all_fields(d, check);
  return check.ok && check.next == Wire<Datagram>::size;
}
static_assert(fields_tile_the_datagram<MsrDatagram>(), "msr fields: in order, no gap, 916 bytes");
static_assert(fields_tile_the_datagram<CmdDatagram>(), "cmd fields: in order, no gap, 376 bytes");

class Writer {
 public:
  explicit Writer(std::uint8_t* out) : out_(out) {}
  void operator()(std::size_t at, std::uint16_t v) {
    out_[at] = static_cast<std::uint8_t>(v & 0xFFu);
    out_[at + 1] = static_cast<std::uint8_t>(v >> 8);
  }
  void operator()(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
  }
  void operator()(std::size_t at, std::int32_t v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    (*this)(at, bits);
  }
  void operator()(std::size_t at, float v) {
    static_assert(sizeof(float) == 4, "IEEE-754 binary32");
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    (*this)(at, bits);
  }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(std::size_t at, E v) {
    (*this)(at, static_cast<std::underlying_type_t<E>>(v));
  }
  template <class T, std::size_t N>
  void operator()(std::size_t at, const std::array<T, N>& values) {
    for (std::size_t i = 0; i < N; ++i) (*this)(at + i * WireSize<T>::value, values[i]);
  }

 private:
  std::uint8_t* out_;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* in) : in_(in) {}
  void operator()(std::size_t at, std::uint16_t& v) { v = static_cast<std::uint16_t>(in_[at] | (in_[at + 1] << 8)); }
  void operator()(std::size_t at, std::uint32_t& v) {
    v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in_[at + static_cast<std::size_t>(i)]) << (8 * i);
  }
  void operator()(std::size_t at, std::int32_t& v) {
    std::uint32_t bits;
    (*this)(at, bits);
    std::memcpy(&v, &bits, sizeof v);
  }
  void operator()(std::size_t at, float& v) {
    std::uint32_t bits;
    (*this)(at, bits);
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) {
      if (non_finite_ == 0) first_non_finite_ = static_cast<std::uint16_t>(at);
      ++non_finite_;
    }
  }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(std::size_t at, E& v) {
    std::underlying_type_t<E> raw;
    (*this)(at, raw);
    v = static_cast<E>(raw);
  }
  template <class T, std::size_t N>
  void operator()(std::size_t at, std::array<T, N>& values) {
    for (std::size_t i = 0; i < N; ++i) (*this)(at + i * WireSize<T>::value, values[i]);
  }
  std::uint16_t non_finite() const { return non_finite_; }
  std::uint16_t first_non_finite() const { return first_non_finite_; }

 private:
  const std::uint8_t* in_;
  std::uint16_t non_finite_ = 0;
  std::uint16_t first_non_finite_ = 0;
};

template <class Datagram>
std::size_t encode_datagram(const Datagram& d, std::uint8_t* out, std::size_t capacity) {
  constexpr std::size_t size = Wire<Datagram>::size;
  if (out == nullptr || capacity < size) return 0;
  Header head = d.head;  // packetSize and datagramId are the protocol's, whatever d holds
  head.packet_size = static_cast<std::uint16_t>(size);
  head.datagram_id = Wire<Datagram>::id;
  Writer w(out);
  header_fields(head, w);
  Wire<Datagram>::body_fields(d, w);
  return size;
}

template <class Datagram>
DecodeResult decode_datagram(const std::uint8_t* in, std::size_t size, Datagram& out) {
  DecodeResult result;
  if (in == nullptr || size != Wire<Datagram>::size) {
    result.status = DecodeStatus::wrong_size;
    return result;
  }
  Datagram d;
  Reader r(in);
  all_fields(d, r);
  if (d.head.packet_size != Wire<Datagram>::size) {
    result.status = DecodeStatus::wrong_packet_size;
  } else if (d.head.datagram_id != Wire<Datagram>::id) {
    result.status = DecodeStatus::wrong_id;
  } else if (r.non_finite() > 0) {
    if (Wire<Datagram>::refuse_non_finite) result.status = DecodeStatus::non_finite;
    result.non_finite_count = r.non_finite();
    result.first_non_finite_at = r.first_non_finite();
  }
  if (result.ok()) out = d;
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
  return encode_datagram(m, out, capacity);
}
std::size_t encode(const CmdDatagram& c, std::uint8_t* out, std::size_t capacity) {
  return encode_datagram(c, out, capacity);
}
DecodeResult decode(const std::uint8_t* in, std::size_t size, MsrDatagram& out) {
  return decode_datagram(in, size, out);
}
DecodeResult decode(const std::uint8_t* in, std::size_t size, CmdDatagram& out) {
  return decode_datagram(in, size, out);
}

}  // namespace incontact::port::fri
