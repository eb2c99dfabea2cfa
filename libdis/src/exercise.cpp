// Publisher and Listener: local entities out, remote entities in.
#include "dis/exercise.hpp"

#include <cmath>
#include <stdexcept>

namespace dis {

Publisher::Publisher(const Config& config)
    : config_(config), socket_(UdpSocket::sender(config.to, config.broadcast)) {
  if (config.exercise_id == 0) throw std::invalid_argument("DIS exercise ID must be 1..255, not 0");
}

std::size_t Publisher::add_entity(std::uint16_t number, const EntityType& type,
                                  const std::string& marking, ForceId force) {
  if (number == 0 || number == 0xFFFF)
    throw std::invalid_argument("DIS entity number " + std::to_string(number) +
                                " is reserved (use 1..65534)");
  for (const Local& l : entities_)
    if (l.pdu.entity_id.entity == number)
      throw std::invalid_argument("DIS entity number " + std::to_string(number) + " used twice");
  Local l{EntityStatePdu{}, DeadReckoningSender(config_.algorithm, config_.thresholds)};
  l.pdu.header.exercise_id = config_.exercise_id;
  l.pdu.entity_id = {config_.site, config_.application, number};
  l.pdu.entity_type = type;
  l.pdu.force_id = force;
  l.pdu.set_marking(marking);
  l.pdu.dead_reckoning.algorithm = config_.algorithm;
  entities_.push_back(std::move(l));
  return entities_.size() - 1;
}

bool Publisher::publish(std::size_t index, double time_s, const KinematicState& state) {
  Local& l = entities_.at(index);
  if (l.model.update(time_s, state, l.pdu) == DeadReckoningSender::Reason::None) return false;
  l.pdu.header.timestamp = make_timestamp(time_s, false);
  encode(l.pdu, buffer_);
  socket_.send(buffer_);
  ++sent_;
  return true;
}

EventId Publisher::fire(std::size_t index, double time_s, FirePdu pdu) {
  const Local& l = entities_.at(index);
  pdu.header.exercise_id = config_.exercise_id;
  pdu.header.timestamp = make_timestamp(time_s, false);
  pdu.firing_entity = l.pdu.entity_id;
  pdu.event = {config_.site, config_.application, next_event_};
  next_event_ = static_cast<std::uint16_t>(next_event_ == 0xFFFF ? 1 : next_event_ + 1);
  socket_.send(encode(pdu));
  ++warfare_sent_;
  return pdu.event;
}

void Publisher::detonate(std::size_t index, double time_s, DetonationPdu pdu) {
  const Local& l = entities_.at(index);
  pdu.header.exercise_id = config_.exercise_id;
  pdu.header.timestamp = make_timestamp(time_s, false);
  pdu.firing_entity = l.pdu.entity_id;
  socket_.send(encode(pdu));
  ++warfare_sent_;
}

Listener::Listener(const Config& config)
    : config_(config),
      socket_(UdpSocket::receiver(config.port, config.bind_address)),
      table_(config.timeout_s),
      buffer_(8192) {}

bool Listener::handle(std::span<const std::uint8_t> datagram, double time_s) {
  ++counts_.datagrams;
  DecodeError err = DecodeError::None;
  auto pdu = decode(datagram, &err);
  if (!pdu) {
    switch (err) {
      case DecodeError::Short: ++counts_.short_; break;
      case DecodeError::WrongVersion: ++counts_.wrong_version; break;
      case DecodeError::WrongPduType: ++counts_.other_pdu_type; break;
      case DecodeError::BadLength: ++counts_.bad_length; break;
      case DecodeError::NotFinite: ++counts_.not_finite; break;
      case DecodeError::None: break;
    }
    return false;
  }
  if (config_.exercise_id >= 0 && pdu->header.exercise_id != config_.exercise_id) {
    ++counts_.other_exercise;
    return false;
  }
  if (config_.own_site >= 0 && pdu->entity_id.site == config_.own_site &&
      pdu->entity_id.application == config_.own_application) {
    ++counts_.own;
    return false;
  }
  ++counts_.accepted;
  table_.apply(*pdu, time_s);
  return true;
}

std::size_t Listener::poll(double time_s) {
  std::size_t n = 0;
  for (;;) {
    const long got = socket_.receive(buffer_);
    if (got < 0) break;
    handle(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(got)), time_s);
    ++n;
  }
  return n;
}

}  // namespace dis
