#pragma once
// The DDS receive path of one sample, without a participant: the serialized payload
// as it arrives in a DATA submessage (4-byte encapsulation header + CDR body) goes
// through what Cyclone does before a reader's take() returns it (check the header,
// normalize the body against the type's ops: bounds, lengths, byte order; deserialize
// into the idlc-generated C type), then through comm's own from_c (convert.cpp).
// Shared by the fuzz target and the program that writes its seeds.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "convert.hpp"
#include "dds/ddsi/ddsi_cdrstream.h"

namespace coopsim::fuzz {

// Encapsulation ids as Cyclone 0.10 numbers them (dds/ddsi/q_protocol.h, not included:
// it is internal): CDR_BE/LE are XCDR1; CDR2_BE/LE and D_CDR2_BE/LE XCDR2. The low
// bit says little-endian.
inline constexpr std::uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001, kCdr2Be = 0x0006,
                               kDCdr2Le = 0x0009;
inline constexpr std::uint32_t kXcdr1 = 1, kXcdr2 = 2;

// The plain message of a payload, or nullopt where Cyclone would drop the sample.
template <class Msg>
std::optional<Msg> receive(const std::uint8_t* payload, std::size_t size) {
  using C = typename comm::detail::DdsType<Msg>::C;
  const dds_topic_descriptor_t* desc = comm::detail::DdsType<Msg>::desc();
  if (size < 4 || size > UINT32_MAX) return std::nullopt;
  const std::uint16_t id = static_cast<std::uint16_t>(payload[0] << 8 | payload[1]);
  std::uint32_t xcdr = 0;
  if (id == kCdrBe || id == kCdrLe) xcdr = kXcdr1;
  if (id >= kCdr2Be && id <= kDCdr2Le) xcdr = kXcdr2;
  if (xcdr == 0) return std::nullopt;
  const bool little = (id & 1) != 0;
  const std::size_t padding = payload[3] & 3;  // options: bytes of padding at the end
  if (size - 4 < padding) return std::nullopt;
  // Normalizing byte-swaps in place: an aligned copy, as Cyclone's serdata holds.
  const auto body_size = static_cast<std::uint32_t>(size - 4 - padding);
  std::vector<std::uint64_t> body((body_size + 7) / 8 + 1);
  std::memcpy(body.data(), payload + 4, body_size);
  std::uint32_t used = 0;
  const bool swap = little != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  if (!dds_stream_normalize_data(reinterpret_cast<char*>(body.data()), &used, body_size, swap, xcdr,
                                 desc->m_ops))
    return std::nullopt;
  dds_istream_t is;
  dds_istream_init(&is, body_size, body.data(), xcdr);
  C* sample = static_cast<C*>(std::calloc(1, desc->m_size));
  dds_stream_read(&is, reinterpret_cast<char*>(sample), desc->m_ops);
  dds_istream_fini(&is);
  Msg m;
  comm::detail::from_c(*sample, m);
  dds_stream_free_sample(sample, desc->m_ops);
  std::free(sample);
  return m;
}

}  // namespace coopsim::fuzz
