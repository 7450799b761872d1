<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<component type="desktop-application">
  <id>io.github.pdm_station</id>
  <name>PDM Station</name>
  <summary>Replan a UAV mission after a motor fault</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <description>
    <p>
      PDM Station is a ground-station tool for prognostic decision making: after an in-flight motor fault
      is diagnosed it predicts how the battery, the motor temperatures and the energy and health indices
      evolve along candidate routes, and replans the mission to collect the most reward while still bringing
      the aircraft home.
    </p>
    <ul>
      <li>Edit waypoints, rewards and faults on a map and in tables, with undo and redo</li>
      <li>Run exact and anytime planners off the user-interface thread, with progress and cancel</li>
      <li>Compare the predicted curves of candidate routes against the 70 °C motor limit</li>
    </ul>
  </description>
  <launchable type="desktop-id">pdm-station.desktop</launchable>
  <provides>
    <binary>pdm-station</binary>
    <binary>pdm</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>First package: the desktop application and the command line, with the paper's scenarios.</p>
      </description>
    </release>
  </releases>
</component>
