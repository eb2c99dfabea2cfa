// avsim-replay: plays one side of a recorded STANAG 4586 session (a pcap file, e.g. from
// avsim-vsm --record) to a live VSM or CUCS, at the recorded pacing or a speed factor, and can
// compare the answers with the recording, message type by message type. Manual: docs/avsim-vsm.md.
//
//   avsim-replay FILE.pcap [--side=cucs|vsm] [--to=HOST:PORT] [--speed=F] [--compare]
//
// Exit status: 0 done (and, with --compare, the answers agree), 1 the answers differ or the
// file is bad, 2 bad arguments.
#include <netdb.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "progress.hpp"
#include "app_cli.hpp"
#include "vsm/codec.hpp"
#include "vsm/error.hpp"
#include "vsm/pcap.hpp"
#include "vsm/udp_transport.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

[[noreturn]] void usage_error(const std::string& what) {
  std::cerr << "avsim-replay: " << what << " (see --help)\n";
  std::exit(2);
}

// "HOST:PORT" with a dotted address or a host name (vsm::Endpoint::resolve).
vsm::Endpoint resolve(const std::string& text, const std::string& option) {
  if (text.rfind(':') == std::string::npos) usage_error(option + "=" + text + ": expected HOST:PORT");
  try {
    return vsm::Endpoint::resolve(text);
  } catch (const vsm::Error& e) {
    usage_error(option + "=" + text + ": " + e.what());
  }
}

// The message types of a datagram ("#101", "#4000"; "malformed" when a frame did not decode).
std::vector<std::string> types_of(vsm::Codec& codec, const std::vector<std::uint8_t>& bytes) {
  std::vector<std::string> out;
  vsm::Header h;
  vsm::Message m;
  codec.decode_datagram(std::span<const std::uint8_t>(bytes), h, m,
                        [&](const vsm::FrameResult& r, const vsm::Header&, const vsm::Message&) {
                          if (r.ok()) {
                            out.push_back("#" + std::to_string(r.wire_type));
                          } else {
                            out.push_back(std::string("malformed(") + vsm::to_string(r.reason) + ")");
                          }
                        });
  if (out.empty()) out.push_back("empty");
  return out;
}

// Guess the edition from the recording: the one that decodes more frames.
vsm::Edition guess_edition(const std::vector<vsm::PcapPacket>& packets) {
  auto e25 = vsm::make_codec(vsm::Edition::Edition25);
  auto e3 = vsm::make_codec(vsm::Edition::Edition3);
  std::size_t ok25 = 0, ok3 = 0;
  for (std::size_t i = 0; i < packets.size() && i < 200; ++i) {
    for (const auto& t : types_of(*e25, packets[i].payload)) ok25 += t[0] == '#';
    for (const auto& t : types_of(*e3, packets[i].payload)) ok3 += t[0] == '#';
  }
  return ok3 > ok25 ? vsm::Edition::Edition3 : vsm::Edition::Edition25;
}

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, side{"cucs"}, to_text, recorded_vsm_text, edition_text{"auto"}, output;
  std::string bind_address{"127.0.0.1"};
  double speed{1.0}, linger_s{1.0}, tolerance{0.2};
  bool compare{false}, as_fast{false}, quiet{false};
  CLI::App app{"avsim-replay: play one side of a recorded STANAG 4586 session (pcap) to a live "
               "VSM or CUCS, and compare the answers with the recording"};
  app.add_option("FILE", file, "pcap file (avsim-vsm --record, tcpdump, tshark -F pcap)")->required();
  app.add_option("--side", side, "side to play: cucs (the CUCS's datagrams, to a VSM; default) or "
                                 "vsm (the VSM's datagrams, to a CUCS)");
  app.add_option("--to", to_text, "where to send: HOST:PORT (default: the recorded peer, e.g. "
                                  "the VSM's address for --side=cucs)");
  app.add_option("--recorded-vsm", recorded_vsm_text,
                 "the VSM's address in the recording (default: the endpoint in every datagram "
                 "that sent vehicle-to-CUCS messages, else the most; else the one on port 4586)");
  app.add_option("--speed", speed, "pacing: recorded intervals divided by this factor (> 0)");
  app.add_flag("--as-fast-as-possible", as_fast, "no pacing");
  app.add_option("--bind", bind_address, "local IPv4 address of the replay's sockets");
  app.add_option("--edition", edition_text, "2.5, 3 or auto (from the recording) for --compare");
  app.add_flag("--compare", compare, "compare the answers with the recording by message type; "
                                     "exit 1 when they differ");
  app.add_option("--tolerance", tolerance,
                 "--compare: relative difference of a message type's count (of a periodic status "
                 "message's rate) that is still agreement (default 0.2)");
  app.add_option("--linger", linger_s, "seconds to wait for answers after the last datagram");
  app.add_option("--record", output, "write the replayed session (sent and received) to this pcap "
                                     "('-': standard output, status lines then on standard error)");
  app.add_flag("--quiet", quiet, "no progress line");
  std::string log_level;
  app.set_version_flag("--version", avsim_apps::version_line("avsim-replay"));
  app.add_option("--log-level", log_level,
                 "trace, debug, info, warn, error, off (default: SPDLOG_LEVEL, else warn); logs go to stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "avsim-replay: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    avsim_apps::setup_logging(log_level);
  } catch (const std::exception& e) {
    usage_error(e.what());
  }
  // --record=-: the pcap goes to standard output, the status lines to standard error.
  const avsim_apps::StatusToStderr status_to_stderr{output == "-"};
  if (side != "cucs" && side != "vsm") usage_error("--side must be cucs or vsm");
  if (!(speed > 0.0) || !std::isfinite(speed)) usage_error("--speed must be a finite number > 0");
  if (!(linger_s >= 0.0 && linger_s <= 3600.0)) usage_error("--linger must be 0 .. 3600 s");
  if (!(tolerance >= 0.0 && tolerance <= 10.0)) usage_error("--tolerance must be 0 .. 10");
  if (edition_text != "2.5" && edition_text != "3" && edition_text != "auto") {
    usage_error("--edition must be 2.5, 3 or auto");
  }

  std::vector<vsm::PcapPacket> packets;
  try {
    packets = vsm::read_pcap(file);
  } catch (const vsm::Error& e) {
    std::cerr << "avsim-replay: " << e.what() << "\n";
    return 1;
  }
  if (packets.empty()) {
    std::cerr << "avsim-replay: " << file << ": no UDP/IPv4 datagram in the file\n";
    return 1;
  }

  // The VSM's endpoint in the recording.
  vsm::Endpoint recorded_vsm;
  if (!recorded_vsm_text.empty()) {
    recorded_vsm = resolve(recorded_vsm_text, "--recorded-vsm");
  } else {
    // A recording by avsim-vsm --record: the VSM's endpoint is in every datagram; of two such
    // endpoints (one peer) the VSM is the one that sent vehicle-to-CUCS messages (#20, #21,
    // status), else the one that sent more (a short session: the CUCS may have sent more).
    // Otherwise (a capture of more traffic): the endpoint on port 4586, else the one in the most
    // datagrams.
    std::map<vsm::Endpoint, std::pair<std::size_t, std::size_t>> seen;  // involved, sent
    std::map<vsm::Endpoint, std::size_t> sent_vehicle_frames;
    auto codec = vsm::make_codec(edition_text == "3" ? vsm::Edition::Edition3 : vsm::Edition::Edition25);
    vsm::Header fh;
    vsm::Message fm;
    for (const auto& p : packets) {
      ++seen[p.source].first;
      ++seen[p.source].second;
      if (p.destination != p.source) ++seen[p.destination].first;
      codec->decode_datagram(std::span<const std::uint8_t>(p.payload), fh, fm,
                             [&](const vsm::FrameResult& r, const vsm::Header&, const vsm::Message& m) {
                               if (r.ok() && vsm::message_info(vsm::kind_of(m)).direction ==
                                                 vsm::Direction::VehicleToCucs) {
                                 ++sent_vehicle_frames[p.source];
                               }
                             });
    }
    bool found = false;
    std::size_t best_sent = 0, best_involved = 0, best_vehicle_frames = 0;
    for (const auto& [e, n] : seen) {
      const std::size_t v = sent_vehicle_frames.count(e) ? sent_vehicle_frames.at(e) : 0;
      if (n.first == packets.size() &&
          (!found || v > best_vehicle_frames || (v == best_vehicle_frames && n.second > best_sent))) {
        recorded_vsm = e;
        best_sent = n.second;
        best_vehicle_frames = v;
        found = true;
      }
    }
    for (const auto& [e, n] : seen) {
      if (found) break;
      if (e.port == 4586) {
        recorded_vsm = e;
        found = true;
      }
    }
    for (const auto& [e, n] : seen) {
      if (found) break;
      if (n.first > best_involved) {
        recorded_vsm = e;
        best_involved = n.first;
      }
    }
  }
  const bool play_cucs = side == "cucs";
  std::vector<const vsm::PcapPacket*> played, expected;
  for (const auto& p : packets) {
    const bool to_vsm = p.destination == recorded_vsm ||
                        (p.destination.port == recorded_vsm.port && p.source != recorded_vsm &&
                         (p.destination.is_multicast() || p.destination.address == 0xFFFFFFFFu));
    const bool from_vsm = p.source == recorded_vsm;
    if (play_cucs ? to_vsm : from_vsm) played.push_back(&p);
    else if (play_cucs ? from_vsm : to_vsm) expected.push_back(&p);
  }
  if (played.empty()) {
    std::cerr << "avsim-replay: " << file << ": no datagram " << (play_cucs ? "to" : "from")
              << " the recorded VSM " << recorded_vsm.to_string() << " (see --recorded-vsm)\n";
    return 1;
  }

  // One socket per recorded peer of the played side (a CUCS each), so that a VSM sees as many
  // sources as the recording had; the VSM side plays from one socket.
  std::map<vsm::Endpoint, std::size_t> socket_of;
  std::vector<std::unique_ptr<vsm::UdpTransport>> sockets;
  std::unique_ptr<vsm::PcapWriter> writer;
  std::vector<std::unique_ptr<vsm::RecordingTransport>> recorders;
  try {
    if (!output.empty()) writer = std::make_unique<vsm::PcapWriter>(output);
    for (const auto* p : played) {
      const vsm::Endpoint key = play_cucs ? p->source : vsm::Endpoint{};
      if (socket_of.count(key)) continue;
      vsm::UdpOptions o;
      o.bind_address = bind_address;
      o.port = 0;
      socket_of[key] = sockets.size();
      sockets.push_back(std::make_unique<vsm::UdpTransport>(o));
      recorders.push_back(std::make_unique<vsm::RecordingTransport>(*sockets.back(), writer.get()));
    }
  } catch (const vsm::Error& e) {
    std::cerr << "avsim-replay: " << e.what() << "\n";
    return 1;
  }
  std::optional<vsm::Endpoint> to;
  if (!to_text.empty()) to = resolve(to_text, "--to");

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::vector<std::vector<std::uint8_t>> answers;
  std::vector<double> answer_times_s;  // steady clock, per answer
  auto drain = [&] {
    for (auto& r : recorders) {
      r->receive([&](std::span<const std::uint8_t> d, const vsm::Endpoint&) {
        answers.emplace_back(d.begin(), d.end());
        answer_times_s.push_back(steady_s());
      }, 4096);
    }
  };
  auto wait_until = [&](double until_s) {
    std::vector<pollfd> fds;
    for (auto& s : sockets) fds.push_back({s->native_handle(), POLLIN, 0});
    for (;;) {
      drain();
      const double left = until_s - steady_s();
      if (left <= 0.0 || g_stop) return;
      timespec ts{static_cast<time_t>(left), static_cast<long>((left - std::floor(left)) * 1e9)};
      (void)::ppoll(fds.data(), fds.size(), &ts, nullptr);
    }
  };

  const double t_first = played.front()->time_s;
  const double span_s = played.back()->time_s - t_first;
  const double wall0 = steady_s();
  std::uint64_t sent = 0, send_failures = 0;
  double next_progress = wall0 + 1.0;
  const bool progress = !quiet && ::isatty(2) != 0;  // a progress line on a terminal only
  bool progress_shown = false;
  if (!quiet) {
    std::cerr << "avsim-replay: " << played.size() << " datagrams of the " << side << " side over "
              << span_s << " s (recorded), speed x" << (as_fast ? 0.0 : speed) << "\n";
  }
  for (const auto* p : played) {
    if (g_stop) break;
    if (!as_fast) wait_until(wall0 + (p->time_s - t_first) / speed);
    const vsm::Endpoint key = play_cucs ? p->source : vsm::Endpoint{};
    const vsm::Endpoint dest = to ? *to : p->destination;
    if (recorders[socket_of[key]]->send(p->payload, dest) == vsm::SendResult::Sent) ++sent;
    else ++send_failures;
    if (progress && steady_s() >= next_progress) {
      next_progress += 1.0;
      progress_shown = true;
      std::fprintf(stderr, "avsim-replay: t=%.1f s of %.1f s, sent=%llu answers=%zu\r",
                   p->time_s - t_first, span_s, static_cast<unsigned long long>(sent), answers.size());
    }
  }
  if (progress_shown) std::fputc('\n', stderr);
  wait_until(steady_s() + linger_s);
  if (writer) writer->flush();

  std::cout << "avsim-replay: sent " << sent << " of " << played.size() << " datagrams";
  if (send_failures) std::cout << " (" << send_failures << " send failures)";
  std::cout << " in " << (steady_s() - wall0) << " s; received " << answers.size()
            << " answers (recorded: " << expected.size() << ")\n";
  if (!compare) return send_failures ? 1 : 0;

  const vsm::Edition edition = edition_text == "2.5" ? vsm::Edition::Edition25
                               : edition_text == "3" ? vsm::Edition::Edition3
                                                     : guess_edition(packets);
  auto codec = vsm::make_codec(edition);
  // Per message type: recorded and received counts, and received datagrams identical to a
  // recorded one (multiset match on the bytes).
  // Periodic status (sent at a rate for as long as a session lasts) is compared by its rate
  // over the time it was seen, so that a replay shorter or longer than the recording (a speed
  // factor, a linger) does not flag it; every other type by its count.
  struct Row {
    std::uint64_t recorded{0}, received{0}, identical{0};
    double recorded_first_s{0.0}, recorded_last_s{0.0}, received_first_s{0.0}, received_last_s{0.0};
  };
  std::map<std::string, Row> rows;
  std::multiset<std::vector<std::uint8_t>> recorded_bytes;
  for (const auto* p : expected) {
    for (const auto& t : types_of(*codec, p->payload)) {
      Row& r = rows[t];
      if (r.recorded++ == 0) r.recorded_first_s = p->time_s;
      r.recorded_last_s = p->time_s;
    }
    recorded_bytes.insert(p->payload);
  }
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const auto& a = answers[i];
    const auto types = types_of(*codec, a);
    const auto it = recorded_bytes.find(a);
    const bool same = it != recorded_bytes.end();
    if (same) recorded_bytes.erase(it);
    for (const auto& t : types) {
      Row& r = rows[t];
      if (r.received++ == 0) r.received_first_s = answer_times_s[i];
      r.received_last_s = answer_times_s[i];
      if (same) ++r.identical;
    }
  }
  auto periodic = [](const std::string& type) {
    if (type.empty() || type[0] != '#') return false;
    const int n = std::atoi(type.c_str() + 1);
    return (n >= 100 && n <= 110) || n == 302 || n == 1101 || n == 3002 || n == 3009 || n == 3010 || n == 4000;
  };
  // Rate [1/s] over the span it was seen, when that is long enough to tell (3 messages, 1 s).
  auto rate_of = [](std::uint64_t n, double first_s, double last_s) {
    return n >= 3 && last_s - first_s >= 1.0 ? static_cast<double>(n - 1) / (last_s - first_s) : -1.0;
  };
  int differences = 0;
  std::cout << "avsim-replay: answers by message type (edition "
            << (edition == vsm::Edition::Edition3 ? "3" : "2.5") << "):\n";
  for (const auto& [type, r] : rows) {
    const double ref = static_cast<double>(std::max<std::uint64_t>(r.recorded, 1));
    double rel = std::fabs(static_cast<double>(r.received) - static_cast<double>(r.recorded)) / ref;
    char rates[64] = "";
    const double rate_recorded = rate_of(r.recorded, r.recorded_first_s, r.recorded_last_s);
    const double rate_received = rate_of(r.received, r.received_first_s, r.received_last_s);
    if (periodic(type) && rate_recorded > 0.0 && rate_received > 0.0) {
      rel = std::fabs(rate_received - rate_recorded) / rate_recorded;
      std::snprintf(rates, sizeof rates, " rate %.2f/%.2f Hz", rate_recorded, rate_received);
    }
    const bool differs = (r.recorded == 0) != (r.received == 0) || rel > tolerance ||
                         type.rfind("malformed", 0) == 0;
    differences += differs;
    char line[240];
    std::snprintf(line, sizeof line, "  %-28s recorded=%-7llu received=%-7llu identical=%-7llu %s%s\n",
                  type.c_str(), static_cast<unsigned long long>(r.recorded),
                  static_cast<unsigned long long>(r.received),
                  static_cast<unsigned long long>(r.identical), differs ? "DIFFERS" : "ok", rates);
    std::cout << line;
  }
  std::cout << "avsim-replay: " << (differences ? std::to_string(differences) + " message type(s) differ"
                                                : std::string("the answers agree with the recording"))
            << "\n";
  return differences || send_failures ? 1 : 0;
}
