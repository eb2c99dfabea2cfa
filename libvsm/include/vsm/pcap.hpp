/// @file
/// Recording and reading sessions as pcap files (the classic libpcap format that Wireshark and
/// tshark open): vsm::PcapWriter, vsm::PcapReader and vsm::RecordingTransport, a Transport that
/// writes every datagram it sends and receives to a PcapWriter.
///
/// Files are written with link type LINKTYPE_RAW (101: each packet is an IPv4 header, a UDP header
/// and the datagram), microsecond time stamps (Unix time), little-endian, with correct IPv4 header
/// and UDP checksums. The reader also takes big-endian files, nanosecond files and the link types
/// Ethernet (1), BSD loopback (0), Linux cooked (113) and IPv4 (228), so a tcpdump or tshark capture
/// of UDP traffic can be replayed too; packets that are not UDP over IPv4 (or are IP fragments) are
/// skipped and counted.
///
///     vsm::UdpTransport udp{opts};
///     vsm::PcapWriter pcap{"session.pcap"};
///     vsm::RecordingTransport rec{udp, pcap};
///     vsm::Vsm core{config, rec};      // everything core sends and receives goes to the file
///
///     vsm::PcapReader in{"session.pcap"};
///     while (auto p = in.next()) use(p->time_s, p->source, p->destination, p->payload);
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsm/transport.hpp"

namespace vsm {

/// One UDP datagram of a pcap file.
struct PcapPacket {
  double time_s{0.0};                 ///< Capture time, Unix time [s] (microsecond resolution).
  Endpoint source;                    ///< IPv4 source address and UDP port.
  Endpoint destination;               ///< IPv4 destination address and UDP port.
  std::vector<std::uint8_t> payload;  ///< The UDP payload (the STANAG 4586 datagram).
};

/// Writes UDP datagrams to a pcap file. Not thread-safe: use one instance from one thread.
class PcapWriter {
 public:
  /// Create (truncate) the file and write the pcap header.
  /// @param path the file; "-" writes to standard output.
  /// @throws vsm::Error naming the file when it cannot be opened or written.
  explicit PcapWriter(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  /// Append one datagram as an IPv4/UDP packet.
  /// @param time_s Unix time of the datagram [s].
  /// @param source sender address and port.
  /// @param destination receiver address and port.
  /// @param payload the datagram (at most 65507 bytes).
  /// @throws vsm::Error naming the file when the write fails or the payload is too large.
  void write(double time_s, const Endpoint& source, const Endpoint& destination,
             std::span<const std::uint8_t> payload);
  /// Push what is buffered to the file.
  void flush();
  /// @return packets written.
  [[nodiscard]] std::uint64_t packets() const { return packets_; }
  /// @return the file name given to the constructor.
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_{nullptr};
  bool owned_{true};
  std::uint64_t packets_{0};
  std::vector<std::uint8_t> buffer_;
};

/// Reads the UDP/IPv4 datagrams of a pcap file, in file order.
class PcapReader {
 public:
  /// Open the file and read its header.
  /// @param path the file.
  /// @throws vsm::Error naming the file when it cannot be opened, is not a pcap file (pcapng is
  ///         not read: save as pcap), or has a link type not listed in this header's description.
  explicit PcapReader(const std::string& path);
  ~PcapReader();
  PcapReader(const PcapReader&) = delete;
  PcapReader& operator=(const PcapReader&) = delete;

  /// @return the next UDP datagram, or nullopt at the end of the file.
  /// @throws vsm::Error naming the file and the byte offset of a truncated or corrupt record.
  std::optional<PcapPacket> next();
  /// @return packets skipped because they were not UDP over IPv4 (or were fragments).
  [[nodiscard]] std::uint64_t skipped() const { return skipped_; }
  /// @return the link type of the file (101 for files written by PcapWriter).
  [[nodiscard]] std::uint32_t link_type() const { return link_type_; }

 private:
  std::string path_;
  std::FILE* file_{nullptr};
  bool swapped_{false};
  bool nanoseconds_{false};
  std::uint32_t link_type_{0};
  std::uint64_t offset_{0};
  std::uint64_t skipped_{0};
};

/// @return every UDP datagram of a pcap file (PcapReader in a loop).
/// @throws vsm::Error as PcapReader.
std::vector<PcapPacket> read_pcap(const std::string& path);

/// A Transport that forwards to another one and writes each datagram it sends (those the inner
/// transport accepted: SendResult::Sent) and each one it receives to a PcapWriter, time-stamped
/// with the system clock. A local endpoint bound to 0.0.0.0 is written as 127.0.0.1.
class RecordingTransport final : public Transport {
 public:
  /// @param inner the transport that moves the datagrams (must outlive this object).
  /// @param writer where they are recorded (must outlive this object); may be changed with
  ///        set_writer().
  RecordingTransport(Transport& inner, PcapWriter* writer);
  [[nodiscard]] SendResult send(std::span<const std::uint8_t> datagram,
                                const Endpoint& to) override;
  std::size_t receive(const ReceiveHandler& handler, std::size_t max_datagrams) override;
  [[nodiscard]] Endpoint local_endpoint() const override { return inner_.local_endpoint(); }
  bool wait_readable(double timeout_s) override { return inner_.wait_readable(timeout_s); }
  /// Start (a writer) or stop (nullptr) recording.
  void set_writer(PcapWriter* writer) { writer_ = writer; }
  /// @return datagrams recorded as sent / as received.
  [[nodiscard]] std::uint64_t recorded_out() const { return recorded_out_; }
  [[nodiscard]] std::uint64_t recorded_in() const { return recorded_in_; }

 private:
  [[nodiscard]] Endpoint self() const;
  Transport& inner_;
  PcapWriter* writer_;
  std::uint64_t recorded_out_{0};
  std::uint64_t recorded_in_{0};
};

}  // namespace vsm
