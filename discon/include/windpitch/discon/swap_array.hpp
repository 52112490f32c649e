#pragma once
// The Bladed-style DISCON interface: the records of the swap array the host
// (OpenFAST's ServoDyn, Bladed) and a controller library exchange, by their
// 1-based numbers as the Bladed User Manual, Appendix A, and ServoDyn's
// BladedInterface.f90 (Fill_avrSWAP, Retrieve_avrSWAP) number them.
// Single precision, SI units (angles in rad).

#include <cstddef>

namespace windpitch::discon {

// void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE,
//             const char* avcOUTNAME, char* avcMSG)
using DisconFunction = void (*)(float*, int*, const char*, const char*, char*);

namespace record {
// Host to controller.
inline constexpr int status = 1;            // 0 first call, 1 each step, -1 last call
inline constexpr int time_s = 2;
inline constexpr int communication_interval_s = 3;  // ServoDyn's DLL_DT
inline constexpr int blade1_pitch_rad = 4;
inline constexpr int min_pitch_rad = 6;
inline constexpr int max_pitch_rad = 7;
inline constexpr int min_pitch_rate_rad_s = 8;
inline constexpr int max_pitch_rate_rad_s = 9;
inline constexpr int pitch_actuator_type = 10;  // 0 position (the only one ServoDyn has)
inline constexpr int last_pitch_demand_rad = 11;  // ServoDyn: blade 1's demand of the call before
inline constexpr int demanded_power_w = 13;
inline constexpr int measured_shaft_power_w = 14;
inline constexpr int measured_electrical_power_w = 15;
inline constexpr int demanded_generator_speed_rad_s = 19;  // above rated
inline constexpr int generator_speed_rad_s = 20;
inline constexpr int rotor_speed_rad_s = 21;
inline constexpr int demanded_generator_torque_nm = 22;  // above rated
inline constexpr int measured_generator_torque_nm = 23;
inline constexpr int hub_wind_speed_m_s = 27;
inline constexpr int pitch_control_type = 28;  // 0 collective, 1 individual
inline constexpr int blade2_pitch_rad = 33;
inline constexpr int blade3_pitch_rad = 34;
inline constexpr int message_capacity = 49;    // characters avcMSG holds, its terminating NUL included
inline constexpr int infile_length = 50;       // of accINFILE, its NUL included
inline constexpr int outname_length = 51;      // of avcOUTNAME, its NUL included
inline constexpr int blade_count = 61;
inline constexpr int array_size = 129;         // records the host's array has
// Controller to host.
inline constexpr int generator_contactor = 35;  // 1: main generator on
inline constexpr int shaft_brake = 36;          // 0: off
inline constexpr int blade1_pitch_demand_rad = 42;  // 43, 44 for blades 2, 3
inline constexpr int collective_pitch_demand_rad = 45;
inline constexpr int pitch_rate_demand_rad_s = 46;
inline constexpr int generator_torque_demand_nm = 47;
inline constexpr int yaw_rate_demand_rad_s = 48;
inline constexpr int pitch_override = 55;       // 0: the demands above (ServoDyn refuses other values)
inline constexpr int torque_override = 56;
inline constexpr int logging_channels = 65;     // 0: none
}  // namespace record

// Status values of record 1.
inline constexpr int kStatusFirstCall = 0;
inline constexpr int kStatusStep = 1;
inline constexpr int kStatusLastCall = -1;

// What a call returns as aviFAIL: 0 done, > 0 done with a warning in the
// message, < 0 the host must stop (ServoDyn ends the simulation).
inline constexpr int kCallOk = 0;
inline constexpr int kCallWarning = 1;
inline constexpr int kCallFailed = -1;

// The smallest array a host must pass: every record above.
inline constexpr std::size_t kMinSwapRecords = 129;

// x as the swap array carries it. The volatile is needed: GCC 12.2 at -O2
// folds a vectorised pair of double-float-double round trips into nothing
// (its SLP vectorizer), so the plain casts of three blades lose two.
inline double through_float(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

inline float& at(float* swap, int record_number) { return swap[record_number - 1]; }
inline float at(const float* swap, int record_number) { return swap[record_number - 1]; }

}  // namespace windpitch::discon
