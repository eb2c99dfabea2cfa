// pcap files: writer (LINKTYPE_RAW, IPv4/UDP with checksums), reader, recording transport.
#include "vsm/pcap.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "vsm/error.hpp"

namespace vsm {
namespace {

constexpr std::uint32_t kMagicMicro = 0xA1B2C3D4u;
constexpr std::uint32_t kMagicNano = 0xA1B23C4Du;
constexpr std::uint32_t kLinkRaw = 101;
constexpr std::uint32_t kLinkIpv4 = 228;
constexpr std::uint32_t kLinkEthernet = 1;
constexpr std::uint32_t kLinkNull = 0;
constexpr std::uint32_t kLinkLinuxSll = 113;
constexpr std::size_t kMaxUdpPayload = 65507;
constexpr std::uint32_t kSnapLength = 65535;

void put_le32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_le16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put_be16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
void put_be32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// RFC 1071 one's-complement sum of 16-bit big-endian words (an odd last byte is padded with 0).
std::uint32_t ones_sum(std::span<const std::uint8_t> bytes, std::uint32_t sum = 0) {
  std::size_t i = 0;
  for (; i + 1 < bytes.size(); i += 2) sum += (std::uint32_t{bytes[i]} << 8) | bytes[i + 1];
  if (i < bytes.size()) sum += std::uint32_t{bytes[i]} << 8;
  return sum;
}
std::uint16_t fold(std::uint32_t sum) {
  while (sum >> 16) sum = (sum & 0xFFFFu) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum & 0xFFFFu);
}

std::uint32_t get32(const std::uint8_t* p, bool swapped) {
  const std::uint32_t le = std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) |
                           (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
  if (!swapped) return le;
  return (le >> 24) | ((le >> 8) & 0xFF00u) | ((le << 8) & 0xFF0000u) | (le << 24);
}
std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

PcapWriter::PcapWriter(const std::string& path) : path_(path) {
  if (path == "-") {
    file_ = stdout;
    owned_ = false;
  } else {
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) throw Error(path + ": cannot create the pcap file: " + errno_text());
  }
  std::vector<std::uint8_t> h;
  put_le32(h, kMagicMicro);
  put_le16(h, 2);  // version 2.4
  put_le16(h, 4);
  put_le32(h, 0);  // time zone offset
  put_le32(h, 0);  // time stamp accuracy
  put_le32(h, kSnapLength);
  put_le32(h, kLinkRaw);
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) {
    throw Error(path + ": cannot write the pcap header: " + errno_text());
  }
}

PcapWriter::~PcapWriter() {
  if (file_ && owned_) std::fclose(file_);
  else if (file_) std::fflush(file_);
}

void PcapWriter::write(double time_s, const Endpoint& source, const Endpoint& destination,
                       std::span<const std::uint8_t> payload) {
  if (payload.size() > kMaxUdpPayload) {
    throw Error(path_ + ": a datagram of " + std::to_string(payload.size()) +
                " bytes is larger than UDP allows (65507)");
  }
  if (!std::isfinite(time_s) || time_s < 0.0) time_s = 0.0;
  const auto udp_length = static_cast<std::uint16_t>(8 + payload.size());
  const auto ip_length = static_cast<std::uint16_t>(20 + udp_length);
  std::uint64_t us = static_cast<std::uint64_t>(std::llround(time_s * 1e6));

  buffer_.clear();
  put_le32(buffer_, static_cast<std::uint32_t>(us / 1000000u));
  put_le32(buffer_, static_cast<std::uint32_t>(us % 1000000u));
  put_le32(buffer_, ip_length);
  put_le32(buffer_, ip_length);
  const std::size_t ip_at = buffer_.size();
  buffer_.push_back(0x45);  // IPv4, 5-word header
  buffer_.push_back(0);     // DSCP/ECN
  put_be16(buffer_, ip_length);
  put_be16(buffer_, static_cast<std::uint16_t>(packets_));  // identification
  put_be16(buffer_, 0x4000);                                // don't fragment
  buffer_.push_back(64);                                    // TTL
  buffer_.push_back(17);                                    // UDP
  put_be16(buffer_, 0);                                     // header checksum, below
  put_be32(buffer_, source.address);
  put_be32(buffer_, destination.address);
  const std::uint16_t ip_sum = fold(ones_sum({buffer_.data() + ip_at, 20}));
  buffer_[ip_at + 10] = static_cast<std::uint8_t>(ip_sum >> 8);
  buffer_[ip_at + 11] = static_cast<std::uint8_t>(ip_sum);

  const std::size_t udp_at = buffer_.size();
  put_be16(buffer_, source.port);
  put_be16(buffer_, destination.port);
  put_be16(buffer_, udp_length);
  put_be16(buffer_, 0);  // checksum, below
  buffer_.insert(buffer_.end(), payload.begin(), payload.end());
  // UDP checksum over the pseudo-header (addresses, protocol, length), header and payload.
  std::uint32_t sum = 0;
  sum += source.address >> 16;
  sum += source.address & 0xFFFFu;
  sum += destination.address >> 16;
  sum += destination.address & 0xFFFFu;
  sum += 17;
  sum += udp_length;
  sum = ones_sum({buffer_.data() + udp_at, buffer_.size() - udp_at}, sum);
  std::uint16_t udp_sum = fold(sum);
  if (udp_sum == 0) udp_sum = 0xFFFF;  // 0 means "no checksum" in UDP over IPv4
  buffer_[udp_at + 6] = static_cast<std::uint8_t>(udp_sum >> 8);
  buffer_[udp_at + 7] = static_cast<std::uint8_t>(udp_sum);

  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    throw Error(path_ + ": cannot write packet " + std::to_string(packets_ + 1) + ": " + errno_text());
  }
  ++packets_;
}

void PcapWriter::flush() {
  if (file_ && std::fflush(file_) != 0) throw Error(path_ + ": cannot write: " + errno_text());
}

PcapReader::PcapReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw Error(path + ": cannot open the pcap file: " + errno_text());
  std::uint8_t h[24];
  if (std::fread(h, 1, sizeof h, file_) != sizeof h) {
    std::fclose(file_);
    file_ = nullptr;
    throw Error(path + ": not a pcap file (shorter than the 24-byte pcap header)");
  }
  const std::uint32_t magic = get32(h, false);
  const std::uint32_t magic_swapped = get32(h, true);
  if (magic == kMagicMicro || magic == kMagicNano) {
    swapped_ = false;
  } else if (magic_swapped == kMagicMicro || magic_swapped == kMagicNano) {
    swapped_ = true;
  } else {
    std::fclose(file_);
    file_ = nullptr;
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(magic));
    throw Error(path + ": not a pcap file (magic " + hex +
                (magic == 0x0A0D0D0Au ? ", a pcapng file: save it as pcap" : "") + ")");
  }
  nanoseconds_ = (swapped_ ? magic_swapped : magic) == kMagicNano;
  link_type_ = get32(h + 20, swapped_) & 0x0FFFFFFFu;
  offset_ = sizeof h;
  if (link_type_ != kLinkRaw && link_type_ != kLinkIpv4 && link_type_ != kLinkEthernet &&
      link_type_ != kLinkNull && link_type_ != kLinkLinuxSll) {
    std::fclose(file_);
    file_ = nullptr;
    throw Error(path + ": pcap link type " + std::to_string(link_type_) +
                " is not read (raw IPv4 101/228, Ethernet 1, loopback 0, Linux cooked 113)");
  }
}

PcapReader::~PcapReader() {
  if (file_) std::fclose(file_);
}

std::optional<PcapPacket> PcapReader::next() {
  std::vector<std::uint8_t> data;
  for (;;) {
    std::uint8_t rh[16];
    const std::size_t got = std::fread(rh, 1, sizeof rh, file_);
    if (got == 0) return std::nullopt;
    if (got != sizeof rh) {
      throw Error(path_ + ": truncated packet record header at byte " + std::to_string(offset_));
    }
    const std::uint32_t sec = get32(rh, swapped_);
    const std::uint32_t frac = get32(rh + 4, swapped_);
    const std::uint32_t incl = get32(rh + 8, swapped_);
    if (incl > 262144u) {
      throw Error(path_ + ": packet record at byte " + std::to_string(offset_) + " claims " +
                  std::to_string(incl) + " bytes (corrupt file)");
    }
    data.resize(incl);
    if (incl > 0 && std::fread(data.data(), 1, incl, file_) != incl) {
      throw Error(path_ + ": truncated packet at byte " + std::to_string(offset_) + " (" +
                  std::to_string(incl) + " bytes announced)");
    }
    offset_ += sizeof rh + incl;

    std::size_t ip = 0;
    bool ipv4 = true;
    if (link_type_ == kLinkEthernet) {
      ip = 14;
      ipv4 = incl >= 14 && be16(data.data() + 12) == 0x0800;
    } else if (link_type_ == kLinkNull) {
      ip = 4;
      ipv4 = incl >= 4 && (get32(data.data(), false) == 2 || get32(data.data(), true) == 2);
    } else if (link_type_ == kLinkLinuxSll) {
      ip = 16;
      ipv4 = incl >= 16 && be16(data.data() + 14) == 0x0800;
    }
    if (!ipv4 || incl < ip + 20 || (data[ip] >> 4) != 4) {
      ++skipped_;
      continue;
    }
    const std::size_t ihl = std::size_t{data[ip] & 0x0Fu} * 4;
    const std::uint16_t total = be16(data.data() + ip + 2);
    const std::uint16_t frag = be16(data.data() + ip + 6);
    if (ihl < 20 || data[ip + 9] != 17 || (frag & 0x3FFFu) != 0 || total < ihl + 8 ||
        ip + total > incl) {
      ++skipped_;
      continue;
    }
    const std::size_t udp = ip + ihl;
    const std::uint16_t udp_length = be16(data.data() + udp + 4);
    if (udp_length < 8 || udp + udp_length > ip + total) {
      ++skipped_;
      continue;
    }
    PcapPacket p;
    p.time_s = static_cast<double>(sec) + static_cast<double>(frac) * (nanoseconds_ ? 1e-9 : 1e-6);
    p.source = Endpoint{be32(data.data() + ip + 12), be16(data.data() + udp)};
    p.destination = Endpoint{be32(data.data() + ip + 16), be16(data.data() + udp + 2)};
    p.payload.assign(data.begin() + static_cast<std::ptrdiff_t>(udp + 8),
                     data.begin() + static_cast<std::ptrdiff_t>(udp + udp_length));
    return p;
  }
}

std::vector<PcapPacket> read_pcap(const std::string& path) {
  PcapReader in{path};
  std::vector<PcapPacket> out;
  while (auto p = in.next()) out.push_back(std::move(*p));
  return out;
}

namespace {
double unix_time_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

RecordingTransport::RecordingTransport(Transport& inner, PcapWriter* writer)
    : inner_(inner), writer_(writer) {}

Endpoint RecordingTransport::self() const {
  Endpoint e = inner_.local_endpoint();
  if (e.address == 0) e.address = 0x7F000001u;
  return e;
}

SendResult RecordingTransport::send(std::span<const std::uint8_t> datagram, const Endpoint& to) {
  const SendResult r = inner_.send(datagram, to);
  if (r == SendResult::Sent && writer_) {
    writer_->write(unix_time_s(), self(), to, datagram);
    ++recorded_out_;
  }
  return r;
}

std::size_t RecordingTransport::receive(const ReceiveHandler& handler, std::size_t max_datagrams) {
  if (!writer_) return inner_.receive(handler, max_datagrams);
  return inner_.receive(
      [&](std::span<const std::uint8_t> d, const Endpoint& from) {
        writer_->write(unix_time_s(), from, self(), d);
        ++recorded_in_;
        handler(d, from);
      },
      max_datagrams);
}

}  // namespace vsm
