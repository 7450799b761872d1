// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The MAVLink mission commands and frames (common.xml: MAV_CMD, MAV_FRAME) that route export and import
// use; values are fixed by the MAVLink standard. Constants only.

namespace pdm {

inline constexpr int kMavCmdNavWaypoint = 16;
inline constexpr int kMavCmdNavLoiterUnlimited = 17;
inline constexpr int kMavCmdNavLoiterTurns = 18;
inline constexpr int kMavCmdNavLoiterTime = 19;
inline constexpr int kMavCmdNavReturnToLaunch = 20;
inline constexpr int kMavCmdNavLand = 21;
inline constexpr int kMavCmdNavTakeoff = 22;
inline constexpr int kMavCmdNavLoiterToAlt = 31;
inline constexpr int kMavCmdNavSplineWaypoint = 82;
inline constexpr int kMavCmdDoChangeSpeed =
    178;  // param1 speed type (0 airspeed, 1 ground speed), param2 m/s

inline constexpr int kSpeedTypeAirspeed = 0;
inline constexpr int kSpeedTypeGroundSpeed = 1;

inline constexpr int kMavFrameGlobal = 0;             // altitude AMSL
inline constexpr int kMavFrameMission = 2;            // no position (return-to-launch)
inline constexpr int kMavFrameGlobalRelativeAlt = 3;  // altitude relative to home
inline constexpr int kMavFrameGlobalInt = 5;
inline constexpr int kMavFrameGlobalRelativeAltInt = 6;
inline constexpr int kMavFrameGlobalTerrainAlt = 10;
inline constexpr int kMavFrameGlobalTerrainAltInt = 11;

}  // namespace pdm
