<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch's DDS Security permissions: one grant per identity, matched
     by the subject of its certificate (scripts/make-security makes them with
     these subjects). Signed by the permissions CA into permissions.p7s.
     Everything not allowed is denied. Only controllers write PitchCommand
     and ControllerState, only the plant Measurement and PlantTruth, only the
     operator FaultCommand and AlarmAck, only the monitor Alarm and
     MonitorReport. Every identity may read ServiceStatus (who is on the
     bus: `windpitch health` probes with the service's own identity). Validity: the dates below; renew before not_after
     (docs/security.md, rotation). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- the turbine: publishes its measurements and true state, takes pitch commands and fault orders -->
    <grant name="windpitch_plant">
      <subject_name>CN=windpitch-plant</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>windpitch/Measurement</topic><topic>windpitch/PlantTruth</topic><topic>windpitch/ServiceStatus</topic></topics></publish>
        <subscribe><topics><topic>windpitch/PitchCommand</topic><topic>windpitch/FaultCommand</topic><topic>windpitch/ServiceStatus</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- a controller (primary or standby): answers measurements with pitch commands -->
    <grant name="windpitch_controller">
      <subject_name>CN=windpitch-controller</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>windpitch/PitchCommand</topic><topic>windpitch/ControllerState</topic><topic>windpitch/ServiceStatus</topic></topics></publish>
        <subscribe><topics><topic>windpitch/Measurement</topic><topic>windpitch/ServiceStatus</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the monitor: watches every stream, raises alarms, takes acknowledgements -->
    <grant name="windpitch_monitor">
      <subject_name>CN=windpitch-monitor</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>windpitch/Alarm</topic><topic>windpitch/MonitorReport</topic><topic>windpitch/ServiceStatus</topic></topics></publish>
        <subscribe><topics><topic>windpitch/Measurement</topic><topic>windpitch/PlantTruth</topic><topic>windpitch/PitchCommand</topic><topic>windpitch/ControllerState</topic><topic>windpitch/AlarmAck</topic><topic>windpitch/ServiceStatus</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the operator: the console, windpitch inject, alarms --ack and echo (reads everything) -->
    <grant name="windpitch_operator">
      <subject_name>CN=windpitch-operator</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>windpitch/FaultCommand</topic><topic>windpitch/AlarmAck</topic><topic>windpitch/ServiceStatus</topic></topics></publish>
        <subscribe><topics><topic>windpitch/*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- an authenticated participant with no part in the loop (a test's stranger with valid
         credentials): it may announce itself, and nothing else -->
    <grant name="windpitch_guest">
      <subject_name>CN=windpitch-guest</subject_name>
      <validity><not_before>2025-01-01T00:00:00</not_before><not_after>2035-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>windpitch/ServiceStatus</topic></topics></publish>
        <subscribe><topics><topic>windpitch/ServiceStatus</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
