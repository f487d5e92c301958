// The CMASI version 3 tables.  They state the wire layout of the series (names,
// field types, order and declared defaults), as needed to interoperate with
// OpenAMASE; tests/lmcp_test.cc checks them against the series definition
// (CMASI.xml) when the shared reference data is present.
#include "lmcp/schema.h"

#include <cassert>
#include <memory>

namespace mtmr {
namespace lmcp {
namespace {

const EnumEntry kEnumEntries[] = {
    {"AllAny", 0},
    {"EO", 1},
    {"LWIR", 2},
    {"SWIR", 3},
    {"MWIR", 4},
    {"Other", 5},
    {"Waypoint", 0},
    {"Loiter", 1},
    {"FlightDirector", 2},
    {"TargetTrack", 3},
    {"FollowLeader", 4},
    {"LostComm", 5},
    {"Continuous", 0},
    {"Discrete", 1},
    {"Unknown", 0},
    {"AirVehicleRelativeAngle", 1},
    {"AirVehicleRelativeSlewRate", 2},
    {"LatLonSlaved", 3},
    {"InertialRelativeSlewRate", 4},
    {"Scan", 5},
    {"Stowed", 6},
    {"Physical", 1},
    {"Regulatory", 2},
    {"Acoustic", 3},
    {"Threat", 4},
    {"Visual", 5},
    {"VehicleDefault", 0},
    {"Circular", 1},
    {"Racetrack", 2},
    {"FigureEight", 3},
    {"Hover", 4},
    {"VehicleDefault", 0},
    {"CounterClockwise", 1},
    {"Clockwise", 2},
    {"Information", 0},
    {"Warning", 1},
    {"Error", 2},
    {"Stopped", 0},
    {"Running", 1},
    {"Paused", 2},
    {"Reset", 3},
    {"Airspeed", 0},
    {"Groundspeed", 1},
    {"TurnShort", 0},
    {"FlyOver", 1},
    {"Pending", 0},
    {"Approved", 1},
    {"InProcess", 2},
    {"Executed", 3},
    {"Cancelled", 4},
    {"AGL", 0},
    {"MSL", 1},
    {"SinglePass", 0},
    {"ReverseCourse", 1},
    {"Loop", 2},
    {"RequestWaypoints", 0},
    {"AddWaypoints", 1},
    {"ClearWaypoints", 2},
    {"ReportWaypoints", 3},
};
const EnumInfo kEnums[] = {
    {"WavelengthBand", 0, 6},      {"NavigationMode", 6, 6},     {"FOVOperationMode", 12, 2},
    {"GimbalPointingMode", 14, 7}, {"ZoneAvoidanceType", 21, 5}, {"LoiterType", 26, 5},
    {"LoiterDirection", 31, 3},    {"ServiceStatusType", 34, 3}, {"SimulationStatusType", 37, 4},
    {"SpeedType", 41, 2},          {"TurnType", 43, 2},          {"CommandStatusType", 45, 5},
    {"AltitudeType", 50, 2},       {"TravelMode", 52, 3},        {"WaypointTransferMode", 55, 4},
};
const FieldInfo kFields[] = {
    {"Key", FieldKind::kString, -1, false, ""},
    {"Value", FieldKind::kString, -1, false, ""},
    {"Latitude", FieldKind::kReal64, -1, false, ""},
    {"Longitude", FieldKind::kReal64, -1, false, ""},
    {"Altitude", FieldKind::kReal32, -1, false, ""},
    {"AltitudeType", FieldKind::kEnum, 12, false, "MSL"},
    {"PayloadID", FieldKind::kInt64, -1, false, ""},
    {"PayloadID", FieldKind::kInt64, -1, false, ""},
    {"PayloadKind", FieldKind::kString, -1, false, ""},
    {"Parameters", FieldKind::kStruct, 2, true, ""},
    {"PayloadID", FieldKind::kInt64, -1, false, ""},
    {"Parameters", FieldKind::kStruct, 2, true, ""},
    {"AssociatedTaskList", FieldKind::kInt64, -1, true, ""},
    {"TaskID", FieldKind::kInt64, -1, false, ""},
    {"Label", FieldKind::kString, -1, false, ""},
    {"EligibleEntities", FieldKind::kInt64, -1, true, ""},
    {"RevisitRate", FieldKind::kReal32, -1, false, "0"},
    {"Parameters", FieldKind::kStruct, 2, true, ""},
    {"Priority", FieldKind::kByte, -1, false, "0"},
    {"Required", FieldKind::kBool, -1, false, "true"},
    {"DesiredWavelengthBands", FieldKind::kEnum, 0, true, "AllAny"},
    {"DwellTime", FieldKind::kInt64, -1, false, ""},
    {"GroundSampleDistance", FieldKind::kReal32, -1, false, ""},
    {"ZoneID", FieldKind::kInt64, -1, false, ""},
    {"MinAltitude", FieldKind::kReal32, -1, false, ""},
    {"MinAltitudeType", FieldKind::kEnum, 12, false, "AGL"},
    {"MaxAltitude", FieldKind::kReal32, -1, false, ""},
    {"MaxAltitudeType", FieldKind::kEnum, 12, false, "MSL"},
    {"AffectedAircraft", FieldKind::kInt64, -1, true, ""},
    {"StartTime", FieldKind::kInt64, -1, false, ""},
    {"EndTime", FieldKind::kInt64, -1, false, ""},
    {"Padding", FieldKind::kReal32, -1, false, "0"},
    {"Label", FieldKind::kString, -1, false, ""},
    {"Boundary", FieldKind::kStruct, 1, false, ""},
    {"ID", FieldKind::kInt64, -1, false, ""},
    {"Affiliation", FieldKind::kString, -1, false, "Unknown"},
    {"EntityType", FieldKind::kString, -1, false, ""},
    {"Label", FieldKind::kString, -1, false, ""},
    {"NominalSpeed", FieldKind::kReal32, -1, false, ""},
    {"NominalAltitude", FieldKind::kReal32, -1, false, "0.0"},
    {"NominalAltitudeType", FieldKind::kEnum, 12, false, "AGL"},
    {"PayloadConfigurationList", FieldKind::kStruct, 5, true, ""},
    {"Info", FieldKind::kStruct, 2, true, ""},
    {"Name", FieldKind::kString, -1, false, ""},
    {"Airspeed", FieldKind::kReal32, -1, false, ""},
    {"PitchAngle", FieldKind::kReal32, -1, false, ""},
    {"VerticalSpeed", FieldKind::kReal32, -1, false, ""},
    {"MaxBankAngle", FieldKind::kReal32, -1, false, ""},
    {"EnergyRate", FieldKind::kReal32, -1, false, ""},
    {"MinimumSpeed", FieldKind::kReal32, -1, false, ""},
    {"MaximumSpeed", FieldKind::kReal32, -1, false, ""},
    {"NominalFlightProfile", FieldKind::kStruct, 12, false, ""},
    {"AlternateFlightProfiles", FieldKind::kStruct, 12, true, ""},
    {"AvailableLoiterTypes", FieldKind::kEnum, 5, true, ""},
    {"AvailableTurnTypes", FieldKind::kEnum, 10, true, ""},
    {"MinimumAltitude", FieldKind::kReal32, -1, false, "0"},
    {"MinAltitudeType", FieldKind::kEnum, 12, false, "AGL"},
    {"MaximumAltitude", FieldKind::kReal32, -1, false, "1000000"},
    {"MaxAltitudeType", FieldKind::kEnum, 12, false, "MSL"},
    {"ID", FieldKind::kInt64, -1, false, ""},
    {"u", FieldKind::kReal32, -1, false, ""},
    {"v", FieldKind::kReal32, -1, false, ""},
    {"w", FieldKind::kReal32, -1, false, ""},
    {"udot", FieldKind::kReal32, -1, false, ""},
    {"vdot", FieldKind::kReal32, -1, false, ""},
    {"wdot", FieldKind::kReal32, -1, false, ""},
    {"Heading", FieldKind::kReal32, -1, false, ""},
    {"Pitch", FieldKind::kReal32, -1, false, ""},
    {"Roll", FieldKind::kReal32, -1, false, ""},
    {"p", FieldKind::kReal32, -1, false, ""},
    {"q", FieldKind::kReal32, -1, false, ""},
    {"r", FieldKind::kReal32, -1, false, ""},
    {"Course", FieldKind::kReal32, -1, false, ""},
    {"Groundspeed", FieldKind::kReal32, -1, false, ""},
    {"Location", FieldKind::kStruct, 3, false, ""},
    {"EnergyAvailable", FieldKind::kReal32, -1, false, ""},
    {"ActualEnergyRate", FieldKind::kReal32, -1, false, ""},
    {"PayloadStateList", FieldKind::kStruct, 6, true, ""},
    {"CurrentWaypoint", FieldKind::kInt64, -1, false, ""},
    {"CurrentCommand", FieldKind::kInt64, -1, false, ""},
    {"Mode", FieldKind::kEnum, 1, false, ""},
    {"AssociatedTasks", FieldKind::kInt64, -1, true, ""},
    {"Time", FieldKind::kInt64, -1, false, ""},
    {"Info", FieldKind::kStruct, 2, true, ""},
    {"Airspeed", FieldKind::kReal32, -1, false, ""},
    {"VerticalSpeed", FieldKind::kReal32, -1, false, ""},
    {"WindSpeed", FieldKind::kReal32, -1, false, ""},
    {"WindDirection", FieldKind::kReal32, -1, false, ""},
    {"AzimuthCenterline", FieldKind::kReal32, -1, false, ""},
    {"VerticalCenterline", FieldKind::kReal32, -1, false, ""},
    {"AzimuthExtent", FieldKind::kReal32, -1, false, ""},
    {"VerticalExtent", FieldKind::kReal32, -1, false, ""},
    {"SearchArea", FieldKind::kStruct, 1, false, ""},
    {"ViewAngleList", FieldKind::kStruct, 16, true, ""},
    {"HorizontalFieldOfView", FieldKind::kReal32, -1, false, ""},
    {"SupportedWavelengthBand", FieldKind::kEnum, 0, false, "EO"},
    {"FieldOfViewMode", FieldKind::kEnum, 2, false, ""},
    {"MinHorizontalFieldOfView", FieldKind::kReal32, -1, false, ""},
    {"MaxHorizontalFieldOfView", FieldKind::kReal32, -1, false, ""},
    {"DiscreteHorizontalFieldOfViewList", FieldKind::kReal32, -1, true, ""},
    {"VideoStreamHorizontalResolution", FieldKind::kUInt32, -1, false, ""},
    {"VideoStreamVerticalResolution", FieldKind::kUInt32, -1, false, ""},
    {"PointingMode", FieldKind::kEnum, 3, false, "Unknown"},
    {"Azimuth", FieldKind::kReal32, -1, false, ""},
    {"Elevation", FieldKind::kReal32, -1, false, ""},
    {"Rotation", FieldKind::kReal32, -1, false, ""},
    {"HorizontalFieldOfView", FieldKind::kReal32, -1, false, ""},
    {"VerticalFieldOfView", FieldKind::kReal32, -1, false, ""},
    {"Footprint", FieldKind::kStruct, 3, true, ""},
    {"Centerpoint", FieldKind::kStruct, 3, false, "null"},
    {"CenterPoint", FieldKind::kStruct, 3, false, ""},
    {"Radius", FieldKind::kReal32, -1, false, ""},
    {"Azimuth", FieldKind::kReal32, -1, false, ""},
    {"Elevation", FieldKind::kReal32, -1, false, ""},
    {"Rotation", FieldKind::kReal32, -1, false, ""},
    {"SupportedPointingModes", FieldKind::kEnum, 3, true, ""},
    {"MinAzimuth", FieldKind::kReal32, -1, false, "-180"},
    {"MaxAzimuth", FieldKind::kReal32, -1, false, "180"},
    {"IsAzimuthClamped", FieldKind::kBool, -1, false, "false"},
    {"MinElevation", FieldKind::kReal32, -1, false, "-180"},
    {"MaxElevation", FieldKind::kReal32, -1, false, "180"},
    {"IsElevationClamped", FieldKind::kBool, -1, false, "false"},
    {"MinRotation", FieldKind::kReal32, -1, false, "0"},
    {"MaxRotation", FieldKind::kReal32, -1, false, "0"},
    {"IsRotationClamped", FieldKind::kBool, -1, false, "true"},
    {"MaxAzimuthSlewRate", FieldKind::kReal32, -1, false, ""},
    {"MaxElevationSlewRate", FieldKind::kReal32, -1, false, ""},
    {"MaxRotationRate", FieldKind::kReal32, -1, false, ""},
    {"ContainedPayloadList", FieldKind::kInt64, -1, true, ""},
    {"AzimuthSlewRate", FieldKind::kReal32, -1, false, ""},
    {"ElevationSlewRate", FieldKind::kReal32, -1, false, ""},
    {"StartAzimuth", FieldKind::kReal32, -1, false, ""},
    {"EndAzimuth", FieldKind::kReal32, -1, false, ""},
    {"StartElevation", FieldKind::kReal32, -1, false, ""},
    {"EndElevation", FieldKind::kReal32, -1, false, ""},
    {"Cycles", FieldKind::kUInt32, -1, false, ""},
    {"Starepoint", FieldKind::kStruct, 3, false, ""},
    {"Duration", FieldKind::kInt64, -1, false, ""},
    {"PointingMode", FieldKind::kEnum, 3, false, ""},
    {"Azimuth", FieldKind::kReal32, -1, false, ""},
    {"Elevation", FieldKind::kReal32, -1, false, ""},
    {"Rotation", FieldKind::kReal32, -1, false, ""},
    {"WaypointNumber", FieldKind::kInt64, -1, false, ""},
    {"ZoneType", FieldKind::kEnum, 4, false, ""},
    {"PointList", FieldKind::kStruct, 3, true, ""},
    {"ViewAngleList", FieldKind::kStruct, 16, true, ""},
    {"UseInertialViewAngles", FieldKind::kBool, -1, false, "false"},
    {"LoiterType", FieldKind::kEnum, 5, false, "VehicleDefault"},
    {"Radius", FieldKind::kReal32, -1, false, ""},
    {"Axis", FieldKind::kReal32, -1, false, "0"},
    {"Length", FieldKind::kReal32, -1, false, ""},
    {"Direction", FieldKind::kEnum, 6, false, "VehicleDefault"},
    {"Duration", FieldKind::kInt64, -1, false, ""},
    {"Airspeed", FieldKind::kReal32, -1, false, ""},
    {"Location", FieldKind::kStruct, 3, false, ""},
    {"DesiredAction", FieldKind::kStruct, 33, false, ""},
    {"Number", FieldKind::kInt64, -1, false, ""},
    {"NextWaypoint", FieldKind::kInt64, -1, false, ""},
    {"Speed", FieldKind::kReal32, -1, false, ""},
    {"SpeedType", FieldKind::kEnum, 9, false, ""},
    {"ClimbRate", FieldKind::kReal32, -1, false, ""},
    {"TurnType", FieldKind::kEnum, 10, false, "TurnShort"},
    {"VehicleActionList", FieldKind::kStruct, 7, true, ""},
    {"ContingencyWaypointA", FieldKind::kInt64, -1, false, "0"},
    {"ContingencyWaypointB", FieldKind::kInt64, -1, false, "0"},
    {"AssociatedTasks", FieldKind::kInt64, -1, true, ""},
    {"WaypointList", FieldKind::kStruct, 35, true, ""},
    {"FirstWaypoint", FieldKind::kInt64, -1, false, ""},
    {"Position", FieldKind::kStruct, 3, false, ""},
    {"UseAltitude", FieldKind::kBool, -1, false, "true"},
    {"Signals", FieldKind::kStruct, 2, true, ""},
    {"ID", FieldKind::kInt64, -1, false, ""},
    {"KeepInAreas", FieldKind::kInt64, -1, true, ""},
    {"KeepOutAreas", FieldKind::kInt64, -1, true, ""},
    {"EntityList", FieldKind::kInt64, -1, true, ""},
    {"TaskList", FieldKind::kInt64, -1, true, ""},
    {"TaskRelationships", FieldKind::kString, -1, false, ""},
    {"OperatingRegion", FieldKind::kInt64, -1, false, ""},
    {"RedoAllTasks", FieldKind::kBool, -1, false, "false"},
    {"SearchLocation", FieldKind::kStruct, 3, false, ""},
    {"StandoffDistance", FieldKind::kReal32, -1, false, "0"},
    {"ViewAngleList", FieldKind::kStruct, 16, true, ""},
    {"BoundaryPoints", FieldKind::kStruct, 3, true, ""},
    {"CenterPoint", FieldKind::kStruct, 3, false, ""},
    {"Width", FieldKind::kReal32, -1, false, ""},
    {"Height", FieldKind::kReal32, -1, false, ""},
    {"Rotation", FieldKind::kReal32, -1, false, "0"},
    {"TaskList", FieldKind::kInt64, -1, true, ""},
    {"PercentComplete", FieldKind::kReal32, -1, false, ""},
    {"Info", FieldKind::kStruct, 2, true, ""},
    {"StatusType", FieldKind::kEnum, 7, false, ""},
    {"State", FieldKind::kEnum, 8, false, ""},
    {"StartTime", FieldKind::kInt64, -1, false, ""},
    {"ScenarioTime", FieldKind::kInt64, -1, false, ""},
    {"RealTimeMultiple", FieldKind::kReal32, -1, false, ""},
    {"Parameters", FieldKind::kStruct, 2, true, ""},
    {"CommandID", FieldKind::kInt64, -1, false, ""},
    {"VehicleID", FieldKind::kInt64, -1, false, ""},
    {"VehicleActionList", FieldKind::kStruct, 7, true, ""},
    {"Status", FieldKind::kEnum, 11, false, ""},
    {"VideoStreamID", FieldKind::kInt32, -1, false, ""},
    {"ActiveSensor", FieldKind::kInt32, -1, false, ""},
    {"AvailableSensorList", FieldKind::kInt64, -1, true, ""},
    {"ActiveSensor", FieldKind::kInt64, -1, false, ""},
    {"MissionCommandList", FieldKind::kStruct, 36, true, ""},
    {"VehicleCommandList", FieldKind::kStruct, 47, true, ""},
    {"Info", FieldKind::kStruct, 2, true, ""},
    {"ZoneList", FieldKind::kInt64, -1, true, ""},
    {"EntityList", FieldKind::kInt64, -1, true, ""},
    {"Speed", FieldKind::kReal32, -1, false, ""},
    {"SpeedType", FieldKind::kEnum, 9, false, "Airspeed"},
    {"Heading", FieldKind::kReal32, -1, false, ""},
    {"Altitude", FieldKind::kReal32, -1, false, ""},
    {"AltitudeType", FieldKind::kEnum, 12, false, "MSL"},
    {"ClimbRate", FieldKind::kReal32, -1, false, ""},
    {"Area", FieldKind::kStruct, 10, false, "null"},
    {"WindSpeed", FieldKind::kReal32, -1, false, ""},
    {"WindDirection", FieldKind::kReal32, -1, false, ""},
    {"Visibility", FieldKind::kReal32, -1, false, ""},
    {"CloudCeiling", FieldKind::kReal32, -1, false, ""},
    {"CloudCoverage", FieldKind::kReal32, -1, false, ""},
    {"FirstWaypoint", FieldKind::kInt64, -1, false, ""},
    {"WaypointList", FieldKind::kStruct, 57, true, ""},
    {"StartTime", FieldKind::kInt64, -1, false, "0"},
    {"StopTime", FieldKind::kInt64, -1, false, "0"},
    {"RepeatMode", FieldKind::kEnum, 13, false, "SinglePass"},
    {"PauseTime", FieldKind::kInt64, -1, false, "0"},
    {"Location", FieldKind::kStruct, 3, false, "null"},
    {"EntityID", FieldKind::kInt64, -1, false, ""},
    {"Waypoints", FieldKind::kStruct, 35, true, ""},
    {"TransferMode", FieldKind::kEnum, 14, false, "AddWaypoints"},
    {"PayloadID", FieldKind::kInt64, -1, false, ""},
};
const StructInfo kStructs[] = {
    {"", 0, 0, 0},  // Type numbers start at 1.
    {"AbstractGeometry", 0, 0, 0},
    {"KeyValuePair", 0, 0, 2},
    {"Location3D", 0, 2, 4},
    {"PayloadAction", 7, 6, 1},
    {"PayloadConfiguration", 0, 7, 3},
    {"PayloadState", 0, 10, 2},
    {"VehicleAction", 0, 12, 1},
    {"Task", 0, 13, 7},
    {"SearchTask", 8, 20, 3},
    {"AbstractZone", 0, 23, 11},
    {"EntityConfiguration", 0, 34, 9},
    {"FlightProfile", 0, 43, 6},
    {"AirVehicleConfiguration", 11, 49, 10},
    {"EntityState", 0, 59, 25},
    {"AirVehicleState", 14, 84, 4},
    {"Wedge", 0, 88, 4},
    {"AreaSearchTask", 9, 92, 2},
    {"CameraAction", 4, 94, 1},
    {"CameraConfiguration", 5, 95, 7},
    {"GimballedPayloadState", 6, 102, 4},
    {"CameraState", 20, 106, 4},
    {"Circle", 1, 110, 2},
    {"GimbalAngleAction", 4, 112, 3},
    {"GimbalConfiguration", 5, 115, 14},
    {"GimbalScanAction", 4, 129, 7},
    {"GimbalStareAction", 4, 136, 2},
    {"GimbalState", 6, 138, 4},
    {"GoToWaypointAction", 32, 142, 1},
    {"KeepInZone", 10, 143, 0},
    {"KeepOutZone", 10, 143, 1},
    {"LineSearchTask", 9, 144, 3},
    {"NavigationAction", 7, 147, 0},
    {"LoiterAction", 32, 147, 8},
    {"LoiterTask", 8, 155, 1},
    {"Waypoint", 3, 156, 10},
    {"MissionCommand", 47, 166, 2},
    {"MustFlyTask", 8, 168, 2},
    {"OperatorSignal", 0, 170, 1},
    {"OperatingRegion", 0, 171, 3},
    {"AutomationRequest", 0, 174, 5},
    {"PointSearchTask", 9, 179, 3},
    {"Polygon", 1, 182, 1},
    {"Rectangle", 1, 183, 4},
    {"RemoveTasks", 0, 187, 1},
    {"ServiceStatus", 0, 188, 3},
    {"SessionStatus", 0, 191, 5},
    {"VehicleActionCommand", 0, 196, 4},
    {"VideoStreamAction", 7, 200, 2},
    {"VideoStreamConfiguration", 5, 202, 1},
    {"VideoStreamState", 6, 203, 1},
    {"AutomationResponse", 0, 204, 3},
    {"RemoveZones", 0, 207, 1},
    {"RemoveEntities", 0, 208, 1},
    {"FlightDirectorAction", 32, 209, 6},
    {"WeatherReport", 0, 215, 6},
    {"FollowPathCommand", 47, 221, 5},
    {"PathWaypoint", 35, 226, 1},
    {"StopMovementAction", 7, 227, 1},
    {"WaypointTransfer", 0, 228, 3},
    {"PayloadStowAction", 0, 231, 1},
};

constexpr int kStructTableSize = sizeof(kStructs) / sizeof(kStructs[0]);
constexpr int kEnumTableSize = sizeof(kEnums) / sizeof(kEnums[0]);

struct FieldTables {
  std::vector<std::vector<const FieldInfo*>> all_fields;  // By type number.
};

const FieldTables& Tables() {
  static const FieldTables* const tables = [] {
    auto result = std::make_unique<FieldTables>();
    result->all_fields.resize(kStructTableSize);
    for (uint32_t type = 1; type < static_cast<uint32_t>(kStructTableSize); ++type) {
      std::vector<uint32_t> chain;
      for (uint32_t t = type; t != 0; t = kStructs[t].parent) chain.push_back(t);
      std::vector<const FieldInfo*>& fields = result->all_fields[type];
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const StructInfo& info = kStructs[*it];
        for (int i = 0; i < info.field_count; ++i) {
          fields.push_back(&kFields[info.first_field + i]);
        }
      }
    }
    return result.release();
  }();
  return *tables;
}

}  // namespace

const char* FieldKindName(FieldKind kind) {
  switch (kind) {
    case FieldKind::kBool:
      return "bool";
    case FieldKind::kByte:
      return "byte";
    case FieldKind::kChar:
      return "char";
    case FieldKind::kInt16:
      return "int16";
    case FieldKind::kUInt16:
      return "uint16";
    case FieldKind::kInt32:
      return "int32";
    case FieldKind::kUInt32:
      return "uint32";
    case FieldKind::kInt64:
      return "int64";
    case FieldKind::kReal32:
      return "real32";
    case FieldKind::kReal64:
      return "real64";
    case FieldKind::kString:
      return "string";
    case FieldKind::kEnum:
      return "enum";
    case FieldKind::kStruct:
      return "struct";
  }
  return "?";
}

uint32_t StructCount() { return kStructTableSize - 1; }

const StructInfo* FindStruct(uint32_t type) {
  if (type == 0 || type >= static_cast<uint32_t>(kStructTableSize)) return nullptr;
  return &kStructs[type];
}

uint32_t FindStructByName(std::string_view name) {
  for (uint32_t type = 1; type < static_cast<uint32_t>(kStructTableSize); ++type) {
    if (name == kStructs[type].name) return type;
  }
  return 0;
}

const std::vector<const FieldInfo*>& AllFields(uint32_t type) {
  assert(FindStruct(type) != nullptr);
  return Tables().all_fields[type];
}

int FieldIndex(uint32_t type, std::string_view name) {
  const std::vector<const FieldInfo*>& fields = AllFields(type);
  for (size_t i = 0; i < fields.size(); ++i) {
    if (name == fields[i]->name) return static_cast<int>(i);
  }
  return -1;
}

bool IsSubtypeOf(uint32_t type, uint32_t base) {
  for (const StructInfo* info = FindStruct(type); info != nullptr;
       info = FindStruct(info->parent)) {
    if (type == base) return true;
    type = info->parent;
  }
  return false;
}

int EnumCount() { return kEnumTableSize; }

const EnumInfo& Enum(int index) {
  assert(index >= 0 && index < kEnumTableSize);
  return kEnums[index];
}

const EnumEntry& EnumEntryAt(int enum_index, int entry) {
  const EnumInfo& info = Enum(enum_index);
  assert(entry >= 0 && entry < info.entry_count);
  return kEnumEntries[info.first_entry + entry];
}

std::optional<int32_t> EnumValue(int enum_index, std::string_view name) {
  const EnumInfo& info = Enum(enum_index);
  for (int i = 0; i < info.entry_count; ++i) {
    if (name == kEnumEntries[info.first_entry + i].name) {
      return kEnumEntries[info.first_entry + i].value;
    }
  }
  return std::nullopt;
}

const char* EnumName(int enum_index, int32_t value) {
  const EnumInfo& info = Enum(enum_index);
  for (int i = 0; i < info.entry_count; ++i) {
    if (kEnumEntries[info.first_entry + i].value == value) {
      return kEnumEntries[info.first_entry + i].name;
    }
  }
  return nullptr;
}

}  // namespace lmcp
}  // namespace mtmr
