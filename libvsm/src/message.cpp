// Static message table: neutral kind -> names, edition numbers, direction.
#include "vsm/messages/message.hpp"

#include <array>

namespace vsm {
namespace {

constexpr Direction kCv = Direction::CucsToVehicle;
constexpr Direction kVc = Direction::VehicleToCucs;
constexpr Direction kBoth = Direction::Both;

// Order must equal MessageKind (checked below).
constexpr std::array<MessageInfo, kMessageKindCount> kInfo{{
    {"CucsAuthorisationRequest", 1, 0, kCv},
    {"VehicleId", 20, 0, kVc},
    {"VsmAuthorisationResponse", 21, 0, kVc},
    {"VehicleConfigurationCommand", 40, 0, kCv},
    {"LoiterConfiguration", 41, 0, kCv},
    {"VehicleOperatingModeCommand", 42, 0, kCv},
    {"VehicleSteeringCommand", 43, 0, kCv},
    {"VehicleLightsCommand", 44, 0, kCv},
    {"EngineCommand", 45, 0, kCv},
    {"FlightTerminationCommand", 46, 0, kCv},
    {"ModePreferenceCommand", 48, 0, kCv},
    {"VehicleConfiguration", 100, 0, kVc},
    {"InertialStates", 101, 4000, kVc},
    {"AirAndGroundRelativeStates", 102, 3009, kVc},
    {"BodyRelativeSensedStates", 103, 3010, kVc},
    {"VehicleOperatingStates", 104, 3002, kVc},
    {"EngineOperatingStates", 105, 0, kVc},
    {"VehicleOperatingModeReport", 106, 0, kVc},
    {"VehicleLightsState", 107, 0, kVc},
    {"FlightTerminationModeReport", 108, 0, kVc},
    {"ModePreferenceReport", 109, 0, kVc},
    {"FromToNextWaypointStates", 110, 0, kVc},
    {"PayloadSteeringCommand", 200, 0, kCv},
    {"EoIrLaserPayloadCommand", 201, 0, kCv},
    {"PayloadConfiguration", 300, 0, kVc},
    {"EoIrConfiguration", 301, 0, kVc},
    {"EoIrLaserOperatingState", 302, 0, kVc},
    {"MissionUploadCommand", 800, 0, kCv},
    {"AvRoute", 801, 0, kBoth},
    {"PositionWaypoint", 802, 0, kBoth},
    {"LoiterWaypoint", 803, 0, kBoth},
    {"PayloadActionWaypoint", 804, 0, kBoth},
    {"AirframeActionWaypoint", 805, 0, kBoth},
    {"VehicleSpecificWaypoint", 806, 0, kBoth},
    {"MissionUploadDownloadStatus", 900, 0, kVc},
    {"SubsystemStatusRequest", 1000, 0, kCv},
    {"SubsystemStatusAlert", 1100, 0, kVc},
    {"SubsystemStatusReport", 1101, 0, kVc},
    {"FieldConfigurationRequest", 1200, 0, kCv},
    {"DisplayUnitRequest", 1201, 0, kCv},
    {"ConfigurationComplete", 1203, 0, kBoth},
    {"FieldConfigurationIntegerResponse", 1300, 0, kVc},
    {"FieldConfigurationDoubleResponse", 1301, 0, kVc},
    {"FieldConfigurationEnumeratedResponse", 1302, 0, kVc},
    {"FieldConfigurationCommand", 1303, 0, kVc},
    {"MessageAcknowledgement", 1400, 0, kBoth},
    {"MessageAcknowledgeConfiguration", 1401, 0, kBoth},
    {"ScheduleMessageUpdateCommand", 1402, 0, kBoth},
    {"GenericInformationRequest", 1403, 0, kBoth},
    {"PayloadBayCommand", 206, 0, kCv},
    {"PayloadBayStatus", 308, 0, kVc},
    {"StoresManagementCommand", 203, 0, kCv},
    {"StoresManagementStatus", 304, 0, kVc},
    {"FollowTheLeadCommand", 2100, 0, kCv},
    {"TargetDesignationCommand", 2101, 0, kCv},
}};

static_assert(kInfo[static_cast<std::size_t>(MessageKind::InertialStates)].edition25_type == 101);
static_assert(kInfo[static_cast<std::size_t>(MessageKind::GenericInformationRequest)].edition25_type == 1403);
static_assert(kInfo[static_cast<std::size_t>(MessageKind::MissionUploadCommand)].edition25_type == 800);
static_assert(kInfo[static_cast<std::size_t>(MessageKind::PayloadBayStatus)].edition25_type == 308);
static_assert(kInfo[static_cast<std::size_t>(MessageKind::TargetDesignationCommand)].edition25_type == 2101);
static_assert(std::variant_size_v<Message> ==
              static_cast<std::size_t>(MessageKind::TargetDesignationCommand) + 1);

}  // namespace

const MessageInfo& message_info(MessageKind k) {
  static const MessageInfo kBad{"unnamed", 0, 0, Direction::Both};
  const auto i = static_cast<std::size_t>(k);
  return i < kInfo.size() ? kInfo[i] : kBad;
}

const char* to_string(MessageKind k) { return message_info(k).name; }

const char* to_string(Direction d) {
  switch (d) {
    case Direction::CucsToVehicle: return "CucsToVehicle";
    case Direction::VehicleToCucs: return "VehicleToCucs";
    case Direction::Both: return "Both";
  }
  return "unnamed";
}

std::optional<MessageKind> kind_from_edition25_type(std::uint32_t t) {
  for (std::size_t i = 0; i < kInfo.size(); ++i) {
    if (kInfo[i].edition25_type == t) return static_cast<MessageKind>(i);
  }
  return std::nullopt;
}

std::optional<MessageKind> kind_from_edition3_type(std::uint32_t t) {
  if (t == 0) return std::nullopt;
  for (std::size_t i = 0; i < kInfo.size(); ++i) {
    if (kInfo[i].edition3_type == t) return static_cast<MessageKind>(i);
  }
  return std::nullopt;
}

}  // namespace vsm
