/// @file
/// vsm::Message, the edition-neutral variant of every message type, and MessageKind, its
/// discriminator (same order as the variant alternatives), with per-edition message numbers.
///
///     vsm::Message m = vsm::InertialStates{};
///     vsm::MessageKind k = vsm::kind_of(m);                   // MessageKind::InertialStates
///     const vsm::MessageInfo& i = vsm::message_info(k);      // i.edition25_type == 101
#pragma once

#include <cstdint>
#include <optional>
#include <variant>

#include "vsm/messages/field_configuration.hpp"
#include "vsm/messages/message_control.hpp"
#include "vsm/messages/mission.hpp"
#include "vsm/messages/payload.hpp"
#include "vsm/messages/subsystem.hpp"
#include "vsm/messages/system_id.hpp"
#include "vsm/messages/vehicle_command.hpp"
#include "vsm/messages/vehicle_specific.hpp"
#include "vsm/messages/vehicle_status.hpp"

namespace vsm {

/// Every message type, edition-neutral. All alternatives are trivially copyable (no heap).
using Message = std::variant<
    CucsAuthorisationRequest, VehicleId, VsmAuthorisationResponse,
    VehicleConfigurationCommand, LoiterConfiguration, VehicleOperatingModeCommand,
    VehicleSteeringCommand, VehicleLightsCommand, EngineCommand, FlightTerminationCommand,
    ModePreferenceCommand,
    VehicleConfiguration, InertialStates, AirAndGroundRelativeStates, BodyRelativeSensedStates,
    VehicleOperatingStates, EngineOperatingStates, VehicleOperatingModeReport, VehicleLightsState,
    FlightTerminationModeReport, ModePreferenceReport, FromToNextWaypointStates,
    PayloadSteeringCommand, EoIrLaserPayloadCommand, PayloadConfiguration, EoIrConfiguration,
    EoIrLaserOperatingState,
    MissionUploadCommand, AvRoute, PositionWaypoint, LoiterWaypoint, PayloadActionWaypoint,
    AirframeActionWaypoint, VehicleSpecificWaypoint, MissionUploadDownloadStatus,
    SubsystemStatusRequest, SubsystemStatusAlert, SubsystemStatusReport,
    FieldConfigurationRequest, DisplayUnitRequest, ConfigurationComplete,
    FieldConfigurationIntegerResponse, FieldConfigurationDoubleResponse,
    FieldConfigurationEnumeratedResponse, FieldConfigurationCommand,
    MessageAcknowledgement, MessageAcknowledgeConfiguration, ScheduleMessageUpdateCommand,
    GenericInformationRequest, PayloadBayCommand, PayloadBayStatus,
    StoresManagementCommand, StoresManagementStatus, FollowTheLeadCommand,
    TargetDesignationCommand>;

/// Which message a Message holds; the value is the variant index.
enum class MessageKind : std::uint8_t {
  CucsAuthorisationRequest, VehicleId, VsmAuthorisationResponse,
  VehicleConfigurationCommand, LoiterConfiguration, VehicleOperatingModeCommand,
  VehicleSteeringCommand, VehicleLightsCommand, EngineCommand, FlightTerminationCommand,
  ModePreferenceCommand,
  VehicleConfiguration, InertialStates, AirAndGroundRelativeStates, BodyRelativeSensedStates,
  VehicleOperatingStates, EngineOperatingStates, VehicleOperatingModeReport, VehicleLightsState,
  FlightTerminationModeReport, ModePreferenceReport, FromToNextWaypointStates,
  PayloadSteeringCommand, EoIrLaserPayloadCommand, PayloadConfiguration, EoIrConfiguration,
  EoIrLaserOperatingState,
  MissionUploadCommand, AvRoute, PositionWaypoint, LoiterWaypoint, PayloadActionWaypoint,
  AirframeActionWaypoint, VehicleSpecificWaypoint, MissionUploadDownloadStatus,
  SubsystemStatusRequest, SubsystemStatusAlert, SubsystemStatusReport,
  FieldConfigurationRequest, DisplayUnitRequest, ConfigurationComplete,
  FieldConfigurationIntegerResponse, FieldConfigurationDoubleResponse,
  FieldConfigurationEnumeratedResponse, FieldConfigurationCommand,
  MessageAcknowledgement, MessageAcknowledgeConfiguration, ScheduleMessageUpdateCommand,
  GenericInformationRequest, PayloadBayCommand, PayloadBayStatus,
  StoresManagementCommand, StoresManagementStatus, FollowTheLeadCommand,
  TargetDesignationCommand
};

/// Number of message kinds (= std::variant_size_v<Message>).
inline constexpr std::size_t kMessageKindCount = std::variant_size_v<Message>;

/// Who sends a message.
enum class Direction : std::uint8_t {
  CucsToVehicle,  ///< C->V: Ed 3 source = CUCS, destination = vehicle.
  VehicleToCucs,  ///< V->C: Ed 3 source = vehicle, destination = CUCS.
  Both            ///< C<->V.
};

/// Static facts about a message kind.
struct MessageInfo {
  const char* name;                ///< Same as to_string(kind).
  std::uint16_t edition25_type;    ///< Ed 2.5 message number (always present).
  std::uint16_t edition3_type;     ///< Ed 3 message number, 0 when this library has none.
  Direction direction;             ///< Sender.
};

/// @return the kind of the message m holds.
inline MessageKind kind_of(const Message& m) { return static_cast<MessageKind>(m.index()); }
/// @return static facts about kind k.
const MessageInfo& message_info(MessageKind k);
/// @return the neutral type name, e.g. "InertialStates".
const char* to_string(MessageKind k);
/// @return the name of a direction.
const char* to_string(Direction d);
/// @param edition25_type an Ed 2.5 message number.
/// @return the kind, or nullopt when this library has no such Ed 2.5 message.
std::optional<MessageKind> kind_from_edition25_type(std::uint32_t edition25_type);
/// @param edition3_type an Ed 3 message number.
/// @return the kind, or nullopt when this library has no such Ed 3 message.
std::optional<MessageKind> kind_from_edition3_type(std::uint32_t edition3_type);

}  // namespace vsm
