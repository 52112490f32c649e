#pragma once
// The DISCON library's input file (ServoDyn's DLL_InFile, Bladed's
// "external controller parameters"): which law, its parameter file, the
// turbine it controls, and what the library writes. config/discon/ has one
// per turbine and law. Every problem is a config::ConfigError naming the
// file, the line and the key.

#include <string>

#include "windpitch/discon/bus_bridge.hpp"

namespace windpitch::discon {

struct DisconSettings {
  std::string file;          // this file
  std::string law;           // mnacc, mnacc_as_printed, pi, gspi ("" in bridge mode)
  std::string law_file;      // the law's parameters (config/controller/*.yaml; "" in bridge mode)
  std::string turbine_file;  // the turbine's constants (config/turbine/*.yaml)
  // The sample time [s] the law is designed for; the host's communication
  // interval (record 3, ServoDyn's DLL_DT) must equal it. 0: the turbine
  // file's simulation.sample_time_s.
  double sample_time_s = 0;
  bool torque_demand = true;  // record 47: the torque the turbine file's converter sets
  bool signals_csv = false;   // the law's signals to OUTNAME.windpitch.csv
  // Bridge mode (a `bridge` map): no law here; the windpitch controller
  // service answers each call over DDS.
  BridgeSettings bridge;
};

DisconSettings load_discon_settings(const std::string& path);

}  // namespace windpitch::discon
