// to_string() for the message enumerations.
#include "vsm/messages/enums.hpp"
#include "vsm/messages/vehicle_specific.hpp"

namespace vsm {

const char* to_string(AltitudeType v) {
  switch (v) {
    case AltitudeType::Pressure: return "Pressure";
    case AltitudeType::Baro: return "Baro";
    case AltitudeType::Agl: return "Agl";
    case AltitudeType::Wgs84: return "Wgs84";
  }
  return "unnamed";
}

const char* to_string(SpeedType v) {
  switch (v) {
    case SpeedType::Indicated: return "Indicated";
    case SpeedType::True: return "True";
    case SpeedType::Ground: return "Ground";
    case SpeedType::Thrust: return "Thrust";
  }
  return "unnamed";
}

const char* to_string(WaypointSpeedType v) {
  switch (v) {
    case WaypointSpeedType::Indicated: return "Indicated";
    case WaypointSpeedType::True: return "True";
    case WaypointSpeedType::Ground: return "Ground";
    case WaypointSpeedType::ArrivalTime: return "ArrivalTime";
  }
  return "unnamed";
}

const char* to_string(AltitudeCommandType v) {
  switch (v) {
    case AltitudeCommandType::None: return "None";
    case AltitudeCommandType::Altitude: return "Altitude";
    case AltitudeCommandType::VerticalSpeed: return "VerticalSpeed";
    case AltitudeCommandType::RateLimitedAltitude: return "RateLimitedAltitude";
  }
  return "unnamed";
}

const char* to_string(HeadingCommandType v) {
  switch (v) {
    case HeadingCommandType::None: return "None";
    case HeadingCommandType::Heading: return "Heading";
    case HeadingCommandType::Course: return "Course";
    case HeadingCommandType::HeadingAndCourse: return "HeadingAndCourse";
    case HeadingCommandType::Roll: return "Roll";
    case HeadingCommandType::HeadingRate: return "HeadingRate";
  }
  return "unnamed";
}

const char* to_string(LoiterType v) {
  switch (v) {
    case LoiterType::Unspecified: return "Unspecified";
    case LoiterType::Circular: return "Circular";
    case LoiterType::Racetrack: return "Racetrack";
    case LoiterType::FigureEight: return "FigureEight";
    case LoiterType::Hover: return "Hover";
  }
  return "unnamed";
}

const char* to_string(LoiterDirection v) {
  switch (v) {
    case LoiterDirection::VehicleDependent: return "VehicleDependent";
    case LoiterDirection::Clockwise: return "Clockwise";
    case LoiterDirection::CounterClockwise: return "CounterClockwise";
    case LoiterDirection::IntoTheWind: return "IntoTheWind";
  }
  return "unnamed";
}

const char* to_string(FlightPathControlMode v) {
  switch (v) {
    case FlightPathControlMode::NoMode: return "NoMode";
    case FlightPathControlMode::FlightDirector: return "FlightDirector";
    case FlightPathControlMode::Waypoint: return "Waypoint";
    case FlightPathControlMode::Loiter: return "Loiter";
    case FlightPathControlMode::Autopilot: return "Autopilot";
    case FlightPathControlMode::TerrainAvoidance: return "TerrainAvoidance";
    case FlightPathControlMode::NavAidSlaved: return "NavAidSlaved";
    case FlightPathControlMode::AutolandEngage: return "AutolandEngage";
    case FlightPathControlMode::AutolandWaveOff: return "AutolandWaveOff";
    case FlightPathControlMode::Launch: return "Launch";
    case FlightPathControlMode::SlaveToSensor: return "SlaveToSensor";
  }
  return "unnamed";
}

const char* to_string(MissionPlanMode v) {
  switch (v) {
    case MissionPlanMode::Unused: return "Unused";
    case MissionPlanMode::ClearMission: return "ClearMission";
    case MissionPlanMode::LoadMission: return "LoadMission";
    case MissionPlanMode::DownloadMission: return "DownloadMission";
    case MissionPlanMode::DownloadSingleWaypoint: return "DownloadSingleWaypoint";
    case MissionPlanMode::CancelUploadDownload: return "CancelUploadDownload";
  }
  return "unnamed";
}

const char* to_string(MissionTransferStatus v) {
  switch (v) {
    case MissionTransferStatus::InProgress: return "InProgress";
    case MissionTransferStatus::Complete: return "Complete";
    case MissionTransferStatus::Aborted: return "Aborted";
  }
  return "unnamed";
}

const char* to_string(TurnType v) {
  switch (v) {
    case TurnType::ShortTurn: return "ShortTurn";
    case TurnType::Flyover: return "Flyover";
  }
  return "unnamed";
}

const char* to_string(LocationType v) {
  switch (v) {
    case LocationType::Absolute: return "Absolute";
    case LocationType::Relative: return "Relative";
  }
  return "unnamed";
}

const char* to_string(RouteType v) {
  switch (v) {
    case RouteType::Launch: return "Launch";
    case RouteType::Approach: return "Approach";
    case RouteType::Flight: return "Flight";
    case RouteType::ContingencyA: return "ContingencyA";
    case RouteType::ContingencyB: return "ContingencyB";
  }
  return "unnamed";
}

const char* to_string(EngineCommandType v) {
  switch (v) {
    case EngineCommandType::Stop: return "Stop";
    case EngineCommandType::Start: return "Start";
    case EngineCommandType::Enable: return "Enable";
  }
  return "unnamed";
}

const char* to_string(EngineStatus v) {
  switch (v) {
    case EngineStatus::Stopped: return "Stopped";
    case EngineStatus::Started: return "Started";
    case EngineStatus::Running: return "Running";
  }
  return "unnamed";
}

const char* to_string(FlightTerminationState v) {
  switch (v) {
    case FlightTerminationState::Reset: return "Reset";
    case FlightTerminationState::Arm: return "Arm";
    case FlightTerminationState::Execute: return "Execute";
  }
  return "unnamed";
}

const char* to_string(VehicleState v) {
  switch (v) {
    case VehicleState::Unknown: return "Unknown";
    case VehicleState::PowerUp: return "PowerUp";
    case VehicleState::PreStart: return "PreStart";
    case VehicleState::PreLaunch: return "PreLaunch";
    case VehicleState::LaunchAbort: return "LaunchAbort";
  }
  return "unnamed";
}

const char* to_string(ControlledStationMode v) {
  switch (v) {
    case ControlledStationMode::Relinquish: return "Relinquish";
    case ControlledStationMode::RequestControl: return "RequestControl";
    case ControlledStationMode::OverrideControl: return "OverrideControl";
  }
  return "unnamed";
}

const char* to_string(ControlStatus v) {
  switch (v) {
    case ControlStatus::NotInControl: return "NotInControl";
    case ControlStatus::InControl: return "InControl";
  }
  return "unnamed";
}

const char* to_string(SubsystemId v) {
  switch (v) {
    case SubsystemId::Engine: return "Engine";
    case SubsystemId::Mechanical: return "Mechanical";
    case SubsystemId::Electrical: return "Electrical";
    case SubsystemId::Comms: return "Comms";
    case SubsystemId::PropulsionEnergy: return "PropulsionEnergy";
    case SubsystemId::Navigation: return "Navigation";
    case SubsystemId::Payload: return "Payload";
    case SubsystemId::Recovery: return "Recovery";
    case SubsystemId::EnvironmentalControl: return "EnvironmentalControl";
    case SubsystemId::VsmStatus: return "VsmStatus";
    case SubsystemId::AirDataTerminal: return "AirDataTerminal";
    case SubsystemId::GroundDataTerminal: return "GroundDataTerminal";
  }
  return "unnamed";
}

const char* to_string(SubsystemState v) {
  switch (v) {
    case SubsystemState::NoStatus: return "NoStatus";
    case SubsystemState::Nominal: return "Nominal";
    case SubsystemState::Caution: return "Caution";
    case SubsystemState::Warning: return "Warning";
    case SubsystemState::Emergency: return "Emergency";
    case SubsystemState::Failed: return "Failed";
  }
  return "unnamed";
}

const char* to_string(AlertType v) {
  switch (v) {
    case AlertType::Clear: return "Clear";
    case AlertType::NotClearableByOperator: return "NotClearableByOperator";
    case AlertType::ClearableByOperator: return "ClearableByOperator";
    case AlertType::DisplayForFixedTime: return "DisplayForFixedTime";
  }
  return "unnamed";
}

const char* to_string(FieldConfigurationRequestType v) {
  switch (v) {
    case FieldConfigurationRequestType::SingleField: return "SingleField";
    case FieldConfigurationRequestType::Loi2: return "Loi2";
    case FieldConfigurationRequestType::Loi3: return "Loi3";
    case FieldConfigurationRequestType::Loi4: return "Loi4";
    case FieldConfigurationRequestType::Loi5: return "Loi5";
    case FieldConfigurationRequestType::DataLink: return "DataLink";
    case FieldConfigurationRequestType::AbortConfiguration: return "AbortConfiguration";
  }
  return "unnamed";
}

const char* to_string(PayloadType v) {
  switch (v) {
    case PayloadType::Unspecified: return "Unspecified";
    case PayloadType::Eo: return "Eo";
    case PayloadType::Ir: return "Ir";
    case PayloadType::EoIr: return "EoIr";
    case PayloadType::Sar: return "Sar";
    case PayloadType::FixedCamera: return "FixedCamera";
    case PayloadType::CommsRelay: return "CommsRelay";
    case PayloadType::Dispensable: return "Dispensable";
    case PayloadType::Recorder: return "Recorder";
    case PayloadType::PayloadBayDoor: return "PayloadBayDoor";
    case PayloadType::Cbrn: return "Cbrn";
    case PayloadType::Sms: return "Sms";
  }
  return "unnamed";
}

const char* to_string(PayloadOperatingMode v) {
  switch (v) {
    case PayloadOperatingMode::Stow: return "Stow";
    case PayloadOperatingMode::Off: return "Off";
    case PayloadOperatingMode::Cage: return "Cage";
    case PayloadOperatingMode::Initialise: return "Initialise";
    case PayloadOperatingMode::Standby: return "Standby";
    case PayloadOperatingMode::Active: return "Active";
    case PayloadOperatingMode::Calibrate: return "Calibrate";
  }
  return "unnamed";
}

const char* to_string(EoCameraMode v) {
  switch (v) {
    case EoCameraMode::BlackWhite: return "BlackWhite";
    case EoCameraMode::Colour: return "Colour";
  }
  return "unnamed";
}

const char* to_string(IrPolarity v) {
  switch (v) {
    case IrPolarity::BlackHot: return "BlackHot";
    case IrPolarity::WhiteHot: return "WhiteHot";
  }
  return "unnamed";
}

const char* to_string(ImageOutput v) {
  switch (v) {
    case ImageOutput::None: return "None";
    case ImageOutput::Eo: return "Eo";
    case ImageOutput::Ir: return "Ir";
    case ImageOutput::Both: return "Both";
  }
  return "unnamed";
}

const char* to_string(PayloadPointingMode v) {
  switch (v) {
    case PayloadPointingMode::NoValue: return "NoValue";
    case PayloadPointingMode::AngleRelativeToVehicle: return "AngleRelativeToVehicle";
    case PayloadPointingMode::SlewRateRelativeToVehicle: return "SlewRateRelativeToVehicle";
    case PayloadPointingMode::SlewRateRelativeToInertial: return "SlewRateRelativeToInertial";
    case PayloadPointingMode::LatLongSlaved: return "LatLongSlaved";
    case PayloadPointingMode::TargetSlaved: return "TargetSlaved";
  }
  return "unnamed";
}

const char* to_string(ZoomCommand v) {
  switch (v) {
    case ZoomCommand::UseFov: return "UseFov";
    case ZoomCommand::NoChange: return "NoChange";
    case ZoomCommand::ZoomIn: return "ZoomIn";
    case ZoomCommand::ZoomOut: return "ZoomOut";
  }
  return "unnamed";
}

const char* to_string(FocusType v) {
  switch (v) {
    case FocusType::Auto: return "Auto";
    case FocusType::Manual: return "Manual";
  }
  return "unnamed";
}

const char* to_string(StationDoor v) {
  switch (v) {
    case StationDoor::No: return "No";
    case StationDoor::Yes: return "Yes";
  }
  return "unnamed";
}

const char* to_string(PayloadBayDoor v) {
  switch (v) {
    case PayloadBayDoor::Closed: return "Closed";
    case PayloadBayDoor::Open: return "Open";
  }
  return "unnamed";
}

const char* to_string(StoreRelease v) {
  switch (v) {
    case StoreRelease::NoAction: return "NoAction";
    case StoreRelease::ReleaseOne: return "ReleaseOne";
  }
  return "unnamed";
}

const char* to_string(StoreState v) {
  switch (v) {
    case StoreState::Loaded: return "Loaded";
    case StoreState::Falling: return "Falling";
    case StoreState::Impacted: return "Impacted";
    case StoreState::Empty: return "Empty";
  }
  return "unnamed";
}

}  // namespace vsm
