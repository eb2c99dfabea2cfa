/// @file
/// Enumerations carried in STANAG 4586 messages, edition-neutral. Values are the wire values of
/// Edition 2.5 (and Edition 3 where it has the field); the sources are listed in
/// ../shared/spec/stanag4586.md section 4. A decoded field may hold a value that has no name here
/// (reserved or VSM-specific ranges): it is kept as is and to_string() returns "unnamed".
///
///     vsm::AltitudeType t = vsm::AltitudeType::Wgs84;
///     std::string_view s = vsm::to_string(t);  // "Wgs84"
#pragma once

#include <cstdint>

namespace vsm {

/// Altitude reference. Ed 3 calls value 3 "WGS-84 (geoid)".
enum class AltitudeType : std::uint8_t { Pressure = 0, Baro = 1, Agl = 2, Wgs84 = 3 };
/// Speed reference. Thrust (3) exists in Ed 3 only.
enum class SpeedType : std::uint8_t { Indicated = 0, True = 1, Ground = 2, Thrust = 3 };
/// Waypoint speed reference (#802): a speed or an arrival time.
enum class WaypointSpeedType : std::uint8_t { Indicated = 0, True = 1, Ground = 2, ArrivalTime = 3 };
/// Altitude command type (#43, #104, #3002).
enum class AltitudeCommandType : std::uint8_t {
  None = 0, Altitude = 1, VerticalSpeed = 2, RateLimitedAltitude = 3
};
/// Heading command type (#43, #104, #3002).
enum class HeadingCommandType : std::uint8_t {
  None = 0, Heading = 1, Course = 2, HeadingAndCourse = 3, Roll = 4, HeadingRate = 5
};
/// Loiter pattern (#41, #803). 0 is unused in the public sources; polygon loiters are not seen.
enum class LoiterType : std::uint8_t {
  Unspecified = 0, Circular = 1, Racetrack = 2, FigureEight = 3, Hover = 4
};
/// Loiter turn direction.
enum class LoiterDirection : std::uint8_t {
  VehicleDependent = 0, Clockwise = 1, CounterClockwise = 2, IntoTheWind = 3
};
/// Select Flight Path Control Mode (#42, #106), Ed 2.5 values as one public source orders them
/// [1 src]. 1, 3-10, 13, 14, 18 and 23-31 are reserved there.
enum class FlightPathControlMode : std::uint8_t {
  NoMode = 0, FlightDirector = 2, Waypoint = 11, Loiter = 12, Autopilot = 15,
  TerrainAvoidance = 16, NavAidSlaved = 17, AutolandEngage = 19, AutolandWaveOff = 20,
  Launch = 21, SlaveToSensor = 22
};
/// Mission Plan Mode (#800).
enum class MissionPlanMode : std::uint8_t {
  Unused = 0, ClearMission = 1, LoadMission = 2, DownloadMission = 3, DownloadSingleWaypoint = 4,
  CancelUploadDownload = 5
};
/// Mission Upload/Download Status (#900).
enum class MissionTransferStatus : std::uint8_t { InProgress = 0, Complete = 1, Aborted = 2 };
/// Waypoint turn type (#802).
enum class TurnType : std::uint8_t { ShortTurn = 0, Flyover = 1 };
/// Waypoint location type (#802): absolute latitude/longitude or relative x/y.
enum class LocationType : std::uint8_t { Absolute = 0, Relative = 1 };
/// Route type (#801).
enum class RouteType : std::uint8_t {
  Launch = 0, Approach = 1, Flight = 2, ContingencyA = 3, ContingencyB = 4
};
/// Engine command (#45, reported in #105).
enum class EngineCommandType : std::uint8_t { Stop = 0, Start = 1, Enable = 2 };
/// Engine status (#105).
enum class EngineStatus : std::uint8_t { Stopped = 0, Started = 1, Running = 2 };
/// Flight termination state (#46, #108).
enum class FlightTerminationState : std::uint8_t { Reset = 0, Arm = 1, Execute = 2 };
/// Air vehicle state (Ed 3 #3002). 5-9 reserved, 10-255 VSM specific.
enum class VehicleState : std::uint8_t {
  Unknown = 0, PowerUp = 1, PreStart = 2, PreLaunch = 3, LaunchAbort = 4
};
/// Controlled Station Mode in a CUCS Authorisation Request (#1).
enum class ControlledStationMode : std::uint8_t {
  Relinquish = 0, RequestControl = 1, OverrideControl = 2
};
/// Controlled Station Mode in a VSM Authorisation Response (#21).
enum class ControlStatus : std::uint8_t { NotInControl = 0, InControl = 1 };
/// Subsystem identifier (#1100, #1101, #1300) [1 src].
enum class SubsystemId : std::uint8_t {
  Engine = 0, Mechanical = 1, Electrical = 2, Comms = 3, PropulsionEnergy = 4, Navigation = 5,
  Payload = 6, Recovery = 7, EnvironmentalControl = 8, VsmStatus = 9, AirDataTerminal = 10,
  GroundDataTerminal = 11
};
/// Subsystem state and alert priority (#1100, #1101) [1 src].
enum class SubsystemState : std::uint8_t {
  NoStatus = 0, Nominal = 1, Caution = 2, Warning = 3, Emergency = 4, Failed = 5
};
/// Alert type (#1100) [1 src].
enum class AlertType : std::uint8_t {
  Clear = 0, NotClearableByOperator = 1, ClearableByOperator = 2, DisplayForFixedTime = 3
};
/// Field Configuration Request type (#1200) [1 src].
enum class FieldConfigurationRequestType : std::uint8_t {
  SingleField = 0, Loi2 = 1, Loi3 = 2, Loi4 = 3, Loi5 = 4, DataLink = 5, AbortConfiguration = 6
};
/// Payload type (#300). 51-255 are VSM specific.
enum class PayloadType : std::uint8_t {
  Unspecified = 0, Eo = 1, Ir = 2, EoIr = 3, Sar = 4, FixedCamera = 5, CommsRelay = 6,
  Dispensable = 7, Recorder = 8, PayloadBayDoor = 9, Cbrn = 10, Sms = 11
};

/// EO/IR System Operating Mode (#201 command) and System Operating Mode State (#302): the same
/// values, the state reading "stowed, off, caged, initialising, standby, active, calibrating".
/// Ed 2.5 values as one public source writes them (Java ordinals) [1 src]; the wire codes are a
/// codec option (PayloadEnumCodes).
enum class PayloadOperatingMode : std::uint8_t {
  Stow = 0, Off = 1, Cage = 2, Initialise = 3, Standby = 4, Active = 5, Calibrate = 6
};
/// Set EO Sensor Mode (#201) / EO Camera Status (#302) [1 src].
enum class EoCameraMode : std::uint8_t { BlackWhite = 0, Colour = 1 };
/// Set IR Polarity (#201) / IR Polarity Status (#302) [1 src].
enum class IrPolarity : std::uint8_t { BlackHot = 0, WhiteHot = 1 };
/// Image Output (#201) / Image Output State (#302): which sensor feeds the video [1 src].
enum class ImageOutput : std::uint8_t { None = 0, Eo = 1, Ir = 2, Both = 3 };
/// Set EO/IR Pointing Mode (#201) / Pointing Mode State (#302) [1 src].
enum class PayloadPointingMode : std::uint8_t {
  NoValue = 0,                     ///< No pointing mode given (keep the current one).
  AngleRelativeToVehicle = 1,      ///< #200 centreline azimuth/elevation, vehicle axes.
  SlewRateRelativeToVehicle = 2,   ///< #200 slew rates, vehicle axes.
  SlewRateRelativeToInertial = 3,  ///< #200 slew rates, stabilised in inertial space.
  LatLongSlaved = 4,               ///< Stare at the #200 latitude/longitude/altitude.
  TargetSlaved = 5                 ///< Track a target.
};
/// Set Zoom (#200) [1 src].
enum class ZoomCommand : std::uint8_t { UseFov = 0, NoChange = 1, ZoomIn = 2, ZoomOut = 3 };
/// Focus Type (#200) [1 src].
enum class FocusType : std::uint8_t { Auto = 0, Manual = 1 };
/// Station Door (#300): whether the station has a door [U values].
enum class StationDoor : std::uint8_t { No = 0, Yes = 1 };
/// Payload Bay Doors (#206 command) / Payload Bay Door Status (#308) [U values].
enum class PayloadBayDoor : std::uint8_t { Closed = 0, Open = 1 };

/// @return the enumerator name, or "unnamed" for a value without a name.
const char* to_string(AltitudeType v);
const char* to_string(SpeedType v);                      ///< @copydoc to_string(AltitudeType)
const char* to_string(WaypointSpeedType v);              ///< @copydoc to_string(AltitudeType)
const char* to_string(AltitudeCommandType v);            ///< @copydoc to_string(AltitudeType)
const char* to_string(HeadingCommandType v);             ///< @copydoc to_string(AltitudeType)
const char* to_string(LoiterType v);                     ///< @copydoc to_string(AltitudeType)
const char* to_string(LoiterDirection v);                ///< @copydoc to_string(AltitudeType)
const char* to_string(FlightPathControlMode v);          ///< @copydoc to_string(AltitudeType)
const char* to_string(MissionPlanMode v);                ///< @copydoc to_string(AltitudeType)
const char* to_string(MissionTransferStatus v);          ///< @copydoc to_string(AltitudeType)
const char* to_string(TurnType v);                       ///< @copydoc to_string(AltitudeType)
const char* to_string(LocationType v);                   ///< @copydoc to_string(AltitudeType)
const char* to_string(RouteType v);                      ///< @copydoc to_string(AltitudeType)
const char* to_string(EngineCommandType v);              ///< @copydoc to_string(AltitudeType)
const char* to_string(EngineStatus v);                   ///< @copydoc to_string(AltitudeType)
const char* to_string(FlightTerminationState v);         ///< @copydoc to_string(AltitudeType)
const char* to_string(VehicleState v);                   ///< @copydoc to_string(AltitudeType)
const char* to_string(ControlledStationMode v);          ///< @copydoc to_string(AltitudeType)
const char* to_string(ControlStatus v);                  ///< @copydoc to_string(AltitudeType)
const char* to_string(SubsystemId v);                    ///< @copydoc to_string(AltitudeType)
const char* to_string(SubsystemState v);                 ///< @copydoc to_string(AltitudeType)
const char* to_string(AlertType v);                      ///< @copydoc to_string(AltitudeType)
const char* to_string(FieldConfigurationRequestType v);  ///< @copydoc to_string(AltitudeType)
const char* to_string(PayloadType v);                    ///< @copydoc to_string(AltitudeType)
const char* to_string(PayloadOperatingMode v);           ///< @copydoc to_string(AltitudeType)
const char* to_string(EoCameraMode v);                   ///< @copydoc to_string(AltitudeType)
const char* to_string(IrPolarity v);                     ///< @copydoc to_string(AltitudeType)
const char* to_string(ImageOutput v);                    ///< @copydoc to_string(AltitudeType)
const char* to_string(PayloadPointingMode v);            ///< @copydoc to_string(AltitudeType)
const char* to_string(ZoomCommand v);                    ///< @copydoc to_string(AltitudeType)
const char* to_string(FocusType v);                      ///< @copydoc to_string(AltitudeType)
const char* to_string(StationDoor v);                    ///< @copydoc to_string(AltitudeType)
const char* to_string(PayloadBayDoor v);                 ///< @copydoc to_string(AltitudeType)

}  // namespace vsm
